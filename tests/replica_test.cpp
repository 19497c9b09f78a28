// tuning.replicas: the chaos-proof objective (K copies of each candidate's loop with kv perturbed
// by ~1e-9, aggregated) and the fresh perturbations every tuned result is re-evaluated on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/sim/simulator.hpp"
#include "ehs/tune/tuner.hpp"

namespace {

std::string paper(const std::string& f) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + f; }

ehs::Config with_tuning(const std::string& file, const nlohmann::json& tuning) {
  nlohmann::json j = ehs::read_json_file(paper(file));
  j["tuning"] = tuning;
  return ehs::parse_config(j, file);
}

ehs::TuneOptions quick(const std::string& method, int threads, int evals, std::uint64_t seed = 4) {
  ehs::TuneOptions o;
  o.method = method;
  o.threads = threads;
  o.seed = seed;
  o.stop.max_evals = evals;
  return o;
}

TEST(Replicas, PerturbationsAreSeededSmallAndStartWithTheNominalLoop) {
  const auto a = ehs::replica_perturbations(8, 1), b = ehs::replica_perturbations(8, 1), c = ehs::replica_perturbations(8, 2);
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a[0], 0.0);
  for (std::size_t r = 1; r < a.size(); ++r) {
    EXPECT_GT(std::fabs(a[r]), 0.0);
    EXPECT_LE(std::fabs(a[r]), 1e-9);
  }
  EXPECT_EQ(ehs::replica_perturbations(1, 7), std::vector<double>{0.0});
}

TEST(Replicas, FreshPerturbationsAreDisjointFromTheOptimizedOnes) {
  const auto used = ehs::replica_perturbations(8, 3);
  const auto fresh = ehs::fresh_perturbations(16, 3, used);
  ASSERT_EQ(fresh.size(), 16u);
  for (double d : fresh) {
    EXPECT_NE(d, 0.0);
    EXPECT_LE(std::fabs(d), 1e-9);
    EXPECT_EQ(std::count(used.begin(), used.end(), d), 0);
    EXPECT_EQ(std::count(fresh.begin(), fresh.end(), d), 1);
  }
  // An optimized value is never reused, even when it is handed in as "used".
  const auto fresh2 = ehs::fresh_perturbations(16, 3, {fresh[5]});
  EXPECT_EQ(std::count(fresh2.begin(), fresh2.end(), fresh[5]), 0);
  EXPECT_EQ(fresh2[5], fresh[6]);
}

TEST(Replicas, KReplicasThroughLanesEqualKScalarSimulations) {
  // FL + paired rules: the chaotic loop, where any difference in the operations would show.
  const ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  const ehs::Parameterization par(*c.fuzzy, c.tuning, c.file);
  const auto d = ehs::replica_perturbations(8, 11);
  for (auto agg : {ehs::ReplicaAggregate::median, ehs::ReplicaAggregate::mean, ehs::ReplicaAggregate::max}) {
    const ehs::Evaluator ev(par, {c.spec}, ehs::objective_spec(c), 2, {d, agg});
    const auto e = ev.evaluate(par.start());
    ASSERT_EQ(e.replica_metrics.size(), 8u);
    const auto comp = par.to_spec(par.start()).make();
    std::vector<double> mses;
    for (std::size_t r = 0; r < d.size(); ++r) {
      const ehs::Metrics m = ehs::simulate_metrics(ehs::perturb_kv(c.spec, d[r]), &comp);
      EXPECT_EQ(e.replica_metrics[r].mse, m.mse) << r;
      EXPECT_EQ(e.replica_metrics[r].chattering, m.chattering) << r;
      EXPECT_EQ(e.replica_metrics[r].effort, m.effort) << r;
      EXPECT_EQ(e.replica_objectives[r], m.mse) << r;  // no weights: the objective is the MSE
      mses.push_back(m.mse);
    }
    EXPECT_EQ(e.scenarios[0].mse, ehs::simulate_metrics(c.spec, &comp).mse);  // replica 0 is the nominal loop
    std::sort(mses.begin(), mses.end());
    double want = agg == ehs::ReplicaAggregate::max ? mses.back() : 0.5 * (mses[3] + mses[4]);
    if (agg == ehs::ReplicaAggregate::mean) {
      want = 0;
      for (double x : e.replica_objectives) want += x;  // in replica order
      want /= 8;
    }
    EXPECT_EQ(e.objective, want);
    // The loop is chaotic: the replicas really differ (MODEL.md section 8: percents).
    EXPECT_GT(mses.back() / mses.front() - 1, 1e-3);
  }
}

TEST(Replicas, OneReplicaIsExactlyTheNominalObjective) {
  const ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  const ehs::Parameterization par(*c.fuzzy, c.tuning, c.file);
  const ehs::Evaluator one(par, {c.spec}, ehs::objective_spec(c), 1, {ehs::replica_perturbations(1, 9), {}});
  const auto comp = par.to_spec(par.start()).make();
  EXPECT_EQ(one.evaluate(par.start()).objective, ehs::simulate_metrics(c.spec, &comp).mse);
}

TEST(Replicas, TuneIsBitIdenticalForAnyThreadCount) {
  const ehs::Config c = with_tuning("fl_equal.json", {{"replicas", 8}});
  const auto a = ehs::to_json(ehs::tune(c, quick("cobyla", 1, 25)));
  const auto b = ehs::to_json(ehs::tune(c, quick("cobyla", 2, 25)));
  EXPECT_EQ(a["config"]["fuzzy"], b["config"]["fuzzy"]);
  EXPECT_EQ(a["tuned"], b["tuned"]);
  EXPECT_EQ(a["history"], b["history"]);
  EXPECT_EQ(a["replicas"], b["replicas"]);
  EXPECT_EQ(a["fresh_perturbations"], b["fresh_perturbations"]);
}

TEST(Replicas, TunedResultReportsTheReplicaObjectiveAndFreshFigures) {
  const ehs::Config c = with_tuning("fl_equal.json", {{"replicas", 8}});
  const auto d = ehs::to_json(ehs::tune(c, quick("cobyla", 2, 20)));
  ASSERT_EQ(d["replicas"]["count"], 8);
  EXPECT_EQ(d["replicas"]["aggregate"], "median");
  // The reported objective is the median the search minimized; the nominal one is next to it.
  std::vector<double> v = d["replicas"]["tuned"]["objective"]["values"].get<std::vector<double>>();
  std::sort(v.begin(), v.end());
  EXPECT_EQ(d["tuned"]["objective"].get<double>(), 0.5 * (v[3] + v[4]));
  EXPECT_EQ(d["tuned"]["objective_nominal"].get<double>(), d["tuned"]["metrics"]["mse"].get<double>());
  EXPECT_EQ(d["per_start"][0]["objective"], d["tuned"]["objective"]);
  // Fresh perturbations: 16, disjoint from the optimized ones; median within [min, max].
  const auto opt = d["replicas"]["kv_relative"].get<std::vector<double>>();
  const auto fresh = d["fresh_perturbations"]["kv_relative"].get<std::vector<double>>();
  ASSERT_EQ(fresh.size(), 16u);
  for (double x : fresh) EXPECT_EQ(std::count(opt.begin(), opt.end(), x), 0);
  const auto& fm = d["fresh_perturbations"]["tuned"]["mse"];
  EXPECT_LE(fm["min"].get<double>(), fm["median"].get<double>());
  EXPECT_LE(fm["median"].get<double>(), fm["max"].get<double>());
  // The fresh figures are what 16 plain simulations of the tuned compensator give.
  const ehs::Config back = ehs::parse_config(d, "tuned.json");
  const auto comp = back.fuzzy->make();
  std::vector<double> mse;
  for (double x : fresh) mse.push_back(ehs::simulate_metrics(ehs::perturb_kv(back.spec, x), &comp).mse);
  EXPECT_EQ(fm["values"].get<std::vector<double>>(), mse);
  std::sort(mse.begin(), mse.end());
  EXPECT_EQ(fm["median"].get<double>(), 0.5 * (mse[7] + mse[8]));
}

TEST(Replicas, CeresRefusesReplicas) {
  const ehs::Config c = with_tuning("sm_sat_equal.json", {{"replicas", 4}});
  EXPECT_THROW(ehs::check_tunable(c, "ceres-lm"), ehs::ConfigError);
}

}  // namespace
