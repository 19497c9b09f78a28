// Scenarios: Latin hypercube sampling, overrides, train/validation split, robust aggregates.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/tune/tuner.hpp"

namespace {

TEST(LatinHypercube, EveryDimensionHasOneSampleInEachStratum) {
  for (std::size_t n : {1u, 7u, 16u, 100u}) {
    const auto pts = ehs::latin_hypercube(n, 5, 42);
    ASSERT_EQ(pts.size(), n);
    for (std::size_t d = 0; d < 5; ++d) {
      std::set<std::size_t> strata;
      for (const auto& p : pts) {
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
        strata.insert(static_cast<std::size_t>(p[d] * static_cast<double>(n)));
      }
      EXPECT_EQ(strata.size(), n) << "n=" << n << " d=" << d;
    }
  }
}

TEST(LatinHypercube, SeedReproducibleAndSeedSensitive) {
  EXPECT_EQ(ehs::latin_hypercube(16, 3, 7), ehs::latin_hypercube(16, 3, 7));
  EXPECT_NE(ehs::latin_hypercube(16, 3, 7), ehs::latin_hypercube(16, 3, 8));
  // Dimensions are not copies of each other.
  const auto p = ehs::latin_hypercube(32, 2, 1);
  int same = 0;
  for (const auto& x : p) same += static_cast<int>(x[0] * 32) == static_cast<int>(x[1] * 32);
  EXPECT_LT(same, 8);
}

const char* kBase = R"({
  "controller": {"type": "sm"},
  "fuzzy": {},
  "scenarios": {
    "train": {"list": [{"name": "low Ps", "plant": {"Ps": 6.2e6}},
                       {"plant": {"supply_fluctuation": {"profile": "random", "seed": 3}}}],
              "sample": {"count": 4, "seed": 1, "ranges": {"plant.Mt": "±10%", "plant.supply_fluctuation.phase": [0, 3]}}},
    "validation": [{"name": "heavy", "plant": {"Mt": 300}}]
  }
})";

TEST(Scenarios, ListsAndSamplesBecomeSimulationSpecs) {
  const ehs::Config c = ehs::parse_config(nlohmann::json::parse(kBase), "s.json");
  ASSERT_EQ(c.train.size(), 1u + 2u + 4u);  // nominal + list + sample
  EXPECT_EQ(c.train[0].name, "nominal");
  EXPECT_EQ(c.train[1].name, "low Ps");
  EXPECT_EQ(c.train[1].spec.plant.Ps, 6.2e6);
  EXPECT_EQ(c.train[1].spec.model.params.Ps, 6.2e6);  // the override is the config value: model too
  EXPECT_EQ(c.train[2].spec.plant.supply.profile, ehs::FluctuationProfile::random);
  EXPECT_EQ(c.train[2].spec.plant.supply.seed, 3u);
  EXPECT_EQ(c.train[2].spec.plant.Mt, 250.0);  // untouched values stay
  for (std::size_t i = 3; i < 7; ++i) {
    EXPECT_GE(c.train[i].spec.plant.Mt, 225.0);
    EXPECT_LE(c.train[i].spec.plant.Mt, 275.0);
    EXPECT_GE(c.train[i].spec.plant.supply.phase, 0.0);
    EXPECT_LE(c.train[i].spec.plant.supply.phase, 3.0);
  }
  ASSERT_EQ(c.validation.size(), 1u);
  EXPECT_EQ(c.validation[0].spec.plant.Mt, 300.0);
  // The section survives the round trip through the resolved config (tuned JSON).
  const ehs::Config back = ehs::parse_config(ehs::to_json(c), "back.json");
  ASSERT_EQ(back.train.size(), c.train.size());
  for (std::size_t i = 0; i < c.train.size(); ++i) EXPECT_EQ(back.train[i].spec.plant.Mt, c.train[i].spec.plant.Mt);
}

std::string error_of(const std::string& text) {
  try {
    ehs::parse_config(nlohmann::json::parse(text), "bad.json");
  } catch (const ehs::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenarios, BadOverridesNameTheirPath) {
  EXPECT_EQ(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"train": [{"plant": {"Mtt": 3}}]}})"),
            "bad.json: /scenarios/train/0/plant/Mtt: names no config key; did you mean \"Mt\"? (expected a key of the resolved config)");
  EXPECT_NE(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"train": [{"plant": {"Mt": -3}}]}})")
                .find("bad.json: /scenarios/train/0/plant/Mt: is -3"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"train": [{"controller": {"lambda": 3}}]}})")
                .find("/scenarios/train/0/controller: cannot vary per scenario"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"train": {"sample": {"count": 3, "ranges": {"plant.kv": [2, 1]}}}}})")
                .find("/scenarios/train/sample/ranges/plant.kv: has lo = 2 > hi = 1"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"train": {"sample": {"count": 3, "ranges": {"plant.kvv": "±5%"}}}}})")
                .find("/scenarios/train/sample/ranges/plant.kvv: names no numeric config key"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"controller": {"type": "fl"}, "scenarios": {"trian": []}})").find("/scenarios/trian: unknown key; did you mean \"train\"?"),
            std::string::npos);
}

TEST(Scenarios, TuningReportsTrainingAndValidationMetrics) {
  ehs::Config c = ehs::parse_config(nlohmann::json::parse(kBase), "s.json");
  ehs::TuneOptions o;
  o.method = "cobyla";
  o.threads = 2;
  o.stop.max_evals = 20;
  const auto d = ehs::to_json(ehs::tune(c, o));
  ASSERT_TRUE(d.contains("validation"));
  EXPECT_EQ(d["tuned"]["scenarios"].size(), 7u);
  EXPECT_EQ(d["validation"]["tuned"]["metrics"]["mse"], d["validation"]["tuned"]["objective"]);  // one held-out scenario
  const double gap = d["validation"]["generalization_gap"];
  EXPECT_DOUBLE_EQ(gap, d["validation"]["tuned"]["objective"].get<double>() - d["tuned"]["objective"].get<double>());
  // The training objective is the mean of the per-scenario MSE, in order.
  double mean = 0;
  for (const auto& s : d["tuned"]["scenarios"]) mean += s["metrics"]["mse"].get<double>();
  EXPECT_DOUBLE_EQ(d["tuned"]["objective"].get<double>(), mean / 7);
}

TEST(Scenarios, WorstCaseAndCvarObjectives) {
  for (const char* agg : {"max", "cvar"}) {
    nlohmann::json j = nlohmann::json::parse(kBase);
    j["scenarios"]["aggregate"] = agg;
    j["scenarios"]["cvar_alpha"] = 0.3;  // worst ceil(0.3*7) = 3 of 7
    const ehs::Config c = ehs::parse_config(j, "s.json");
    const ehs::Parameterization p(*c.fuzzy, c.tuning, c.file);
    const ehs::Evaluator ev(p, ehs::training_scenarios(c), ehs::objective_spec(c), 2);
    const auto r = ev.evaluate(p.start());
    std::vector<double> mse;
    for (const auto& m : r.scenarios) mse.push_back(m.mse);
    std::sort(mse.rbegin(), mse.rend());
    const double expect = std::string(agg) == "max" ? mse[0] : (mse[0] + mse[1] + mse[2]) / 3;
    EXPECT_DOUBLE_EQ(r.objective, expect) << agg;
  }
}

}  // namespace
