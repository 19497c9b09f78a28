// Benchmarks of the tuning layer: lane-batched evaluation, the 16-scenario objective on 1 and 2
// threads, and the Ceres residual+Jacobian cost against a plain simulation. Paired benchmarks
// time both sides inside every iteration and report the ratio as a counter, so that a busy
// machine moves both sides together.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/optimizers/ceres_adapter.hpp"
#include "ehs/sim/lanes.hpp"
#include "ehs/tune/residuals.hpp"
#include "ehs/tune/tuner.hpp"
// The lane kernel's private interface, for the lane floor below.
#include "../src/sim/lane_kernel.hpp"

namespace {

using namespace ehs;
using clk = std::chrono::steady_clock;

Config paper(const char* name) { return load_config(std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name); }

double seconds(clk::time_point a, clk::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// 8 FL + heuristic simulations in lanes, per simulation; counter: ratio to one simulation alone.
void BM_LanesPerSimulation(benchmark::State& st) {
  Config c = paper("fl_heuristic.json");
  c.spec.tables = make_tables(c.spec);
  const auto comp = c.fuzzy->make();
  const SimSpec* specs[kMaxLanes];
  const TskCompensator<double>* fz[kMaxLanes];
  const int L = static_cast<int>(st.range(0));
  for (int l = 0; l < L; ++l) {
    specs[l] = &c.spec;
    fz[l] = &comp;
  }
  Metrics out[kMaxLanes];
  double t_lanes = 0, t_alone = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    simulate_lanes(specs, fz, out, L);
    const auto b = clk::now();
    benchmark::DoNotOptimize(simulate_metrics(c.spec, &comp));
    const auto d = clk::now();
    t_lanes += seconds(a, b) / L;
    t_alone += seconds(b, d);
    benchmark::DoNotOptimize(out);
  }
  st.counters["ms_per_sim_lanes"] = 1e3 * t_lanes / st.iterations();
  st.counters["ms_per_sim_alone"] = 1e3 * t_alone / st.iterations();
  st.counters["lanes_over_alone"] = t_lanes / t_alone;
}
BENCHMARK(BM_LanesPerSimulation)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same 8 lanes on each instruction set this CPU offers (BM_LanesPerSimulation uses the
// widest); the results are bit-identical, only the time differs.
void BM_LanesIsa(benchmark::State& st, const std::string& isa) {
  Config c = paper("fl_heuristic.json");
  c.spec.tables = make_tables(c.spec);
  const auto comp = c.fuzzy->make();
  const SimSpec* specs[kMaxLanes];
  const TskCompensator<double>* fz[kMaxLanes];
  for (int l = 0; l < kMaxLanes; ++l) {
    specs[l] = &c.spec;
    fz[l] = &comp;
  }
  Metrics out[kMaxLanes];
  set_lane_isa(isa);
  double t = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    simulate_lanes(specs, fz, out, kMaxLanes);
    t += seconds(a, clk::now()) / kMaxLanes;
    benchmark::DoNotOptimize(out);
  }
  set_lane_isa("");
  st.counters["ms_per_sim_lanes"] = 1e3 * t / st.iterations();
}

// The lane floor: only the plant steps of 8 lanes over the FL + fuzzy horizon (62830 RK4 steps,
// supply read from the shared table), v = 1 V held, no controller, compensator or metrics.
void BM_LanesFloor(benchmark::State& st, int ops_index) {
  Config c = paper("fl_heuristic.json");
  c.spec.tables = make_tables(c.spec);
  const std::size_t steps = c.spec.last_sample() * static_cast<std::size_t>(c.spec.steps_per_sample());
  const detail::LaneOps& ops = detail::lane_ops(ops_index);
  detail::LaneBatch b;
  b.n = kMaxLanes;
  for (int l = 0; l < kMaxLanes; ++l) {
    b.spec[l] = &c.spec;
    b.coef[l] = loop_coefficients(c.spec);
  }
  b.shared = c.spec.tables.get();
  detail::resolve_timing(b);
  double t = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    benchmark::DoNotOptimize(ops.plant_steps(b, steps, 1.0));
    t += seconds(a, clk::now()) / kMaxLanes;
  }
  st.counters["ms_per_sim_floor"] = 1e3 * t / st.iterations();
}

const bool kLaneIsaBenchmarks = [] {
  for (int i = 0; i < detail::lane_ops_count(); ++i) {
    if (!detail::lane_ops_available(i)) continue;
    const std::string isa = detail::lane_ops(i).name;
    benchmark::RegisterBenchmark(("BM_LanesIsa/" + isa).c_str(), BM_LanesIsa, isa)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_LanesFloor/" + isa).c_str(), BM_LanesFloor, i)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return true;
}();

// One objective evaluation over 16 Latin-hypercube scenarios; counter: 1-thread / 2-thread time.
void BM_Objective16Scenarios(benchmark::State& st) {
  Config c = load_config(std::string(EHS_SOURCE_DIR) + "/configs/robust/sm_robust.json");
  std::vector<SimSpec> specs;
  for (const auto& s : c.validation) specs.push_back(s.spec);  // 16 held-out scenarios
  const Parameterization par(*c.fuzzy, c.tuning, c.file);
  const Evaluator one(par, specs, objective_spec(c), 1), two(par, specs, objective_spec(c), 2);
  double t1 = 0, t2 = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    benchmark::DoNotOptimize(one.evaluate(par.start()).objective);
    const auto b = clk::now();
    benchmark::DoNotOptimize(two.evaluate(par.start()).objective);
    const auto d = clk::now();
    t1 += seconds(a, b);
    t2 += seconds(b, d);
  }
  st.counters["ms_1_thread"] = 1e3 * t1 / st.iterations();
  st.counters["ms_2_threads"] = 1e3 * t2 / st.iterations();
  st.counters["speedup_2_threads"] = t1 / t2;
}
BENCHMARK(BM_Objective16Scenarios)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// One Ceres residual+Jacobian evaluation (autodiff or parallel central differences) against one
// plain simulation of the same config; counter: jacobian_over_sim (target: <= free parameters).
void BM_CeresJacobian(benchmark::State& st) {
  const bool numeric = st.range(0) != 0;
  const Config c = paper("sm_sat_equal.json");
  const Parameterization par(*c.fuzzy, c.tuning, c.file);
  const std::size_t n = window_samples(c.spec);
  auto res = std::make_shared<const ScenarioResiduals>(ScenarioResiduals{c.spec, par, 1.0 / std::sqrt(double(n)), n});
  CeresOptions o;
  o.jacobian = numeric ? CeresJacobian::numeric : CeresJacobian::autodiff;
  o.threads = 1;
  const int dim = static_cast<int>(par.dim());
  std::unique_ptr<ceres::CostFunction> f(make_cost_function(res, dim, o, nullptr));
  const std::vector<double> x = par.start();
  const double* p[1] = {x.data()};
  std::vector<double> r(n), J(n * dim);
  double* jac[1] = {J.data()};
  const auto comp = c.fuzzy->make();
  double tj = 0, ts = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    benchmark::DoNotOptimize(f->Evaluate(p, r.data(), jac));
    const auto b = clk::now();
    benchmark::DoNotOptimize(simulate_metrics(c.spec, &comp));
    const auto d = clk::now();
    tj += seconds(a, b);
    ts += seconds(b, d);
  }
  st.counters["free_parameters"] = dim;
  st.counters["ms_jacobian"] = 1e3 * tj / st.iterations();
  st.counters["ms_plain_sim"] = 1e3 * ts / st.iterations();
  st.counters["jacobian_over_sim"] = tj / ts;
}
BENCHMARK(BM_CeresJacobian)->Arg(0)->Arg(1)->ArgName("numeric")->Unit(benchmark::kMillisecond)->UseRealTime();

// The chaos-proof objective (tuning.replicas = 8): one candidate on the nominal loop and 7 kv
// replicas, run together through the lanes on one thread, against one nominal simulation.
// Counter replicas_over_nominal: the target is <= 1.5.
void BM_ReplicaObjective8(benchmark::State& st) {
  const Config c = paper(st.range(0) ? "sm_sat_equal.json" : "fl_equal.json");
  const Parameterization par(*c.fuzzy, c.tuning, c.file);
  const Evaluator rep(par, {c.spec}, objective_spec(c), 1, {replica_perturbations(8, 0), ReplicaAggregate::median});
  const Evaluator nom(par, {c.spec}, objective_spec(c), 1);
  const std::vector<double> x = par.start();
  double t_rep = 0, t_nom = 0;
  for (auto _ : st) {
    const auto a = clk::now();
    benchmark::DoNotOptimize(rep.evaluate(x).objective);
    const auto b = clk::now();
    benchmark::DoNotOptimize(nom.evaluate(x).objective);
    const auto d = clk::now();
    t_rep += seconds(a, b);
    t_nom += seconds(b, d);
  }
  st.counters["ms_replicas8"] = 1e3 * t_rep / st.iterations();
  st.counters["ms_nominal"] = 1e3 * t_nom / st.iterations();
  st.counters["replicas_over_nominal"] = t_rep / t_nom;
}
BENCHMARK(BM_ReplicaObjective8)->Arg(0)->Arg(1)->ArgName("sm")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
