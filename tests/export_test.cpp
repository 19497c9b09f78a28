// Exports of the fuzzy compensator: fuzzylite FLL (loaded and evaluated by fuzzylite itself) and
// MATLAB .fis (structure, and a reference evaluation of its trimf/trapmf/wtaver semantics).
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/report/export.hpp"

namespace {

using ehs::FuzzySpec;
using ehs::RuleBase;
using ehs::TNorm;

std::string paper(const std::string& name) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name; }

FuzzySpec fl_heuristic(RuleBase rules = RuleBase::paired, TNorm t = TNorm::product) {
  FuzzySpec f;
  f.rules = rules;
  f.tnorm = t;
  f.centers_e = {-0.12, -0.024, -0.0024, 0, 0.0024, 0.024, 0.12};
  f.centers_de = {-0.03, -0.015, -0.006, 0, 0.006, 0.015, 0.03};
  f.outputs = {-15, -3, -0.75, 0, 0.75, 3, 15};
  return f;
}

/// A tuned set (cobyla on configs/paper/sm_sat_equal.json): centres of a tenth of a millimetre.
FuzzySpec sm_tuned(RuleBase rules = RuleBase::paired, TNorm t = TNorm::product) {
  FuzzySpec f;
  f.rules = rules;
  f.tnorm = t;
  f.centers_e = {-0.00012000359501212346, -8.000288611400801e-05, -4.0000059576739575e-05, 0.0,
                 4.0000059576739575e-05,  8.000288611400801e-05,  0.00012000359501212346};
  f.centers_de = {-0.005101213078423304, -0.00013802533766198535, -6.922533766198533e-05, 0.0,
                  6.922533766198533e-05,  0.00013802533766198535,  0.005101213078423304};
  f.outputs = {-844.6677493102488, -234.81997670196674, -212.20288984395523, 0.0,
               212.20288984395523, 234.81997670196674,  844.6677493102488};
  return f;
}

/// A grid with its own (non-symmetric) table and different sizes per input.
FuzzySpec table_grid(TNorm t) {
  FuzzySpec f;
  f.rules = RuleBase::grid;
  f.tnorm = t;
  f.table = true;
  f.centers_e = {-0.1, -0.03, 0.0, 0.05, 0.2};
  f.centers_de = {-0.02, -0.004, 0.01};
  for (int i = 0; i < 15; ++i) f.outputs.push_back(std::sin(1.7 * i) * 10.0 + 0.5 * i);
  return f;
}

/// Points inside and well outside [c_1, c_N]: a regular grid plus every centre and midpoint,
/// and points just off the centres.
std::vector<double> probe_points(const std::vector<double>& c, int n) {
  const double span = c.back() - c.front();
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(c.front() - 0.6 * span + 2.2 * span * i / (n - 1));
  for (std::size_t j = 0; j < c.size(); ++j) {
    x.push_back(c[j]);
    x.push_back(c[j] + 1e-7 * span);
    x.push_back(c[j] - 3e-8 * span);
    if (j + 1 < c.size()) x.push_back(0.5 * (c[j] + c[j + 1]));
  }
  x.push_back(c.front() - 100 * span);
  x.push_back(c.back() + 100 * span);
  return x;
}

class Fuzzylite : public ::testing::Test {
 protected:
  // fuzzylite compares with an absolute tolerance (1e-6 by default), which snaps memberships
  // near a vertex and drops rules firing below it; the export is made exact at that default
  // (scaled input units, term heights: export.hpp), so the tests keep it.
  void SetUp() override { ASSERT_EQ(fl::fuzzylite::macheps(), 1e-6); }

  static std::unique_ptr<fl::Engine> load(const FuzzySpec& f) {
    std::unique_ptr<fl::Engine> e(fl::FllImporter().fromString(ehs::fll_string(f)));
    std::string status;
    EXPECT_TRUE(e->isReady(&status)) << status;
    scaling_ = ehs::fll_scaling(f);
    return e;
  }
  /// d at e (m), de (m/s): the inputs in the file's units.
  static double eval(fl::Engine& eng, double e, double de) {
    eng.getInputVariable("e")->setValue(scaling_.scale_e * e);
    eng.getInputVariable("de")->setValue(scaling_.scale_de * de);
    eng.process();
    return eng.getOutputVariable("d")->getValue();
  }

  /// fuzzylite's output equals TskCompensator<double>'s within 1e-9 everywhere on the probes.
  static void expect_same(const FuzzySpec& f, int n = 40) {
    auto eng = load(f);
    const auto comp = f.make();
    const auto pe = probe_points(f.centers_e, n), pd = probe_points(f.centers_de, n);
    ASSERT_GE(pe.size() * pd.size(), 1000u);
    int checked = 0;
    for (double e : pe)
      for (double de : pd) {
        const double want = comp(e, de), got = eval(*eng, e, de);
        ASSERT_FALSE(std::isnan(got)) << "e=" << e << " de=" << de;
        ASSERT_NEAR(got, want, 1e-9) << "e=" << e << " de=" << de;
        ++checked;
      }
    EXPECT_GE(checked, 1000);
  }

 private:
  static inline ehs::FllScaling scaling_;
};

TEST_F(Fuzzylite, PairedProductHeuristicSetMatches) { expect_same(fl_heuristic()); }
TEST_F(Fuzzylite, PairedMinHeuristicSetMatches) { expect_same(fl_heuristic(RuleBase::paired, TNorm::min)); }
TEST_F(Fuzzylite, GridProductHeuristicSetMatches) { expect_same(fl_heuristic(RuleBase::grid)); }
TEST_F(Fuzzylite, GridMinHeuristicSetMatches) { expect_same(fl_heuristic(RuleBase::grid, TNorm::min)); }
TEST_F(Fuzzylite, PairedProductTunedSetMatches) { expect_same(sm_tuned()); }
TEST_F(Fuzzylite, PairedMinTunedSetMatches) { expect_same(sm_tuned(RuleBase::paired, TNorm::min)); }
TEST_F(Fuzzylite, GridTunedSetMatches) { expect_same(sm_tuned(RuleBase::grid)); }
TEST_F(Fuzzylite, GridTableProductMatches) { expect_same(table_grid(TNorm::product)); }
TEST_F(Fuzzylite, GridTableMinMatches) { expect_same(table_grid(TNorm::min)); }

TEST_F(Fuzzylite, CommittedTunedResultMatches) {
  const std::string file = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/sm_sat_equal.cobyla.json";
  expect_same(ehs::load_fuzzy_for_export(file));
}

// Paired rules only pair E_r with dE_r: with e on the left shoulder (E1 alone, or E1/E2) and e'
// on the right one (dE7 alone) no rule fires. ehstune gives 0 there; fuzzylite must give its
// `default: 0` (not NaN, not the previous value) and really have no rule fired.
TEST_F(Fuzzylite, NoRuleFiredRegionOfThePairedBaseGivesZero) {
  for (const FuzzySpec& f : {fl_heuristic(), fl_heuristic(RuleBase::paired, TNorm::min), sm_tuned()}) {
    auto eng = load(f);
    const auto comp = f.make();
    const auto& ce = f.centers_e;
    const auto& cd = f.centers_de;
    const double se = ce.back() - ce.front(), sd = cd.back() - cd.front();
    int region = 0;
    for (double e : {ce[0] - 5 * se, ce[0] - 0.1 * se, ce[0], 0.5 * (ce[0] + ce[1]), ce[1] - 1e-6 * se})
      for (double de : {cd.back(), cd.back() + 0.2 * sd, cd.back() + 7 * sd}) {
        // A value where a rule fires first, so a stale "previous value" would show.
        ASSERT_NE(eval(*eng, ce[1], cd[1]), 0.0);
        ASSERT_EQ(comp(e, de), 0.0);
        const double got = eval(*eng, e, de);
        EXPECT_EQ(got, 0.0) << "e=" << e << " de=" << de;
        EXPECT_TRUE(eng->getOutputVariable("d")->fuzzyOutput()->isEmpty()) << "e=" << e << " de=" << de;
        ++region;
      }
    EXPECT_EQ(region, 15);
    // The mirror corner too.
    EXPECT_EQ(eval(*eng, ce.back() + se, cd.front() - sd), 0.0);
  }
}

// With fuzzylite's default 1e-6 tolerance, inputs in metres within 1e-6 of a vertex snap to it
// and rules firing below 1e-6 are dropped; in the file's scaled units with its term heights
// neither happens (export.hpp).
TEST(FuzzyliteTolerance, DefaultToleranceNeitherSnapsNorDropsRules) {
  ASSERT_EQ(fl::fuzzylite::macheps(), 1e-6);
  const FuzzySpec f = fl_heuristic(RuleBase::grid, TNorm::min);
  std::unique_ptr<fl::Engine> eng(fl::FllImporter().fromString(ehs::fll_string(f)));
  const ehs::FllScaling sc = ehs::fll_scaling(f);
  // 3e-7 m beyond the centre of E6: unscaled, fuzzylite's E7 ramp would read 0 instead of 3.1e-6
  // (and the rule firing with it, at 3.1e-6 * 0.07, would be dropped anyway).
  for (double off : {3e-7, 1e-12, 4e-15}) {
    const double e = 0.024 + off, de = -0.0056 + 2e-7;
    eng->getInputVariable("e")->setValue(sc.scale_e * e);
    eng->getInputVariable("de")->setValue(sc.scale_de * de);
    eng->process();
    EXPECT_NEAR(eng->getOutputVariable("d")->getValue(), f.make()(e, de), 1e-13) << off;
  }
}

TEST(FllExport, HasTheDocumentedSettings) {
  const std::string t = ehs::fll_string(fl_heuristic(), "FL + fuzzy, heuristic");
  // Units 2^-45 m (0.0024 * 2^45 >= 2^36 > 0.0024 * 2^44) and 2^-44 m/s (0.006), height 2^480.
  const ehs::FllScaling sc = ehs::fll_scaling(fl_heuristic());
  EXPECT_EQ(sc.exp_e, 45);
  EXPECT_EQ(sc.exp_de, 44);
  EXPECT_EQ(sc.height, std::ldexp(1.0, 480));
  EXPECT_EQ(ehs::fll_scaling(fl_heuristic(RuleBase::paired, TNorm::min)).height, std::ldexp(1.0, 900));
  for (const char* s : {"Engine: FL_fuzzy_heuristic", "InputVariable: e", "InputVariable: de", "lock-range: false",
                        "e in 2^-45 m (set e = 35184372088832 * e[m])",
                        "term: E1 Ramp -844424930131.968 -4222124650659.84 3.1217485503159922e+144",
                        "term: E2 Triangle -4222124650659.84 -844424930131.968 -84442493013.1968 3.1217485503159922e+144",
                        "OutputVariable: d", "defuzzifier: WeightedAverage TakagiSugeno", "default: 0",
                        "lock-previous: false", "aggregation: none", "term: D1 Constant -15",
                        "conjunction: AlgebraicProduct", "activation: General",
                        "rule: if e is E3 and de is dE3 then d is D3"})
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
  EXPECT_NE(ehs::fll_string(fl_heuristic(RuleBase::paired, TNorm::min)).find("conjunction: Minimum"), std::string::npos);
  // Grid: every combination, the 1-D vector expanded diagonally (i + j - 3, clamped).
  const std::string g = ehs::fll_string(fl_heuristic(RuleBase::grid));
  std::size_t rules = 0;
  for (std::size_t p = g.find("rule: if"); p != std::string::npos; p = g.find("rule: if", p + 1)) ++rules;
  EXPECT_EQ(rules, 49u);
  EXPECT_NE(g.find("rule: if e is E1 and de is dE1 then d is D1\n"), std::string::npos);
  EXPECT_NE(g.find("rule: if e is E7 and de is dE1 then d is D4\n"), std::string::npos);
  EXPECT_NE(g.find("rule: if e is E6 and de is dE7 then d is D7\n"), std::string::npos);
  EXPECT_NE(ehs::fll_string(table_grid(TNorm::product)).find("term: D5_3 Constant"), std::string::npos);
}

// ---------------------------------------------------------------- MATLAB .fis

struct Fis {
  std::map<std::string, std::map<std::string, std::string>> sections;  // [Section] -> key -> value
  std::vector<std::string> rules;
};

Fis parse_fis(const std::string& text) {
  Fis f;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      f.sections[section];
      continue;
    }
    if (section == "Rules") {
      f.rules.push_back(line);
      continue;
    }
    const auto eq = line.find('=');
    EXPECT_NE(eq, std::string::npos) << line;
    f.sections[section][line.substr(0, eq)] = line.substr(eq + 1);
  }
  return f;
}

std::vector<double> numbers_in_brackets(const std::string& s) {
  const auto a = s.find('['), b = s.find(']');
  std::istringstream in(s.substr(a + 1, b - a - 1));
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

struct FisMf {
  std::string type;
  std::vector<double> p;
};

/// MATLAB's trimf/trapmf (a == b or c == d allowed for trapmf).
double mf_value(const FisMf& m, double x) {
  if (m.type == "trimf") {
    const double a = m.p[0], b = m.p[1], c = m.p[2];
    if (x <= a || x >= c) return x == b ? 1.0 : 0.0;
    return x <= b ? (x - a) / (b - a) : (c - x) / (c - b);
  }
  const double a = m.p[0], b = m.p[1], c = m.p[2], d = m.p[3];
  double y1 = 0, y2 = 0;
  if (x >= b) y1 = 1;
  else if (x >= a && a != b) y1 = (x - a) / (b - a);
  if (x <= c) y2 = 1;
  else if (x <= d && c != d) y2 = (d - x) / (d - c);
  return std::min(y1, y2);
}

/// evalfis for the exported zero-order Sugeno system (wtaver, no rule fired: mid of the range).
double eval_fis(const Fis& f, double e, double de) {
  auto mfs = [&](const std::string& sec) {
    std::vector<FisMf> v;
    const auto& s = f.sections.at(sec);
    const int n = std::stoi(s.at("NumMFs"));
    for (int k = 1; k <= n; ++k) {
      const std::string& m = s.at("MF" + std::to_string(k));
      const auto q1 = m.find("':'") + 3;
      v.push_back({m.substr(q1, m.find('\'', q1) - q1), numbers_in_brackets(m)});
    }
    return v;
  };
  const auto me = mfs("Input1"), md = mfs("Input2"), mo = mfs("Output1");
  const bool prod = f.sections.at("System").at("AndMethod") == "'prod'";
  double num = 0, den = 0;
  for (const auto& r : f.rules) {
    int i, j, k;
    std::sscanf(r.c_str(), "%d %d, %d", &i, &j, &k);
    const double a = mf_value(me[i - 1], e), b = mf_value(md[j - 1], de);
    const double w = prod ? a * b : std::min(a, b);
    num += w * mo[k - 1].p[0];
    den += w;
  }
  if (den > 0) return num / den;
  const auto range = numbers_in_brackets(f.sections.at("Output1").at("Range"));
  return 0.5 * (range[0] + range[1]);
}

TEST(FisExport, HasTheSectionsMfsAndRules) {
  for (RuleBase rb : {RuleBase::paired, RuleBase::grid}) {
    for (TNorm tn : {TNorm::product, TNorm::min}) {
      const FuzzySpec spec = fl_heuristic(rb, tn);
      const Fis f = parse_fis(ehs::fis_string(spec, "FL heuristic"));
      ASSERT_EQ(f.sections.size(), 5u);
      for (const char* s : {"System", "Input1", "Input2", "Output1", "Rules"}) EXPECT_TRUE(f.sections.count(s)) << s;
      const auto& sys = f.sections.at("System");
      EXPECT_EQ(sys.at("Type"), "'sugeno'");
      EXPECT_EQ(sys.at("NumInputs"), "2");
      EXPECT_EQ(sys.at("NumOutputs"), "1");
      const std::size_t nr = rb == RuleBase::paired ? 19 : 49;
      EXPECT_EQ(sys.at("NumRules"), std::to_string(nr));
      EXPECT_EQ(f.rules.size(), nr);
      EXPECT_EQ(sys.at("AndMethod"), tn == TNorm::product ? "'prod'" : "'min'");
      EXPECT_EQ(sys.at("DefuzzMethod"), "'wtaver'");
      EXPECT_EQ(f.sections.at("Input1").at("Name"), "'e'");
      EXPECT_EQ(f.sections.at("Input2").at("Name"), "'de'");
      EXPECT_EQ(f.sections.at("Output1").at("Name"), "'d'");
      const bool paired = rb == RuleBase::paired;
      for (const char* in : {"Input1", "Input2"}) {
        const auto& s = f.sections.at(in);
        const auto& c = std::string(in) == "Input1" ? spec.centers_e : spec.centers_de;
        // Paired: the 7 sets and 12 indicator sets of the catch-all rules.
        EXPECT_EQ(s.at("NumMFs"), paired ? "19" : "7");
        // A power of ten >= 1e9 x the outer centre (Octave refuses inputs outside the range).
        const auto range = numbers_in_brackets(s.at("Range"));
        ASSERT_EQ(range.size(), 2u);
        EXPECT_EQ(range[0], -range[1]);
        EXPECT_GE(range[1], 1e9 * c.back());
        EXPECT_LT(range[1], 1e10 * c.back());
        for (int k = 1; k <= (paired ? 19 : 7); ++k) {
          const std::string& m = s.at("MF" + std::to_string(k));
          const bool tri = k >= 2 && k <= 6;
          EXPECT_NE(m.find(tri ? "'trimf'" : "'trapmf'"), std::string::npos) << m;
          const auto p = numbers_in_brackets(m);
          ASSERT_EQ(p.size(), tri ? 3u : 4u) << m;
          // Valid for the toolkits: a < b <= c < d (trimf a < b < c).
          EXPECT_LT(p[0], p[1]) << m;
          EXPECT_LE(p[1], p[2]) << m;
          if (!tri) {
            EXPECT_LT(p[2], p[3]) << m;
          }
          if (k == 1) {  // flat at 1 from the range end (foot at -DBL_MAX) up to c_1, then down to c_2
            EXPECT_EQ(p[0], -std::numeric_limits<double>::max());
            EXPECT_EQ(p[1], range[0]);
            EXPECT_EQ(p[2], c[0]);
            EXPECT_EQ(p[3], c[1]);
          }
          if (k == 7) {
            EXPECT_EQ(p[0], c[5]);
            EXPECT_EQ(p[1], c[6]);
            EXPECT_EQ(p[2], range[1]);
            EXPECT_EQ(p[3], std::numeric_limits<double>::max());
          }
          if (k >= 8 && k <= 13) {  // "c_{k-7} or less": > 0 exactly up to c_{k-7}
            EXPECT_EQ(p[2], c[k - 8]) << m;
            EXPECT_EQ(p[3], std::nextafter(c[k - 8], 1.0 + std::fabs(c[k - 8]) * 2)) << m;
          }
          if (k >= 14) {  // "c_{k-12} or more"
            EXPECT_EQ(p[1], c[k - 13]) << m;
            EXPECT_EQ(p[0], std::nextafter(c[k - 13], -1.0 - std::fabs(c[k - 13]) * 2)) << m;
          }
        }
      }
      const auto& out = f.sections.at("Output1");
      EXPECT_EQ(out.at("NumMFs"), paired ? "8" : "7");
      EXPECT_EQ(out.at("MF3"), "'D3':'constant',[-0.75]");
      if (paired) {
        EXPECT_EQ(out.at("MF8"), "'none':'constant',[0]");
      }
      const auto range = numbers_in_brackets(out.at("Range"));
      EXPECT_EQ(range[0], -range[1]);  // MATLAB's "no rule fired" value, the mid-range, is 0
      EXPECT_EQ(f.rules.size(), paired ? 19u : 49u);
      if (paired) {
        EXPECT_EQ(f.rules[7], "8 14, 8 (1) : 1");  // e <= c_1 and de >= c'_2
        EXPECT_EQ(f.rules[8], "14 8, 8 (1) : 1");  // e >= c_2 and de <= c'_1
        EXPECT_EQ(f.rules[18], "19 13, 8 (1) : 1");  // e >= c_7 and de <= c'_6
      }
      for (const auto& r : f.rules) {
        int i = 0, j = 0, k = 0, w = 0, c = 0;
        ASSERT_EQ(std::sscanf(r.c_str(), "%d %d, %d (%d) : %d", &i, &j, &k, &w, &c), 5) << r;
        EXPECT_EQ(w, 1);
        EXPECT_EQ(c, 1);  // AND
      }
      EXPECT_EQ(f.rules[2], rb == RuleBase::paired ? "3 3, 3 (1) : 1" : "1 3, 1 (1) : 1");
    }
  }
}

TEST(FisExport, ItsSemanticsMatchTheCompensator) {
  for (const FuzzySpec& spec : {fl_heuristic(), fl_heuristic(RuleBase::grid, TNorm::min), sm_tuned(),
                                table_grid(TNorm::product)}) {
    const Fis f = parse_fis(ehs::fis_string(spec));
    const auto comp = spec.make();
    int n = 0;
    for (double e : probe_points(spec.centers_e, 36))
      for (double de : probe_points(spec.centers_de, 36)) {
        // Within 1000 range widths the trapmf shoulders are still 1.
        EXPECT_NEAR(eval_fis(f, e, de), comp(e, de), 1e-9 * std::max(1.0, std::fabs(comp(e, de))))
            << "e=" << e << " de=" << de;
        ++n;
      }
    EXPECT_GE(n, 1000);
  }
}

TEST(Export, WritesFilesAtomicallyAndParsesFormats) {
  const auto dir = std::filesystem::temp_directory_path() / ("ehs_export_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const FuzzySpec f = fl_heuristic();
  for (auto fmt : {ehs::ExportFormat::fll, ehs::ExportFormat::fis}) {
    const std::string path = (dir / (fmt == ehs::ExportFormat::fll ? "x.fll" : "x.fis")).string();
    ehs::write_export_file(f, fmt, path);
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), ehs::export_string(f, fmt));
  }
  EXPECT_EQ(ehs::parse_export_format("fll"), ehs::ExportFormat::fll);
  EXPECT_EQ(ehs::parse_export_format("fis"), ehs::ExportFormat::fis);
  EXPECT_THROW(ehs::parse_export_format("json"), ehs::ConfigError);
  // A folder that cannot exist (its parent is a file).
  EXPECT_THROW(ehs::write_export_file(f, ehs::ExportFormat::fll, (dir / "x.fll" / "y.fll").string()), ehs::OutputError);
  std::filesystem::remove_all(dir);
}

TEST(Export, LoadsTheFuzzySectionOfConfigs) {
  std::string name;
  const FuzzySpec f = ehs::load_fuzzy_for_export(paper("fl_heuristic.json"), &name);
  EXPECT_EQ(name, "FL + fuzzy, heuristic");
  EXPECT_EQ(f.centers_e, fl_heuristic().centers_e);
  EXPECT_THROW(ehs::load_fuzzy_for_export(paper("fl.json")), ehs::ConfigError);
}

}  // namespace
