// Exports evaluated by the clients themselves, as a user runs them: the .fis through Octave's
// fuzzy-logic-toolkit (readfis + evalfis) and the FLL through the stock `fuzzylite` command line
// at its default tolerance, on the same point sets, against TskCompensator<double>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/report/export.hpp"

namespace {

using ehs::FuzzySpec;
using ehs::RuleBase;
using ehs::TNorm;
namespace fs = std::filesystem;

struct Case {
  std::string name;
  FuzzySpec spec;
};

/// The committed tuned results: FL and SM, paired and grid, each with product and with min
/// (min: the tuned set with the t-norm switched, the file structure is the same).
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* r : {"fl_equal.cobyla", "fl_equal_grid.cobyla", "sm_sat_equal.cobyla", "sm_sat_equal_grid.cobyla"}) {
    const FuzzySpec f = ehs::load_fuzzy_for_export(std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/" + r + ".json");
    for (TNorm t : {TNorm::product, TNorm::min}) {
      FuzzySpec g = f;
      g.tnorm = t;
      out.push_back({std::string(r) + (t == TNorm::min ? ".min" : ".product"), g});
    }
  }
  return out;
}

/// Octave's toolkit costs ~17 ms (paired, 19 rules) to ~47 ms (grid, 49 rules) of CPU a point,
/// so by default two files that between them cover every level once: SM paired with min (the
/// tenth-of-a-millimetre sets and the no-rule regions) and FL grid with product. EHS_OCTAVE_ALL=1
/// runs all eight (~9 CPU minutes).
std::vector<Case> octave_cases() {
  const char* all = std::getenv("EHS_OCTAVE_ALL");
  std::vector<Case> out;
  for (Case& c : cases())
    if ((all && std::string(all) == "1") || c.name == "sm_sat_equal.cobyla.min" || c.name == "fl_equal_grid.cobyla.product")
      out.push_back(std::move(c));
  return out;
}

/// max_k |a[k] - b[k]| and where it is (a NaN counts as the worst).
double worst_difference(const std::vector<double>& a, const std::vector<double>& b, std::size_t& at) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double diff = std::fabs(a[k] - b[k]);
    if (!(diff <= worst)) {
      worst = diff;
      at = k;
    }
  }
  return worst;
}

/// Inputs of one axis: a grid from 0.6 spans below c_1 to 0.6 above c_N, every centre, points
/// just beside each centre, midpoints, 100 spans out, and far out (1e3 and 1e5 x the outer centre).
std::vector<double> axis(const std::vector<double>& c, int n) {
  const double span = c.back() - c.front(), outer = std::max(std::fabs(c.front()), std::fabs(c.back()));
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(c.front() - 0.6 * span + 2.2 * span * i / (n - 1));
  for (std::size_t j = 0; j < c.size(); ++j) {
    x.push_back(c[j]);
    x.push_back(c[j] + 1e-7 * span);
    x.push_back(c[j] - 3e-8 * span);
    if (j + 1 < c.size()) x.push_back(0.5 * (c[j] + c[j + 1]));
  }
  for (double k : {100.0 * span / outer, 1e3, 1e5}) {
    x.push_back(-k * outer);
    x.push_back(k * outer);
  }
  return x;
}

struct Points {
  std::vector<double> e, de, d;  // d: ehstune's value
  int no_rule = 0;               // points where no rule fires (d = 0 by definition)
  double max_abs_d = 0;
};

Points points(const FuzzySpec& f) {
  Points p;
  const auto comp = f.make();
  const auto ae = axis(f.centers_e, 12), ad = axis(f.centers_de, 12);
  for (double e : ae)
    for (double de : ad) {
      p.e.push_back(e);
      p.de.push_back(de);
      p.d.push_back(comp(e, de));
      const auto a = ehs::activate<double>(f.centers_e, e), b = ehs::activate<double>(f.centers_de, de);
      const int hi_a = a.lo + a.count - 1, hi_b = b.lo + b.count - 1;
      if (f.rules == RuleBase::paired && (hi_a < b.lo || hi_b < a.lo)) ++p.no_rule;
    }
  for (double D : f.outputs) p.max_abs_d = std::max(p.max_abs_d, std::fabs(D));
  return p;
}

std::vector<double> read_values(const fs::path& file) {
  std::istringstream in(ehs_test::slurp(file));
  std::vector<double> v;
  std::string word;
  while (in >> word) v.push_back(std::strtod(word.c_str(), nullptr));
  return v;
}

/// The tool, or a skip outside CI (under CI a missing tool is a failure).
#define REQUIRE_TOOL(path, what) EHS_REQUIRE_CLIENT(!(path).empty(), what)

void write_points(const fs::path& file, const Points& p, double se = 1, double sd = 1, bool header = false) {
  std::string s = header ? "e de\n" : "";
  char buf[96];
  for (std::size_t i = 0; i < p.e.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g\n", se * p.e[i], sd * p.de[i]);
    s += buf;
  }
  ehs_test::spit(file, s);
}

TEST(OctaveFis, ReadfisAndEvalfisMatchTheCompensator) {
  const std::string octave = ehs_test::find_in_path("octave");
  REQUIRE_TOOL(octave, "octave");
  ehs_test::TempDir tmp("ehs_octave");
  const std::vector<Case> cs = octave_cases();
  std::vector<Points> pts;
  // Two Octave processes (two cores), each evaluating half of the points of every file.
  std::string script[2];
  for (std::size_t i = 0; i < cs.size(); ++i) {
    pts.push_back(points(cs[i].spec));
    const Points& all = pts.back();
    const std::string base = (tmp.path() / cs[i].name).string();
    ehs_test::spit(base + ".fis", ehs::fis_string(cs[i].spec, cs[i].name));
    const std::size_t half = all.e.size() / 2;
    for (int k = 0; k < 2; ++k) {
      Points part;
      part.e.assign(all.e.begin() + (k ? half : 0), k ? all.e.end() : all.e.begin() + half);
      part.de.assign(all.de.begin() + (k ? half : 0), k ? all.de.end() : all.de.begin() + half);
      const std::string b = base + "." + std::to_string(k);
      write_points(b + ".txt", part);
      script[k] += "f = readfis('" + base + ".fis'); y = evalfis(load('" + b + ".txt'), f); fid = fopen('" + b +
                   ".out', 'w'); fprintf(fid, '%.17g\\n', y); fclose(fid);";
    }
  }
  std::future<ehs_test::Cli> run[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path cwd = tmp.subdir("run" + std::to_string(k));
    const std::string s = "pkg load fuzzy-logic-toolkit; " + script[k];
    run[k] = std::async(std::launch::async, [=] {
      return ehs_test::run_program(octave, {"--no-gui", "--quiet", "--norc", "--eval", s}, cwd);
    });
  }
  for (auto& r : run) {
    const ehs_test::Cli c = r.get();
    EHS_REQUIRE_CLIENT(c.err.find("package fuzzy-logic-toolkit is not installed") == std::string::npos,
                       "octave-fuzzy-logic-toolkit");
    ASSERT_EQ(c.exit_code, 0) << c.err;
  }
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Points& p = pts[i];
    std::vector<double> y = read_values(tmp.path() / (cs[i].name + ".0.out"));
    for (double v : read_values(tmp.path() / (cs[i].name + ".1.out"))) y.push_back(v);
    ASSERT_EQ(y.size(), p.d.size()) << cs[i].name;
    ASSERT_GE(y.size(), 2000u);
    if (cs[i].spec.rules == RuleBase::paired) {
      EXPECT_GE(p.no_rule, 200) << cs[i].name;
    }
    std::size_t at = 0;
    const double worst = worst_difference(y, p.d, at);
    EXPECT_LE(worst, 1e-12 * p.max_abs_d) << cs[i].name << ": at e=" << p.e[at] << " de=" << p.de[at]
                                          << " Octave " << y[at] << ", ehstune " << p.d[at];
    std::printf("[ octave   ] %-32s %zu points (%d where no tuned rule fires), max |diff| = %.3g (max|D| = %.6g)\n",
                cs[i].name.c_str(), y.size(), p.no_rule, worst, p.max_abs_d);
  }
}

TEST(FuzzyliteCli, DefaultToleranceMatchesTheCompensator) {
  const std::string fuzzylite = ehs_test::find_in_path("fuzzylite");
  REQUIRE_TOOL(fuzzylite, "fuzzylite (Debian package fuzzylite)");
  ehs_test::TempDir tmp("ehs_fuzzylite");
  for (const Case& c : cases()) {
    const Points p = points(c.spec);
    const ehs::FllScaling sc = ehs::fll_scaling(c.spec);
    const fs::path base = tmp.path() / c.name;
    ehs_test::spit(base.string() + ".fll", ehs::fll_string(c.spec, c.name));
    write_points(base.string() + ".fld", p, sc.scale_e, sc.scale_de, true);
    const ehs_test::Cli r = ehs_test::run_program(
        fuzzylite, {"-i", base.string() + ".fll", "-of", "fld", "-d", base.string() + ".fld", "-o", base.string() + ".out",
                    "-decimals", "17", "-dheader", "false", "-dinputs", "false"},
        tmp.subdir("run"));
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const std::vector<double> y = read_values(base.string() + ".out");
    ASSERT_EQ(y.size(), p.d.size()) << c.name;
    std::size_t at = 0;
    const double worst = worst_difference(y, p.d, at);
    EXPECT_LE(worst, 1e-9 * p.max_abs_d) << c.name << ": at e=" << p.e[at] << " de=" << p.de[at] << " fuzzylite "
                                         << y[at] << ", ehstune " << p.d[at];
    std::printf("[ fuzzylite] %-32s %zu points, max |diff| = %.3g (max|D| = %.6g)\n", c.name.c_str(), y.size(), worst,
                p.max_abs_d);
  }
}

}  // namespace
