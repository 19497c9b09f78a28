// The epsilon-constraint MSE-chattering front (`ehstune pareto --levels K`, issue 12).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/front.hpp"

namespace {

std::string paper(const std::string& f) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + f; }

TEST(Front, LevelsAreEvenlySpacedAndIncludeTheReference) {
  EXPECT_EQ(ehs::front_levels(0, 30, 4, 15), (std::vector<double>{0, 10, 15, 20, 30}));
  EXPECT_EQ(ehs::front_levels(0, 30, 4, 10), (std::vector<double>{0, 10, 20, 30}));   // already a level
  EXPECT_EQ(ehs::front_levels(0, 30, 4, 45), (std::vector<double>{0, 10, 20, 30}));   // outside: not added
  EXPECT_EQ(ehs::front_levels(1, 2, 2, NAN), (std::vector<double>{1, 2}));
}

TEST(Front, EpsilonFrontIsMonotoneNonDominatedSpansTheRangeAndCoversTheReference) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  ehs::FrontOptions o;
  o.levels = 4;
  o.tune.method = "cobyla";
  o.tune.threads = 2;
  o.tune.stop.max_evals = 40;
  std::vector<nlohmann::json> docs;
  o.on_level = [&](std::size_t, const nlohmann::json& d) { docs.push_back(d); };
  const nlohmann::json f = ehs::epsilon_front(c, o);
  const auto levels = f["levels"].get<std::vector<double>>();
  const auto& pts = f["points"];
  ASSERT_EQ(levels.size(), 5u);  // 4 even levels + the reference's
  ASSERT_EQ(pts.size(), levels.size());
  ASSERT_EQ(docs.size(), levels.size());
  // Spans the uncompensated loop's chattering up to the unconstrained optimum's.
  ehs::Config none = c;
  none.fuzzy.reset();
  ehs::Config ref = c;
  ref.fuzzy = c.reference;
  EXPECT_EQ(levels.front(), ehs::run_config(none).chattering);
  EXPECT_EQ(levels.back(), f["unconstrained"]["chattering"].get<double>());
  EXPECT_GT(levels.back(), 3 * ehs::run_config(ref).chattering);  // the optimum chatters far more
  // Covers the reference chattering: it is a level.
  const double ch_ref = ehs::run_config(ref).chattering;
  EXPECT_EQ(f["reference_chattering"].get<double>(), ch_ref);
  EXPECT_EQ(std::count(levels.begin(), levels.end(), ch_ref), 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    EXPECT_TRUE(p["feasible"].get<bool>()) << i;
    EXPECT_LE(p["chattering"].get<double>(), levels[i] * (1 + 1e-9)) << i;
    EXPECT_TRUE(p["on_front"].get<bool>()) << i;
    EXPECT_TRUE(p["fresh_mse_median"].is_number()) << i;
    // Each point is its level's tuned result, which replays to the same metrics.
    EXPECT_EQ(ehs::run_config(ehs::parse_config(docs[i], "level.json")).mse, p["mse"].get<double>()) << i;
    if (i > 0) {
      EXPECT_LE(p["mse"].get<double>(), pts[i - 1]["mse"].get<double>()) << i;  // monotone
      EXPECT_GE(p["chattering"].get<double>(), pts[i - 1]["chattering"].get<double>() * (1 - 1e-12)) << i;
    }
  }
  // The front really trades: the top is far better than the bottom.
  EXPECT_LT(pts.back()["mse"].get<double>(), 0.01 * pts.front()["mse"].get<double>());
}

TEST(Front, CeresMethodsAreRefusedBeforeAnyWork) {
  ehs::FrontOptions o;
  o.tune.method = "ceres-lm";
  EXPECT_THROW(ehs::epsilon_front(ehs::load_config(paper("sm_sat_equal.json")), o), ehs::ConfigError);
}

}  // namespace
