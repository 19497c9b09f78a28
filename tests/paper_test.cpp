// The study's rows (configs/paper/*.json) against the independent implementation's figures in
// docs/MODEL.md section 8, with the agreement that section states per row, plus the shape of
// Table 1 and the CLI's output.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "cli_util.hpp"

namespace ehs {
namespace {

std::string paper_path(const std::string& name) {
  return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name + ".json";
}

// A figure as MODEL.md prints it. The check allows max(rel * |figure|, half a unit in its last
// printed digit): section 8 prints most figures with 4-5 significant digits, so e.g. "0.3152"
// cannot certify 1e-6 relative and is only good to +-0.00005.
struct Printed {
  std::string text;
  double value() const { return std::stod(text); }
  double half_unit() const {
    const auto e = text.find_first_of("eE");
    const std::string mant = text.substr(0, e);
    const int exp10 = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
    const auto dot = mant.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
    return 0.5 * std::pow(10.0, exp10 - decimals);
  }
};

void expect_figure(double got, const Printed& fig, double rel, const std::string& what) {
  const double tol = std::fmax(rel * std::fabs(fig.value()), fig.half_unit());
  EXPECT_NEAR(got, fig.value(), tol) << what << " (MODEL.md prints " << fig.text << ", allowed +-" << tol << ")";
}

struct Row {
  std::string file;
  Printed mse, std_x, effort, chattering;
  double rel;             // MODEL.md section 8 "agreement to expect"
  double chattering_rel;  // see the SM + fuzzy rows below
};

// MODEL.md section 8, transcribed. "a few %" for the chaotic FL + fuzzy paired rows is taken as
// 5 % (a 1e-10 change of kv moves them by 1-8 %, MODEL.md; this build is within 1.5 %).
//
// Chattering of the SM (sat) + fuzzy paired rows: the stated 1e-4 holds for their MSE, std_x
// and effort, but not for chattering. The paired rule base is discontinuous, so sum|du| counts
// jumps whose sample of occurrence flips under rounding-level changes: a 1e-12 relative change
// of kv moves these rows' chattering by ~5e-4 (and their MSE by ~1.4e-5). Their chattering is
// checked to 1e-2, which still fails on any change of definition (e.g. u instead of sat(u)).
const std::vector<Row>& rows() {
  static const std::vector<Row> r = {
      {"fl", {"0.11184"}, {"0.3152"}, {"4.606"}, {"0.237"}, 1e-6, 1e-6},
      {"fl_equal", {"0.013761"}, {"0.3309"}, {"9.82"}, {"121.7"}, 0.05, 0.05},
      {"fl_heuristic", {"0.0020962"}, {"0.3385"}, {"11.71"}, {"127.3"}, 0.05, 0.05},
      {"sm_sign", {"1.1899e-4"}, {"0.3521"}, {"21.23"}, {"2743"}, 1e-2, 1e-2},
      {"sm_sat", {"0.0026515"}, {"0.3417"}, {"10.46"}, {"0.372"}, 1e-6, 1e-6},
      {"sm_sat_equal", {"0.0015952"}, {"0.3405"}, {"10.35"}, {"52.25"}, 1e-4, 1e-2},
      {"sm_sat_heuristic", {"0.0016191"}, {"0.3408"}, {"10.37"}, {"54.85"}, 1e-4, 1e-2},
      {"fl_equal_grid", {"5.201e-4"}, {"0.3465"}, {"11.58"}, {"89.67"}, 1e-6, 1e-6},
      {"fl_heuristic_grid", {"5.6332e-6"}, {"0.3535"}, {"13.28"}, {"156.5"}, 1e-6, 1e-6},
      {"sm_sat_equal_grid", {"7.7157e-5"}, {"0.3538"}, {"11.46"}, {"0.345"}, 1e-6, 1e-6},
      {"sm_sat_heuristic_grid", {"7.841e-5"}, {"0.3539"}, {"11.46"}, {"0.346"}, 1e-6, 1e-6},
  };
  return r;
}

// Each row is simulated once for the whole suite (~5 ms each).
const Metrics& result(const std::string& name) {
  static std::map<std::string, Metrics> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, run_config(load_config(paper_path(name)))).first;
  return it->second;
}

double improvement(const std::string& row, const std::string& baseline) {
  return 1.0 - result(row).mse / result(baseline).mse;
}

TEST(Paper, HalfUnitOfPrintedFigures) {
  // The tolerance helper itself: a mistake here would silently loosen every row.
  EXPECT_DOUBLE_EQ(Printed{"0.3152"}.half_unit(), 5e-5);
  EXPECT_DOUBLE_EQ(Printed{"5.201e-4"}.half_unit(), 5e-8);
  EXPECT_DOUBLE_EQ(Printed{"2743"}.half_unit(), 0.5);
  EXPECT_DOUBLE_EQ(Printed{"1.1899e-4"}.half_unit(), 5e-9);
  EXPECT_DOUBLE_EQ(Printed{"1.1899e-4"}.value(), 1.1899e-4);
}

TEST(Paper, RowsMatchModelSection8) {
  for (const auto& row : rows()) {
    SCOPED_TRACE(row.file);
    const Metrics& m = result(row.file);
    ASSERT_FALSE(m.diverged);
    EXPECT_EQ(m.samples, 31416u);
    expect_figure(m.mse, row.mse, row.rel, "mse");
    expect_figure(m.std_x, row.std_x, row.rel, "std_x");
    expect_figure(m.effort, row.effort, row.rel, "effort");
    expect_figure(m.chattering, row.chattering, row.chattering_rel, "chattering");
  }
}

TEST(Paper, ShapeOfTable1) {
  // FL > FL + equal > FL + heuristic in MSE, the heuristic set removing more than 90 % of FL's
  // error (MODEL.md: 98 %; the study: 97.7 %).
  EXPECT_GT(result("fl").mse, result("fl_equal").mse);
  EXPECT_GT(result("fl_equal").mse, result("fl_heuristic").mse);
  EXPECT_GT(improvement("fl_heuristic", "fl"), 0.90);
  EXPECT_NEAR(improvement("fl_heuristic", "fl"), 0.98, 0.01);
  EXPECT_NEAR(improvement("fl_equal", "fl"), 0.88, 0.02);  // MODEL.md: 88 % (the study: 25 %)
  // SM + fuzzy equal is 40 % better than SM (sat) (the study: 38 %); the heuristic set too.
  EXPECT_NEAR(improvement("sm_sat_equal", "sm_sat"), 0.40, 0.01);
  EXPECT_GT(improvement("sm_sat_heuristic", "sm_sat"), 0.0);
  // The study's heuristic sets improve on no compensation for both controllers.
  EXPECT_LT(result("fl_heuristic").mse, result("fl").mse);
  EXPECT_LT(result("sm_sat_heuristic").mse, result("sm_sat").mse);
  // SM (sign) tracks better than SM (sat) but chatters: by more than three orders of magnitude.
  EXPECT_LT(result("sm_sign").mse, result("sm_sat").mse);
  EXPECT_GT(result("sm_sign").chattering, 1000 * result("sm_sat").chattering);
  // The grid rule base is much stronger than the paired one for every set.
  for (const std::string base : {"fl_equal", "fl_heuristic", "sm_sat_equal", "sm_sat_heuristic"})
    EXPECT_LT(result(base + "_grid").mse, 0.5 * result(base).mse) << base;
  // The study's std-of-x column: rows that track well approach std(0.5 sin) = 0.5/sqrt(2).
  EXPECT_NEAR(result("fl_heuristic_grid").std_x, 0.5 / std::sqrt(2.0), 0.001);
  EXPECT_NEAR(result("sm_sat_heuristic_grid").std_x, 0.5 / std::sqrt(2.0), 0.001);
}

// ---------------------------------------------------------------- CLI

TEST(PaperCli, SimulatePrintsTheLibraryMetricsBitForBit) {
  // The CLI and this test are separate builds of the same sources with the same flags; for the
  // chaotic fl_equal row any difference in floating-point code generation (FMA contraction,
  // -ffast-math) would show here.
  for (const std::string name : {"fl", "fl_equal"}) {
    SCOPED_TRACE(name);
    const ehs_test::TempDir t("ehs_paper");
    const ehs_test::Cli r = ehs_test::run_cli({"simulate", paper_path(name)}, t.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);  // throws (fails) if not JSON
    const Metrics& m = result(name);
    // nlohmann prints doubles in round-trip form, so == on the parsed value is bit equality.
    EXPECT_EQ(j.at("mse").get<double>(), m.mse);
    EXPECT_EQ(j.at("rmse").get<double>(), m.rmse);
    EXPECT_EQ(j.at("std_x").get<double>(), m.std_x);
    EXPECT_EQ(j.at("max_abs_e").get<double>(), m.max_abs_e);
    EXPECT_EQ(j.at("iae").get<double>(), m.iae);
    EXPECT_EQ(j.at("effort").get<double>(), m.effort);
    EXPECT_EQ(j.at("chattering").get<double>(), m.chattering);
    EXPECT_EQ(j.at("max_abs_u").get<double>(), m.max_abs_u);
    EXPECT_EQ(j.at("samples").get<std::size_t>(), m.samples);
    EXPECT_EQ(j.at("diverged").get<bool>(), false);
    EXPECT_FALSE(j.contains("diverged_at_s"));
    EXPECT_EQ(j, to_json(m));
  }
}

}  // namespace
}  // namespace ehs
