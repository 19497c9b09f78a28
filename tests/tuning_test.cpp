// Tuning: parameterization, evaluator, residual Jacobians, determinism across thread counts.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ehs/config/config.hpp"
#include "ehs/config/json_text.hpp"
#include "ehs/tune/ceres_search.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/optimizers/ceres_adapter.hpp"
#include "ehs/sim/lanes.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/residuals.hpp"
#include "ehs/tune/tuner.hpp"

namespace {

std::string paper(const std::string& name) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name; }

ehs::TuningSpec spec_with(bool odd) {
  ehs::TuningSpec t;
  t.odd = odd;
  return t;
}

TEST(Parameterization, OddSymmetryHasNineFreeValuesForSevenSets) {
  const ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  const ehs::Parameterization p(*c.fuzzy, spec_with(true), c.file);
  EXPECT_EQ(p.dim(), 9u);
  const ehs::Parameterization f(*c.fuzzy, spec_with(false), c.file);
  EXPECT_EQ(f.dim(), 21u);
}

TEST(Parameterization, RoundTripsTheFuzzySection) {
  for (const char* name : {"fl_equal.json", "fl_heuristic.json", "sm_sat_equal.json", "sm_sat_heuristic_grid.json"}) {
    const ehs::Config c = ehs::load_config(paper(name));
    for (bool odd : {true, false}) {
      const ehs::Parameterization p(*c.fuzzy, spec_with(odd), c.file);
      const ehs::FuzzySpec back = p.to_spec(p.start());
      ASSERT_EQ(back.centers_e.size(), c.fuzzy->centers_e.size());
      for (std::size_t i = 0; i < back.centers_e.size(); ++i) {
        EXPECT_NEAR(back.centers_e[i], c.fuzzy->centers_e[i], 1e-15) << name;
        EXPECT_NEAR(back.centers_de[i], c.fuzzy->centers_de[i], 1e-15) << name;
      }
      EXPECT_EQ(back.outputs, c.fuzzy->outputs) << name;
      // x -> spec -> x is exact up to one rounding of the increments.
      std::mt19937_64 rng(3);
      std::vector<double> x(p.dim());
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::uniform_real_distribution<double>(p.lower()[i], p.upper()[i])(rng);
      const std::vector<double> y = p.from_spec(p.to_spec(x));
      for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(y[i], x[i], 1e-14 * std::max(1.0, std::fabs(x[i])));
    }
  }
}

TEST(Parameterization, EveryPointInTheBoxGivesOrderedCentresWithTheMinimumGap) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  for (bool odd : {true, false}) {
    const ehs::Parameterization p(*c.fuzzy, spec_with(odd), c.file);
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 2000; ++trial) {
      std::vector<double> x(p.dim());
      for (std::size_t i = 0; i < x.size(); ++i) {
        // Include the box corners, where ordering is tightest.
        const int pick = static_cast<int>(rng() % 4);
        x[i] = pick == 0 ? p.lower()[i] : pick == 1 ? p.upper()[i]
                                                    : std::uniform_real_distribution<double>(p.lower()[i], p.upper()[i])(rng);
      }
      const ehs::FuzzySpec f = p.to_spec(x);
      const double gap_e = p.blocks()[0].gap, gap_de = p.blocks()[1].gap;
      for (std::size_t i = 1; i < f.centers_e.size(); ++i) {
        ASSERT_GE(f.centers_e[i] - f.centers_e[i - 1], gap_e * (1 - 1e-12));
        ASSERT_GE(f.centers_de[i] - f.centers_de[i - 1], gap_de * (1 - 1e-12));
      }
      if (odd) {
        for (std::size_t i = 0; i < f.centers_e.size(); ++i) ASSERT_EQ(f.centers_e[i], -f.centers_e[6 - i]);
        ASSERT_EQ(f.outputs[3], 0.0);
        for (std::size_t i = 0; i < 7; ++i) ASSERT_EQ(f.outputs[i], -f.outputs[6 - i]);
      }
      // The loader accepts every proposal (sorted, distinct).
      nlohmann::json j = ehs::to_json(c);
      j["fuzzy"] = ehs::to_json(f);
      ASSERT_NO_THROW(ehs::parse_config(j, "proposal"));
    }
  }
}

TEST(Parameterization, OutermostCentreConstraintIsTheSumOfIncrements) {
  const ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  const ehs::Parameterization p(*c.fuzzy, spec_with(true), c.file);
  ASSERT_EQ(p.num_constraints(), 2u);
  std::vector<double> g(2);
  p.constraints(p.start(), g);
  EXPECT_NEAR(g[0], 0.12 - 4 * 0.12, 1e-15);  // outermost 0.12, default bound 4x
  EXPECT_NEAR(g[1], 0.03 - 4 * 0.03, 1e-15);
}

TEST(Parameterization, RejectsAStartThatIsNotOddSymmetric) {
  ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  c.fuzzy->centers_e[0] = -0.13;
  try {
    ehs::Parameterization p(*c.fuzzy, spec_with(true), "cfg.json");
    FAIL() << "expected a ConfigError";
  } catch (const ehs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.json: /fuzzy/centers_e: is not odd-symmetric"), std::string::npos) << e.what();
  }
}

TEST(Evaluator, SameResultsForAnyThreadCountAndOrder) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  const ehs::Parameterization p(*c.fuzzy, c.tuning, c.file);
  std::vector<ehs::SimSpec> scen(3, c.spec);
  scen[1].plant.supply.phase = 1.0;
  scen[2].plant.supply.amplitude = 0.05;
  const auto pts = ehs::start_points(p.start(), p.lower(), p.upper(), 5, 9);
  const ehs::Evaluator one(p, scen, {}, 1), two(p, scen, {}, 2);
  const auto a = one.evaluate(pts), b = two.evaluate(pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(a[i].objective, b[i].objective);
    for (std::size_t s = 0; s < scen.size(); ++s) {
      EXPECT_EQ(a[i].scenarios[s].mse, b[i].scenarios[s].mse);
      EXPECT_EQ(a[i].scenarios[s].mse, one.simulate_one(pts[i], s).mse);
    }
    double mean = 0;
    for (const auto& m : a[i].scenarios) mean += m.mse;
    EXPECT_DOUBLE_EQ(a[i].objective, mean / 3);
  }
}

TEST(Evaluator, AggregatesMeanMaxAndCvar) {
  const std::vector<double> costs = {1, 5, 3, 2};
  ehs::ObjectiveSpec o;
  EXPECT_DOUBLE_EQ(ehs::aggregate_costs(costs, o), 11.0 / 4);
  o.aggregate = ehs::Aggregate::max;
  EXPECT_DOUBLE_EQ(ehs::aggregate_costs(costs, o), 5.0);
  o.aggregate = ehs::Aggregate::cvar;
  o.cvar_alpha = 0.5;  // worst 2 of 4
  EXPECT_DOUBLE_EQ(ehs::aggregate_costs(costs, o), 4.0);
  o.cvar_alpha = 0.1;  // at least one scenario
  EXPECT_DOUBLE_EQ(ehs::aggregate_costs(costs, o), 5.0);
}

TEST(Evaluator, DivergingCandidateGivesAFinitePenalty) {
  ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  c.spec.sim.x_limit = 0.05;  // FL + fuzzy leaves 5 cm of error within the first seconds
  const ehs::Parameterization p(*c.fuzzy, c.tuning, c.file);
  ehs::ObjectiveSpec o;
  o.divergence_penalty = 3.0;
  const ehs::Evaluator ev(p, {c.spec}, o, 1);
  std::vector<double> x = p.upper();  // the most aggressive corner
  const auto r = ev.evaluate(x);
  ASSERT_TRUE(r.any_diverged);
  ASSERT_TRUE(std::isfinite(r.objective));
  const double frac = r.scenarios[0].diverged_at_s / c.spec.sim.horizon_s;
  EXPECT_DOUBLE_EQ(r.objective, 3.0 * (2.0 - frac));
  EXPECT_GT(r.objective, 3.0);
  const ehs::TuningProblem prob(ev);
  EXPECT_TRUE(std::isfinite(prob.fitness(x)));
}

// The Jet Jacobian of the trajectory residuals against central differences, at the start point
// of a smooth (non-chaotic) closed loop: SM (sat) + grid rules.
TEST(CeresResiduals, AutodiffJacobianMatchesCentralDifferences) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal_grid.json"));
  const ehs::Parameterization p(*c.fuzzy, c.tuning, c.file);
  const std::size_t n = ehs::window_samples(c.spec);
  const auto res = std::make_shared<const ehs::ScenarioResiduals>(
      ehs::ScenarioResiduals{c.spec, p, 1.0 / std::sqrt(static_cast<double>(n)), n});
  const int dim = static_cast<int>(p.dim());
  ehs::CeresOptions ao, no;
  no.jacobian = ehs::CeresJacobian::numeric;
  no.numeric_relative_step = 1e-5;  // at 1e-6 the kinks of the loop (dead zone, sat) add 2e-5 of noise
  no.threads = 2;
  std::unique_ptr<ceres::CostFunction> ad(ehs::make_cost_function(res, dim, ao, nullptr));
  std::unique_ptr<ceres::CostFunction> nd(ehs::make_cost_function(res, dim, no, nullptr));
  const std::vector<double> x = p.start();
  const double* params[1] = {x.data()};
  std::vector<double> ra(n), rn(n), Ja(n * dim), Jn(n * dim);
  double* ja[1] = {Ja.data()};
  double* jn[1] = {Jn.data()};
  ASSERT_TRUE(ad->Evaluate(params, ra.data(), ja));
  ASSERT_TRUE(nd->Evaluate(params, rn.data(), jn));
  // The Jet value part is the double simulation up to rounding: Ceres divides by multiplying
  // with the reciprocal, so bits may differ; the closed loop here is not chaotic.
  for (std::size_t i = 0; i < n; ++i) ASSERT_NEAR(ra[i], rn[i], 1e-10 * std::fabs(rn[i]) + 1e-18) << i;
  double ss = 0;
  for (double r : ra) ss += r * r;
  EXPECT_NEAR(ss, ehs::run_config(c).mse, 1e-12 * ss);
  for (int j = 0; j < dim; ++j) {
    double diff = 0, norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      diff += (Ja[i * dim + j] - Jn[i * dim + j]) * (Ja[i * dim + j] - Jn[i * dim + j]);
      norm += Jn[i * dim + j] * Jn[i * dim + j];
    }
    ASSERT_GT(norm, 0.0) << "column " << j;
    EXPECT_LT(std::sqrt(diff / norm), 1e-5) << "column " << j << " (" << p.names()[j] << ")";
  }
}

ehs::TuneOptions quick(const std::string& method, int threads, int starts, int evals) {
  ehs::TuneOptions o;
  o.method = method;
  o.threads = threads;
  o.starts = starts;
  o.seed = 5;
  o.stop.max_evals = evals;
  return o;
}

TEST(Tune, OneAndTwoThreadsGiveIdenticalResults) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  // cobyla multi-start runs its starts in parallel; neldermead too; sbplx serially.
  for (const char* m : {"cobyla", "sbplx"}) {
    const auto a = ehs::to_json(ehs::tune(c, quick(m, 1, 3, 40)));
    const auto b = ehs::to_json(ehs::tune(c, quick(m, 2, 3, 40)));
    EXPECT_EQ(a["config"]["fuzzy"], b["config"]["fuzzy"]) << m;
    EXPECT_EQ(a["tuned"]["objective"], b["tuned"]["objective"]) << m;
    EXPECT_EQ(a["evaluations"], b["evaluations"]) << m;
    EXPECT_EQ(a["history"], b["history"]) << m;
  }
}

TEST(Tune, ParallelMultiStartEqualsSerial) {
  // Each start alone (starts=1 from its point) equals the same start inside a parallel run.
  const ehs::Config c = ehs::load_config(paper("fl_equal_grid.json"));
  const auto par = ehs::to_json(ehs::tune(c, quick("neldermead", 2, 4, 30)));
  const auto ser = ehs::to_json(ehs::tune(c, quick("neldermead", 1, 4, 30)));
  EXPECT_EQ(par["per_start"], ser["per_start"]);
}

TEST(Tune, CeresNumericIsThreadCountInvariant) {
  ehs::Config c = ehs::load_config(paper("sm_sat_equal_grid.json"));
  c.tuning.ceres_first_horizon_s = 0;  // one plain solve (the continuation has its own thread-count test)
  const auto a = ehs::to_json(ehs::tune(c, quick("ceres-lm-numeric", 1, 1, 30)));
  const auto b = ehs::to_json(ehs::tune(c, quick("ceres-lm-numeric", 2, 1, 30)));
  EXPECT_EQ(a["config"]["fuzzy"], b["config"]["fuzzy"]);
  EXPECT_EQ(a["tuned"]["objective"], b["tuned"]["objective"]);
}

TEST(Tune, CeresHorizonContinuationBeatsPlainCeresAndTheStart) {
  // FL + paired rules (chaotic over the full horizon): plain LM stops after a few iterations at
  // 384 % of the heuristic set's MSE; solved from 2 s up, it ends far below the heuristic set.
  ehs::Config plain_c = ehs::load_config(paper("fl_equal.json"));
  plain_c.tuning.ceres_first_horizon_s = 0;
  const ehs::Config cont_c = ehs::load_config(paper("fl_equal.json"));  // the default: 2 s, x2
  const auto plain = ehs::to_json(ehs::tune(plain_c, quick("ceres-lm", 2, 1, 300)));
  const auto cont = ehs::to_json(ehs::tune(cont_c, quick("ceres-lm", 2, 1, 300)));
  EXPECT_FALSE(plain.contains("ceres_continuation"));
  const double m_plain = plain["tuned"]["metrics"]["mse"], m_cont = cont["tuned"]["metrics"]["mse"];
  const double m_start = cont["start"]["metrics"]["mse"], m_ref = cont["reference"]["metrics"]["mse"];
  EXPECT_LE(m_cont, m_plain);
  EXPECT_LE(m_cont, m_start);
  EXPECT_LT(m_cont, 0.5 * m_ref);  // measured: 8.5 % of the heuristic set (plain: 384 %)
  EXPECT_GT(m_plain, m_ref);
  // Stage 0 is the plain solve (the same run as `plain`), then 2, 4, ..., 32 s and the full
  // horizon; the tuned point is the best of them and the start.
  const auto& st = cont["ceres_continuation"]["stages"];
  ASSERT_EQ(st.size(), 7u);
  EXPECT_EQ(st[0]["horizon_s"].get<double>(), cont_c.spec.sim.horizon_s);
  EXPECT_EQ(st[0]["objective"].get<double>(), plain["tuned"]["objective"].get<double>());
  EXPECT_EQ(st[1]["horizon_s"].get<double>(), 2.0);
  EXPECT_EQ(st[6]["horizon_s"].get<double>(), cont_c.spec.sim.horizon_s);
  double best = m_start;
  for (const auto& x : st) best = std::min(best, x["objective"].get<double>());
  EXPECT_EQ(cont["tuned"]["objective"].get<double>(), best);
  // The tuned metrics are the full horizon's: a plain simulation of the document replays them.
  EXPECT_EQ(ehs::run_config(ehs::parse_config(cont, "tuned.json")).mse, m_cont);
}

TEST(Tune, CeresContinuationIsThreadCountInvariant) {
  const ehs::Config c = ehs::load_config(paper("fl_equal.json"));
  const auto a = ehs::to_json(ehs::tune(c, quick("ceres-lm", 1, 1, 100)));
  const auto b = ehs::to_json(ehs::tune(c, quick("ceres-lm", 2, 1, 100)));
  ASSERT_TRUE(a.contains("ceres_continuation"));
  EXPECT_EQ(a["config"]["fuzzy"], b["config"]["fuzzy"]);
  EXPECT_EQ(a["tuned"]["objective"], b["tuned"]["objective"]);
  EXPECT_EQ(a["evaluations"], b["evaluations"]);
  EXPECT_EQ(a["ceres_continuation"], b["ceres_continuation"]);
}

TEST(Tune, CeresContinuationOptionIsValidated) {
  auto msg = [](const nlohmann::json& v) {
    nlohmann::json j = ehs::read_json_file(paper("fl_equal.json"));
    j["tuning"] = {{"ceres_continuation", v}};
    try {
      ehs::parse_config(j, "c.json");
    } catch (const ehs::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg({{"factor", 1}}).rfind("c.json: /tuning/ceres_continuation/factor: ", 0), 0u) << msg({{"factor", 1}});
  EXPECT_EQ(msg({{"first_horizon_s", 0}}).rfind("c.json: /tuning/ceres_continuation/first_horizon_s: ", 0), 0u);
  EXPECT_EQ(msg({{"first_horizon_s", -2}}).rfind("c.json: /tuning/ceres_continuation/first_horizon_s: ", 0), 0u);
  EXPECT_EQ(msg({{"frist_horizon_s", 2}}).rfind("c.json: /tuning/ceres_continuation/frist_horizon_s: ", 0), 0u);
  EXPECT_EQ(msg("on"), "c.json: /tuning/ceres_continuation: is a string (expected true, false, or "
                       "{\"first_horizon_s\": s > 0, \"factor\": f > 1})");
  for (const auto& v : {nlohmann::json({{"factor", 1}}), nlohmann::json("on"), nlohmann::json(3)})
    EXPECT_EQ(msg(v).find('\n'), std::string::npos);
  // Off and a custom schedule round-trip through the config JSON; the default is not written.
  const ehs::Config off = ehs::parse_config([] {
    nlohmann::json j = ehs::read_json_file(paper("fl_equal.json"));
    j["tuning"] = {{"ceres_continuation", false}};
    return j;
  }(), "c.json");
  EXPECT_EQ(off.tuning.ceres_first_horizon_s, 0.0);
  EXPECT_EQ(ehs::to_json(off)["tuning"]["ceres_continuation"], false);
  nlohmann::json j = ehs::read_json_file(paper("fl_equal.json"));
  j["tuning"] = {{"ceres_continuation", {{"first_horizon_s", 5}, {"factor", 3}}}};
  const ehs::Config custom = ehs::parse_config(j, "c.json");
  EXPECT_EQ(custom.tuning.ceres_first_horizon_s, 5.0);
  EXPECT_EQ(custom.tuning.ceres_horizon_factor, 3.0);
  EXPECT_EQ(ehs::to_json(custom)["tuning"]["ceres_continuation"]["factor"], 3.0);
  EXPECT_FALSE(ehs::to_json(ehs::load_config(paper("fl_equal.json")))["tuning"].contains("ceres_continuation"));
  EXPECT_EQ(ehs::continuation_horizons(5, 3, 62.8), (std::vector<double>{5, 15, 45, 62.8}));
  EXPECT_EQ(ehs::continuation_horizons(0, 2, 62.8), (std::vector<double>{62.8}));
}

TEST(Tune, CobylaBeatsTheHeuristicSetOnTheSmPreset) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  const auto d = ehs::to_json(ehs::tune(c, quick("cobyla", 2, 1, 400)));
  const double tuned = d["tuned"]["metrics"]["mse"], ref = d["reference"]["metrics"]["mse"];
  EXPECT_LT(tuned, 0.05 * ref);  // issue target: at most 5 % of the heuristic set's MSE
  EXPECT_TRUE(d["complete"].get<bool>());
  // The document's tuned metrics are what a plain simulation of its config gives.
  const ehs::Config back = ehs::parse_config(d, "tuned.json");
  EXPECT_EQ(ehs::run_config(back).mse, tuned);
  EXPECT_EQ(d["sensitivity"]["mse"].size(), 8u);
  EXPECT_LE(d["sensitivity"]["mse_min"].get<double>(), d["sensitivity"]["mse_max"].get<double>());
}

TEST(Tune, SensitivityTellsARobustValleyFromAChaoticLoop) {
  // With one evaluation the "tuned" point is the start. SM (sat) + grid is well behaved (MODEL.md
  // section 8: 1e-8), FL + paired rules is chaotic (1-8 % under 1e-10 changes of kv).
  const auto smooth = ehs::to_json(ehs::tune(ehs::load_config(paper("sm_sat_equal_grid.json")), quick("cobyla", 2, 1, 1)));
  const auto chaotic = ehs::to_json(ehs::tune(ehs::load_config(paper("fl_equal.json")), quick("cobyla", 2, 1, 1)));
  EXPECT_LT(smooth["sensitivity"]["relative_spread"].get<double>(), 1e-6);
  EXPECT_GT(chaotic["sensitivity"]["relative_spread"].get<double>(), 1e-3);
  for (const auto& d : {smooth, chaotic}) {
    ASSERT_EQ(d["sensitivity"]["mse"].size(), 8u);
    for (const auto& v : d["sensitivity"]["mse"]) EXPECT_TRUE(std::isfinite(v.get<double>()));
  }
}

TEST(Tune, ChatteringWeightTradesMseForChattering) {
  ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  const auto plain = ehs::to_json(ehs::tune(c, quick("cobyla", 2, 1, 300)));
  c.tuning.w_chattering = 1e-7;  // m^2 per V/s: 100 V/s costs as much as MSE 1e-5
  const auto weighted = ehs::to_json(ehs::tune(c, quick("cobyla", 2, 1, 300)));
  const double ch0 = plain["tuned"]["metrics"]["chattering"], ch1 = weighted["tuned"]["metrics"]["chattering"];
  const double m0 = plain["tuned"]["metrics"]["mse"], m1 = weighted["tuned"]["metrics"]["mse"];
  EXPECT_LT(ch1, 0.8 * ch0);
  EXPECT_GT(m1, m0);
}

TEST(Tune, RejectsChatteringWeightForLeastSquares) {
  ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  c.tuning.w_chattering = 1e-6;
  EXPECT_THROW(ehs::tune(c, quick("ceres-lm", 1, 1, 10)), ehs::ConfigError);
}

TEST(Tune, ProgressCallbackInterruptsAndFlagsIncomplete) {
  const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
  auto o = quick("cobyla", 1, 1, 500);
  o.progress = [](int evals, double) { return evals < 12; };
  const auto d = ehs::to_json(ehs::tune(c, o));
  EXPECT_FALSE(d["complete"].get<bool>());
  EXPECT_EQ(d["evaluations"].get<int>(), 12);
  EXPECT_TRUE(std::isfinite(d["tuned"]["metrics"]["mse"].get<double>()));
}

TEST(Tune, StartPointsAreSeededAndInsideTheBox) {
  const std::vector<double> x0 = {0.5, 0.5}, lo = {0, -1}, hi = {1, 1};
  const auto a = ehs::start_points(x0, lo, hi, 16, 3), b = ehs::start_points(x0, lo, hi, 16, 3),
             c = ehs::start_points(x0, lo, hi, 16, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a[0], x0);
  for (const auto& p : a)
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_GE(p[i], lo[i]);
      EXPECT_LE(p[i], hi[i]);
    }
}

}  // namespace

namespace {

// Precomputed supply/trajectory tables must not change a single bit, even on the chaotic loop.
TEST(SimTables, RunsWithTablesAreBitIdenticalToRunsWithout) {
  for (const char* name : {"fl_equal.json", "sm_sign.json", "sm_sat_equal_grid.json"}) {
    ehs::Config c = ehs::load_config(paper(name));
    for (const char* profile : {"sine", "random"}) {
      c.spec.plant.supply.profile =
          std::string(profile) == "sine" ? ehs::FluctuationProfile::sine : ehs::FluctuationProfile::random;
      c.spec.plant.supply.hold_s = 0.7;
      c.spec.tables.reset();
      const ehs::Metrics a = ehs::run_config(c);
      c.spec.tables = ehs::make_tables(c.spec);
      const ehs::Metrics b = ehs::run_config(c);
      EXPECT_EQ(a.mse, b.mse) << name << " " << profile;
      EXPECT_EQ(a.chattering, b.chattering) << name << " " << profile;
      EXPECT_EQ(a.std_x, b.std_x) << name << " " << profile;
      c.spec.tables.reset();
    }
  }
}

}  // namespace

namespace {

// Lane-batched simulations are bit-identical to each simulation alone, whatever else shares
// the batch (other plants, compensators, no compensator, a lane that diverges early).
TEST(Lanes, EachLaneIsBitIdenticalToItsSimulationAlone) {
  const char* names[] = {"fl_equal.json", "fl_heuristic.json", "sm_sat_equal.json", "sm_sign.json",
                         "fl.json",       "sm_sat_equal_grid.json", "fl_heuristic_grid.json", "fl_equal.json"};
  std::vector<ehs::Config> cs;
  for (const char* n : names) cs.push_back(ehs::load_config(paper(n)));
  cs[4].spec.sim.x_limit = 0.02;  // FL alone leaves the 2 cm band early: this lane diverges
  cs[7].spec.plant.Mt = 300;      // a different plant
  cs[7].spec.model = ehs::NominalModel(cs[7].spec.plant);
  cs[7].spec.tables = ehs::make_tables(cs[7].spec);
  std::vector<ehs::TskCompensator<double>> comps;
  for (const auto& c : cs) comps.push_back(c.fuzzy ? c.fuzzy->make() : ehs::TskCompensator<double>());
  const ehs::SimSpec* specs[8];
  const ehs::TskCompensator<double>* fz[8];
  for (int l = 0; l < 8; ++l) {
    specs[l] = &cs[l].spec;
    fz[l] = cs[l].fuzzy ? &comps[l] : nullptr;
  }
  ehs::Metrics out[8];
  ehs::simulate_lanes(specs, fz, out, 8);
  for (int l = 0; l < 8; ++l) {
    const ehs::Metrics alone = ehs::simulate_metrics(*specs[l], fz[l]);
    EXPECT_EQ(out[l].mse, alone.mse) << names[l];
    EXPECT_EQ(out[l].chattering, alone.chattering) << names[l];
    EXPECT_EQ(out[l].effort, alone.effort) << names[l];
    EXPECT_EQ(out[l].samples, alone.samples) << names[l];
    EXPECT_EQ(out[l].diverged, alone.diverged) << names[l];
    EXPECT_EQ(out[l].diverged_at_s, alone.diverged_at_s) << names[l];
  }
  EXPECT_TRUE(out[4].diverged);
  // Fewer lanes than the maximum, and one lane.
  ehs::simulate_lanes(specs + 1, fz + 1, out, 3);
  EXPECT_EQ(out[0].mse, ehs::simulate_metrics(*specs[1], fz[1]).mse);
  EXPECT_EQ(out[2].mse, ehs::simulate_metrics(*specs[3], fz[3]).mse);
}

}  // namespace
