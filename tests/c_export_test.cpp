// `ehstune export TUNED --format c`: the generated C99 compiles with strict flags and computes
// bit for bit what ehstune computes: the compensator on >= 10^4 points and the control law on
// every controller sample of a `simulate --trace` replay (FL and SM, paired and grid).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/report/export.hpp"

namespace {

namespace fs = std::filesystem;
using ehs_test::run_cli;
using ehs_test::run_program;

/// A replay program: "comp" reads "e de" lines and prints d; "step" reads a trace CSV and prints,
/// per sample, e de d u u_sat and the reference at t_k, all as hex floats (exact).
const char* kHarness = R"(#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ehs_controller.h"

int main(int argc, char **argv) {
  char line[2048];
  unsigned long k = 0;
  if (argc < 2) return 2;
  if (strcmp(argv[1], "comp") == 0) {
    double e, de;
    while (scanf("%lf %lf", &e, &de) == 2) printf("%a\n", ehs_compensator(e, de));
    return 0;
  }
  if (!fgets(line, sizeof line, stdin)) return 3; /* header */
  while (fgets(line, sizeof line, stdin)) {
    double v[13], xd[4];
    ehs_controller_input in;
    ehs_controller_output out;
    char *p = line;
    int i;
    for (i = 0; i < 13; ++i) {
      v[i] = strtod(p, &p);
      if (*p == ',') ++p;
    }
    /* t,x,x_d,e,de,u,v,Ps,dx,ddx,dx_d,ddx_d,dddx_d */
    in.x = v[1];
    in.dx = v[8];
    in.ddx = v[9];
    in.xd[0] = v[2];
    in.xd[1] = v[10];
    in.xd[2] = v[11];
    in.xd[3] = v[12];
    ehs_controller_step(&in, &out);
    ehs_reference(ehs_sample_time(k), xd);
    printf("%a %a %a %a %a %a %a %a %a %a\n", out.e, out.de, out.d, out.u, out.u_sat, ehs_sample_time(k), xd[0],
           xd[1], xd[2], xd[3]);
    ++k;
  }
  return 0;
}
)";

std::vector<std::vector<double>> read_rows(const std::string& text, bool csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  bool first = csv;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      continue;
    }
    if (csv) std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    std::vector<double> r;
    std::string w;
    while (ls >> w) r.push_back(std::strtod(w.c_str(), nullptr));
    rows.push_back(r);
  }
  return rows;
}

class CExport : public ::testing::TestWithParam<const char*> {};

TEST_P(CExport, CompilesStrictlyAndReplaysBitForBit) {
  const std::string cc = ehs_test::find_in_path("cc");
  EHS_REQUIRE_CLIENT(!cc.empty(), "a C compiler (cc)");
  // "RESULT[+sign][+min][+gains][+table]": a committed tuned result, or its config changed to
  // reach the other branches of the generated code (sgn switching, min t-norm, explicit FL gains,
  // a grid table of its own, an offset reference).
  const std::string param = GetParam();
  const std::string stem = param.substr(0, param.find('+'));
  std::string result = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/" + stem + ".json";
  ehs_test::TempDir tmp("ehs_c_export");
  const fs::path work = tmp.subdir("work");
  if (stem != param) {
    nlohmann::json cfg = ehs_test::read_json(result).at("config");
    if (param.find("+sign") != std::string::npos) cfg["controller"]["switching"] = "sign";
    if (param.find("+min") != std::string::npos) cfg["fuzzy"]["tnorm"] = "min";
    if (param.find("+gains") != std::string::npos) {
      cfg["controller"]["gains"] = {{"k0", 250.0}, {"k1", 120.0}, {"k2", 20.0}};
      cfg["trajectory"]["offset"] = 0.01;
    }
    if (param.find("+table") != std::string::npos) {
      const auto d = cfg["fuzzy"]["outputs"].get<std::vector<double>>();
      nlohmann::json t = nlohmann::json::array();
      for (std::size_t i = 0; i < d.size(); ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (std::size_t j = 0; j < d.size(); ++j) row.push_back(0.5 * (d[i] + d[j]) + 0.1 * std::sin(1.0 + i + 3.0 * j));
        t.push_back(row);
      }
      cfg["fuzzy"]["outputs"] = t;
    }
    result = (work / "variant.json").string();
    ehs_test::spit(result, cfg.dump(2));
  }
  const ehs_test::Cli ex = run_cli({"export", result, "--format", "c", "--out", "gen"}, work);
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  ehs_test::spit(work / "gen" / "harness.c", kHarness);
  std::vector<std::string> args = ehs_test::kCFlags;
  for (const char* a : {"-Igen", "gen/ehs_controller.c", "gen/harness.c", "-lm", "-o", "replay"}) args.push_back(a);
  const ehs_test::Cli build = run_program(cc, args, work);
  ASSERT_EQ(build.exit_code, 0) << build.err << build.out;
  EXPECT_EQ(build.err, "") << "warnings";

  // The compensator on a grid of >= 10^4 points inside and far outside the sets, every centre and
  // the doubles next to it.
  const ehs::FuzzySpec f = ehs::load_fuzzy_for_export(result);
  if (param.find("+table") != std::string::npos) {
    ASSERT_TRUE(f.table);
  }
  const auto comp = f.make();
  auto axis = [](const std::vector<double>& c) {
    const double span = c.back() - c.front();
    std::vector<double> x;
    for (int i = 0; i < 90; ++i) x.push_back(c.front() - 0.7 * span + 2.4 * span * i / 89);
    for (double v : c)
      for (double w : {v, std::nextafter(v, 1e300), std::nextafter(v, -1e300), v + 1e-9 * span}) x.push_back(w);
    for (double k : {1e3, -1e3, 1e9, -1e9}) x.push_back(k * span);
    return x;
  };
  std::string pts;
  std::vector<std::pair<double, double>> in;
  char buf[96];
  for (double e : axis(f.centers_e))
    for (double de : axis(f.centers_de)) {
      std::snprintf(buf, sizeof buf, "%a %a\n", e, de);
      pts += buf;
      in.emplace_back(e, de);
    }
  ASSERT_GE(in.size(), 10000u);
  ehs_test::spit(work / "points.txt", pts);
  const ehs_test::Cli rc = run_program("/bin/sh", {"-c", "./replay comp < points.txt"}, work);
  ASSERT_EQ(rc.exit_code, 0) << rc.err;
  const auto d = read_rows(rc.out, false);
  ASSERT_EQ(d.size(), in.size());
  int differ = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double want = comp(in[i].first, in[i].second);
    if (d[i][0] != want && ++differ <= 5)
      ADD_FAILURE() << "compensator at e=" << in[i].first << " de=" << in[i].second << ": C " << d[i][0]
                    << ", ehstune " << want;
  }
  EXPECT_EQ(differ, 0);

  // The control law on every sample of the closed loop ehstune simulates.
  const ehs_test::Cli sim = run_cli({"simulate", result, "--trace", "trace.csv"}, work);
  ASSERT_TRUE(sim.exit_code == 0 || (stem != param && sim.exit_code == 1)) << sim.err;  // a variant may diverge
  const ehs_test::Cli rs = run_program("/bin/sh", {"-c", "./replay step < trace.csv"}, work);
  ASSERT_EQ(rs.exit_code, 0) << rs.err;
  const auto trace = read_rows(ehs_test::slurp(work / "trace.csv"), true);
  const auto c = read_rows(rs.out, false);
  ASSERT_EQ(c.size(), trace.size());
  ASSERT_GT(trace.size(), 1000u);
  const ehs::Config cfg = ehs::load_config(result);
  const double umax = cfg.spec.plant.u_max;
  differ = 0;
  int saturated = 0;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const auto& t = trace[k];
    const auto& r = c[k];
    ASSERT_EQ(t.size(), 13u);
    ASSERT_EQ(r.size(), 10u);
    const double want_d = comp(t[3], t[4]);
    const bool same = r[0] == t[3] && r[1] == t[4] && r[2] == want_d && r[3] == t[5] &&
                      r[4] == std::clamp(t[5], -umax, umax) && r[5] == t[0] && r[6] == t[2] && r[7] == t[10] &&
                      r[8] == t[11] && r[9] == t[12];
    saturated += std::fabs(t[5]) > umax;
    if (!same && ++differ <= 5)
      ADD_FAILURE() << "sample " << k << " t=" << t[0] << ": C u=" << r[3] << " e=" << r[0] << " de=" << r[1]
                    << " x_d=" << r[6] << ", ehstune u=" << t[5] << " e=" << t[3] << " de=" << t[4] << " x_d=" << t[2];
  }
  EXPECT_EQ(differ, 0) << "of " << trace.size() << " samples";
  std::printf("[ c export ] %s: %zu compensator points, %zu controller samples (%d saturated), all bit-identical\n",
              GetParam(), in.size(), trace.size(), saturated);
}

// Bad use of --format c: one stderr line, exit 2, nothing written.
TEST(CExportCli, NeedsAFolderAndAFuzzySection) {
  ehs_test::TempDir tmp("ehs_c_export_cli");
  const fs::path work = tmp.subdir("work");
  const std::string result = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/fl_equal.cobyla.json";
  const ehs_test::Cli a = run_cli({"export", result, "--format", "c"}, work);
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "ehstune: error: --out: the C export writes two files (expected --out FOLDER)\n");
  EXPECT_EQ(a.out, "");
  const std::string no_fuzzy = std::string(EHS_SOURCE_DIR) + "/configs/paper/fl.json";
  const ehs_test::Cli b = run_cli({"export", no_fuzzy, "--format", "c", "--out", "gen"}, work);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("/fuzzy: is null (expected a fuzzy section to export)"), std::string::npos) << b.err;
  EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  EXPECT_FALSE(fs::exists(work / "gen"));
}

INSTANTIATE_TEST_SUITE_P(Tuned, CExport,
                         ::testing::Values("fl_equal.cobyla", "fl_equal_grid.cobyla", "sm_sat_equal.cobyla",
                                           "sm_sat_equal_grid.cobyla", "sm_sat_equal.cobyla+sign+min",
                                           "fl_equal_grid.cobyla+gains+table+min"),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '.', '_');
                           std::replace(s.begin(), s.end(), '+', '_');
                           return s;
                         });

}  // namespace
