// Numerical faults: runs that diverge, an orifice that closes (Ps - sgn(v)*PL <= 0), fuzzy
// regions where no rule fires. Every one must give finite metrics; a divergence is reported by
// the flag, never by a NaN.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "cli_util.hpp"

namespace {

ehs::Config cfg(const char* text) { return ehs::parse_config(nlohmann::json::parse(text), "inline.json"); }

void expect_finite(const ehs::Metrics& m) {
  for (double v : {m.mse, m.rmse, m.std_x, m.max_abs_e, m.iae, m.effort, m.chattering, m.max_abs_u, m.diverged_at_s})
    EXPECT_TRUE(std::isfinite(v)) << "non-finite metric: mse=" << m.mse << " rmse=" << m.rmse << " std_x=" << m.std_x
                                  << " max_abs_e=" << m.max_abs_e << " iae=" << m.iae << " effort=" << m.effort
                                  << " chattering=" << m.chattering << " max_abs_u=" << m.max_abs_u;
  EXPECT_GE(m.mse, 0.0);
  // to_json writes null for a non-finite value: there must be none.
  const nlohmann::json j = ehs::to_json(m);
  for (auto it = j.begin(); it != j.end(); ++it) EXPECT_FALSE(it->is_null()) << it.key() << " is null";
}

/// Runs the config through run_config (metrics and trace) and checks both.
ehs::Metrics run_checked(const ehs::Config& c) {
  const ehs::Metrics m = ehs::run_config(c);
  expect_finite(m);
  std::vector<ehs::TraceRow> trace;
  const ehs::Metrics mt = ehs::run_config(c, trace);
  EXPECT_EQ(mt.mse, m.mse);
  EXPECT_EQ(mt.diverged, m.diverged);
  EXPECT_EQ(mt.samples, m.samples);
  return m;
}

TEST(Faults, FeedbackLinearizationWithHugeLambdaDiverges) {
  const auto m = run_checked(cfg(R"({"controller": {"type": "fl", "lambda": 1e4}})"));
  EXPECT_TRUE(m.diverged);
  EXPECT_GT(m.diverged_at_s, 0.0);
  EXPECT_LT(m.diverged_at_s, 1.0);
  EXPECT_LT(m.samples, 31416u);
}

TEST(Faults, LambdaWhoseGainsOverflowIsAConfigError) {
  // lambda^3 overflows: the loader refuses instead of producing inf*0 = NaN in the control law.
  EXPECT_THROW(cfg(R"({"controller": {"type": "fl", "lambda": 1e200}})"), ehs::ConfigError);
}

TEST(Faults, TinyPositionLimitDiverges) {
  const auto m = run_checked(cfg(R"({"controller": {"type": "fl"}, "simulation": {"x_limit": 1e-3}})"));
  EXPECT_TRUE(m.diverged);
  EXPECT_GT(m.samples, 0u);
  EXPECT_LE(m.max_abs_e, 0.5 + 1e-3 + 1e-9);
}

TEST(Faults, SlidingModeWithAbsurdGainDiverges) {
  for (const char* sw : {"sat", "sign"}) {
    SCOPED_TRACE(sw);
    const std::string text =
        std::string(R"({"controller": {"type": "sm", "K": 1e12, "switching": ")") + sw + R"("}})";
    const auto m = run_checked(ehs::parse_config(nlohmann::json::parse(text), "inline.json"));
    EXPECT_TRUE(m.diverged);
    EXPECT_EQ(m.diverged_at_s, 0.0);  // the first command already exceeds u_limit
  }
}

TEST(Faults, DivergedRunIsReportedByTheFlagNotByNaN) {
  // A huge gain that stays finite: the command leaves u_limit within a few samples.
  for (const char* text : {R"({"controller": {"type": "fl", "lambda": 3e4}, "fuzzy": {"rules": "grid"}})",
                           R"({"controller": {"type": "sm", "lambda": 1e5}, "fuzzy": {}})"}) {
    SCOPED_TRACE(text);
    const auto m = run_checked(cfg(text));
    EXPECT_TRUE(m.diverged);
  }
}

/// Max over the samples of sgn(v)*PL - Ps(t): positive where the orifice equation's argument is
/// negative (the plant must clamp it at 0 instead of taking a negative square root).
double worst_pressure_excess(const ehs::Config& c, bool& finite_state) {
  const auto pc = ehs::coefficients(c.spec.plant);
  double worst = -std::numeric_limits<double>::infinity();
  finite_state = true;
  std::optional<ehs::TskCompensator<double>> f;
  if (c.fuzzy) f = c.fuzzy->make();
  ehs::simulate<double>(c.spec, f ? &*f : nullptr, [&](const ehs::Sample<double>& s) {
    const double PL = ehs::load_pressure(pc, s.X[0], s.X[1], s.X[2]);
    worst = std::fmax(worst, ehs::sgn(s.v) * PL - s.ps);
    for (double v : {s.X[0], s.X[1], s.X[2], s.e, s.de, s.u, s.v}) finite_state = finite_state && std::isfinite(v);
  });
  return worst;
}

TEST(Faults, LoadPressureAboveSupplyStaysFinite) {
  // A supply pressure too small for the load: the load pressure exceeds Ps(t) at the samples
  // (the orifice closes, b = 0; the controller's b_hat is floored). Nothing may become NaN.
  const char* low_sm = R"({"plant": {"Ps": 1e5}, "controller": {"type": "sm"}})";
  const char* weak_fl = R"({"plant": {"Ps": 1000}, "controller": {"type": "fl"}, "fuzzy": {"rules": "grid"}})";
  const char* weak_sm = R"({"plant": {"Ps": 1000}, "controller": {"type": "sm", "switching": "sign"}})";
  for (const char* text : {low_sm, weak_fl, weak_sm}) {
    SCOPED_TRACE(text);
    const ehs::Config c = cfg(text);
    run_checked(c);
    bool finite_state = false;
    const double excess = worst_pressure_excess(c, finite_state);
    EXPECT_GT(excess, 0.0) << "the case does not reach Ps(t) - sgn(v)*PL < 0";
    EXPECT_TRUE(std::isfinite(excess));
  }
  // The low-pressure SM run is not a divergence: it tracks badly but stays bounded.
  const auto m = ehs::run_config(cfg(low_sm));
  EXPECT_FALSE(m.diverged);
  EXPECT_GT(m.mse, 1e-3);
  // A heavy spring with a large amplitude: the plant stalls where PL reaches Ps (b -> 0).
  const auto h = run_checked(cfg(R"({"plant": {"Ks": 1e7}, "trajectory": {"amplitude": 2.0},
                                     "controller": {"type": "sm"}, "fuzzy": {}})"));
  EXPECT_FALSE(h.diverged);
  EXPECT_GT(h.mse, 1.0);
}

TEST(Faults, CliOutputHasNoNanOrNull) {
  const ehs_test::TempDir t("ehs_fault");
  const auto file = t.path() / "weak.json";
  ehs_test::spit(file, R"({"plant": {"Ps": 1e5}, "controller": {"type": "sm"}})");
  const auto heavy = t.path() / "heavy.json";
  ehs_test::spit(heavy, R"({"plant": {"Ks": 1e7}, "trajectory": {"amplitude": 2.0}, "controller": {"type": "sm"}})");
  for (const auto& f : {file, heavy}) {
    const ehs_test::Cli r = ehs_test::run_cli({"simulate", f.string()}, t.path());
    ASSERT_GE(r.exit_code, 0) << r.err;       // not killed by a signal
    EXPECT_LE(r.exit_code, 1) << r.err;       // 0, or 1 = diverged
    for (const std::string& text : {r.out, r.err}) {
      EXPECT_EQ(text.find("nan"), std::string::npos) << text;
      EXPECT_EQ(text.find("null"), std::string::npos) << text;
    }
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(j.is_object()) << r.out;
    EXPECT_TRUE(j.at("mse").is_number()) << r.out;
  }
}

TEST(Faults, ZeroWeightFuzzyRegionGivesZeroAndFiniteResults) {
  // Paired rules whose e and e' sets are far apart: rule r needs e near c_r and e' near c'_r,
  // which the loop (e' within a few cm/s) almost never satisfies together.
  const char* text = R"({"controller": {"type": "fl"},
    "fuzzy": {"rules": "paired",
              "centers_e": [-0.12, -0.08, -0.04, 0, 0.04, 0.08, 0.12],
              "centers_de": [10, 20, 30, 40, 50, 60, 70],
              "outputs": [-15, -3, -0.75, 0, 0.75, 3, 15]}})";
  const ehs::Config c = cfg(text);
  const auto f = c.fuzzy->make();
  // e' = 0 is on the left shoulder of the e' sets (rule 0 only); e = 0 fires rule 3 only.
  EXPECT_EQ(f(0.0, 0.0), 0.0);
  EXPECT_EQ(f(0.05, 25.0), 0.0);  // e fires sets 4, 5; e' fires sets 1, 2: no pair
  EXPECT_EQ(f(-0.2, 0.0), -15.0);  // both rule 0 sets: the one rule that fires
  // Finite everywhere, including extreme and signed-zero inputs.
  const double big = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
  for (double e : {-big, -1.0, -tiny, -0.0, 0.0, tiny, 0.03, 1.0, big})
    for (double de : {-big, -1.0, -tiny, -0.0, 0.0, tiny, 15.0, 1e3, big}) {
      const double d = f(e, de);
      EXPECT_TRUE(std::isfinite(d)) << e << ", " << de;
      EXPECT_LE(std::fabs(d), 15.0);
    }
  const auto m = run_checked(c);
  EXPECT_FALSE(m.diverged);
  // The same sets as a grid: a rule always fires (strong partition), still finite.
  nlohmann::json j = nlohmann::json::parse(text);
  j["fuzzy"]["rules"] = "grid";
  run_checked(ehs::parse_config(j, "inline.json"));
}

TEST(Faults, MinTNormZeroWeightAndNarrowSets) {
  // Sets narrower than anything the loop produces, with the min t-norm.
  const auto m = run_checked(cfg(R"({"controller": {"type": "sm"},
    "fuzzy": {"tnorm": "min", "centers_e": [-1e-12, 0, 1e-12], "centers_de": [-3e-12, -1e-12, 5e-300],
              "outputs": [-100, 0, 100]}})"));
  EXPECT_FALSE(m.diverged);
}

TEST(Faults, RandomSupplyAndConstantOffsetStayFinite) {
  for (const char* text : {R"({"controller": {"type": "fl"}, "plant": {"supply_fluctuation": {"profile": "random",
                               "amplitude": 0.99, "hold_s": 1e-3, "seed": 18446744073709551615}}})",
                           R"({"controller": {"type": "sm"}, "plant": {"supply_fluctuation": {"profile": "constant",
                               "amplitude": -0.99}}})"}) {
    SCOPED_TRACE(text);
    run_checked(cfg(text));
  }
}

}  // namespace
