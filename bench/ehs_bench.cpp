// ehs_bench: Google Benchmark suite of the closed loop and its parts (docs/performance.md).
//
//   cmake --build build --target ehs_bench && ./build/bench/ehs_bench
//
// After Google Benchmark's table the run prints two blocks:
//  - "ratios": each closed-loop simulation as a multiple of the bare floor over the same horizon
//    (the floor is the simulator's plant-step loop alone: same RK4 steps, same supply-pressure
//    sines, constant input, no controller, no metrics), and TSK at N = 31 vs N = 7. These come
//    from separate benchmarks, so a change of machine load between them shows up in the ratio.
//  - "paired": the same ratios measured inside one benchmark that alternates the two sides
//    every iteration (median of the per-pair ratios): the figure to trust on a shared machine.
// Targets (from the issue) are checked in both. Figures are CPU time of the benchmark thread;
// with --benchmark_repetitions the medians are used. With --benchmark_format=json the blocks go
// to stderr so that stdout stays valid JSON.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <time.h>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/control/controller.hpp"
#include "ehs/fuzzy/tsk.hpp"
#include "ehs/plant/plant.hpp"
#include "ehs/sim/simulator.hpp"

namespace {

using ehs::PlantState;
using ehs::SimSpec;
using ehs::TskCompensator;

using Fuzzy = std::optional<TskCompensator<double>>;

std::string paper_config(const char* name) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name; }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string horizon_tag(double h) { return "T=" + fmt("%.2f", h) + "s"; }

// ---------------------------------------------------------------------------------------------
// Ratio registry and the reporter that prints it.

struct Ratio {
  std::string num, den;  // benchmark names
  double target_ratio;   // 0 = none
  double target_ms;      // 0 = none (absolute CPU time of `num`)
};

std::vector<Ratio>& ratios() {
  static std::vector<Ratio> r;
  return r;
}

/// Paired benchmarks (bm_paired) and their targets: ratio, ms.
std::map<std::string, std::pair<double, double>>& paired_targets() {
  static std::map<std::string, std::pair<double, double>> t;
  return t;
}

double to_ns(benchmark::TimeUnit u) {
  switch (u) {
    case benchmark::kNanosecond: return 1.0;
    case benchmark::kMicrosecond: return 1e3;
    case benchmark::kMillisecond: return 1e6;
    case benchmark::kSecond: return 1e9;
  }
  return 1.0;
}

std::string human_ns(double ns) {
  if (ns >= 1e6) return fmt("%.3f ms", ns * 1e-6);
  if (ns >= 1e3) return fmt("%.2f us", ns * 1e-3);
  return fmt("%.1f ns", ns);
}

/// Forwards everything to the default display reporter (so --benchmark_format is honoured) and
/// prints the ratio block when the run is over.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  RatioReporter() : inner_(benchmark::CreateDefaultDisplayReporter()) {}

  bool ReportContext(const Context& c) override { return inner_->ReportContext(c); }

  void ReportRuns(const std::vector<Run>& runs) override {
    inner_->ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const std::string key = r.run_name.function_name;
      const double ns = r.GetAdjustedCPUTime() * to_ns(r.time_unit);
      if (paired_targets().count(key) && r.counters.count("ratio") &&
          (r.run_type == Run::RT_Iteration ? paired_median_.count(key) == 0 : r.aggregate_name == "median")) {
        if (r.run_type == Run::RT_Aggregate) paired_median_.insert(key);
        auto& row = paired_[key];
        const auto c = [&](const char* k) { return r.counters.count(k) ? static_cast<double>(r.counters.at(k)) : 0.0; };
        const double rr = c("ratio");
        const double sm = r.counters.count("sim_ms") ? c("sim_ms") * 1e6 : c("N31_ns");  // ns
        const double fm = r.counters.count("floor_ms") ? c("floor_ms") * 1e6 : c("N7_ns");
        if (r.run_type == Run::RT_Aggregate || row[0] == 0 || rr < row[0]) row = {rr, sm, fm};
      }
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name == "median") {
          cpu_ns_[key] = ns;
          has_median_.insert(key);
        }
      } else if (has_median_.count(key) == 0) {
        const auto it = cpu_ns_.find(key);
        if (it == cpu_ns_.end() || ns < it->second) cpu_ns_[key] = ns;
      }
    }
  }

  void Finalize() override {
    inner_->Finalize();
    const bool console = dynamic_cast<benchmark::ConsoleReporter*>(inner_) != nullptr;
    std::ostream& out = console ? std::cout : std::cerr;
    bool any = false;
    std::size_t w = 10;
    for (const Ratio& q : ratios()) w = std::max(w, q.num.size());
    for (const auto& kv : paired_) w = std::max(w, kv.first.size());
    for (const Ratio& q : ratios()) {
      const auto a = cpu_ns_.find(q.num), b = cpu_ns_.find(q.den);
      if (a == cpu_ns_.end() || b == cpu_ns_.end()) continue;
      if (!any) {
        out << "\nratios (CPU time" << (has_median_.empty() ? ", fastest repetition" : ", median") << ")\n";
        char head[256];
        std::snprintf(head, sizeof head, "%-*s %12s  %-22s %12s %8s  %s\n", static_cast<int>(w), "benchmark",
                      "time", "relative to", "its time", "ratio", "target");
        out << head;
        any = true;
      }
      const double ratio = a->second / b->second;
      std::string target;
      bool ok = true;
      if (q.target_ratio > 0) {
        target += "<= " + fmt("%.2f", q.target_ratio) + "x";
        ok = ok && ratio <= q.target_ratio;
      }
      if (q.target_ms > 0) {
        target += (target.empty() ? "" : ", ") + ("<= " + fmt("%.1f", q.target_ms) + " ms");
        ok = ok && a->second * 1e-6 <= q.target_ms;
      }
      if (!target.empty()) target += ok ? "  met" : "  MISSED";
      char line[512];
      std::snprintf(line, sizeof line, "%-*s %12s  %-22s %12s %7.3fx  %s\n", static_cast<int>(w), q.num.c_str(),
                    human_ns(a->second).c_str(), q.den.c_str(), human_ns(b->second).c_str(), ratio, target.c_str());
      out << line;
    }
    if (!paired_.empty()) {
      out << "\npaired: the two sides interleaved in one benchmark (CPU time, median of the per-pair ratios;\n"
             "sim = closed loop vs bare floor; tsk = one evaluation at N = 31 vs N = 7)\n";
      char head[256];
      std::snprintf(head, sizeof head, "%-*s %12s %12s %8s  %s\n", static_cast<int>(w), "benchmark", "measured",
                    "relative to", "ratio", "target");
      out << head;
      for (const auto& [name, row] : paired_) {
        const auto [tr, tm] = paired_targets().at(name);
        std::string target;
        bool ok = true;
        if (tr > 0) {
          target += "<= " + fmt("%.2f", tr) + "x";
          ok = ok && row[0] <= tr;
        }
        if (tm > 0) {
          target += ", <= " + fmt("%.1f", tm) + " ms";
          ok = ok && row[1] * 1e-6 <= tm;
        }
        if (!target.empty()) target += ok ? "  met" : "  MISSED";
        char line[512];
        std::snprintf(line, sizeof line, "%-*s %12s %12s %7.3fx  %s\n", static_cast<int>(w), name.c_str(),
                      human_ns(row[1]).c_str(), human_ns(row[2]).c_str(), row[0], target.c_str());
        out << line;
      }
    }
    out.flush();
  }

 private:
  benchmark::BenchmarkReporter* inner_;  // owned by the library (a static)
  std::map<std::string, double> cpu_ns_;
  std::set<std::string> has_median_;  // names whose figure is a median
  std::map<std::string, std::array<double, 3>> paired_;  // ratio, measured ns, reference ns
  std::set<std::string> paired_median_;
};

// ---------------------------------------------------------------------------------------------
// Set-up helpers.

/// Equally spaced compensator with N sets per input over [-e_max, e_max] x [-de_max, de_max];
/// its N outputs interpolate the 7 study outputs linearly (N = 7 gives the study's set exactly).
TskCompensator<double> equal_compensator(int n, ehs::RuleBase rules, double e_max, double de_max,
                                         const std::vector<double>& out7) {
  std::vector<double> ce(n), cde(n), d(n);
  for (int j = 0; j < n; ++j) {
    const double f = static_cast<double>(j) / (n - 1);
    ce[j] = -e_max + 2.0 * e_max * f;
    cde[j] = -de_max + 2.0 * de_max * f;
    const double p = f * 6.0;
    const int i = std::min(5, static_cast<int>(p));
    d[j] = out7[i] + (out7[i + 1] - out7[i]) * (p - i);
  }
  ce[(n - 1) / 2] = 0.0;
  cde[(n - 1) / 2] = 0.0;
  std::vector<double> outputs = (rules == ehs::RuleBase::grid) ? ehs::diagonal_table<double>(d) : d;
  return TskCompensator<double>(rules, ehs::TNorm::product, ce, cde, outputs);
}

/// One controller sample as the simulator sees it (recorded from a real closed loop).
struct Rec {
  PlantState<double> X;
  std::array<double, 4> xd;
  double t;
};

/// Every 7th sample of a full closed loop, 4096 of them (fits in L2; a realistic branch mix).
std::vector<Rec> record_states(const SimSpec& spec, const Fuzzy& fz) {
  std::vector<Rec> all;
  ehs::simulate<double>(spec, fz ? &*fz : nullptr, [&](const ehs::Sample<double>& s) {
    all.push_back({s.X, s.xd, s.t});
  });
  std::vector<Rec> out;
  for (std::size_t i = 0; out.size() < 4096; i = (i + 7) % all.size()) out.push_back(all[i]);
  return out;
}

/// The bare floor: the plant-step part of ehs::simulate (include/ehs/sim/simulator.hpp), copied
/// as is, over the same steps (K samples x m steps), with a constant effective input `v`. No
/// controller, no trajectory, no divergence check, no metrics. Returns x at the end.
__attribute__((noinline)) double bare_floor(const SimSpec& spec, double v) {
  const ehs::PlantCoefficients pc = ehs::coefficients(spec.plant);
  const double dt = spec.sim.dt;
  const int m = spec.steps_per_sample();
  const std::size_t K = spec.last_sample();
  const double ps_hat = spec.plant.Ps;
  auto ps_at = [&](double t) { return ps_hat * (1.0 + ehs::supply_eps(spec.plant.supply, t)); };

  PlantState<double> X{0.0, 0.0, 0.0};
  double ps0 = ps_at(0.0);
  std::size_t n = 0;  // plant step index
  for (std::size_t k = 0; k < K; ++k) {
    for (int j = 0; j < m; ++j, ++n) {
      const double tn = static_cast<double>(n) * dt;
      const double psh = ps_at(tn + 0.5 * dt);
      const double ps1 = ps_at(static_cast<double>(n + 1) * dt);
      ehs::rk4_step(pc, X, v, dt, ps0, psh, ps1);
      ps0 = ps1;
    }
  }
  return X[0];
}

/// Whether this version of the library has the per-spec tables (SimSpec::tables, built by
/// make_tables: the supply pressure at every RK4 stage time and x_d at every sample, which the
/// Evaluator attaches to every scenario). Found by ADL so that the suite builds either way.
template <class S, class = void>
struct has_tables : std::false_type {};
template <class S>
struct has_tables<S, std::void_t<decltype(std::declval<S&>().tables = make_tables(std::declval<const S&>()))>>
    : std::true_type {};

template <class S>
S with_tables(S s) {
  if constexpr (has_tables<S>::value) s.tables = make_tables(s);
  return s;
}

/// The bare floor of a simulation with tables: the same loop, the stage pressures read from the
/// table as ehs::simulate reads them.
template <class S>
__attribute__((noinline)) double bare_floor_tables(const S& spec, double v) {
  const ehs::PlantCoefficients pc = ehs::coefficients(spec.plant);
  const double dt = spec.sim.dt;
  const int m = spec.steps_per_sample();
  const std::size_t K = spec.last_sample();
  const auto& ps = spec.tables->ps;

  PlantState<double> X{0.0, 0.0, 0.0};
  double ps0 = ps[0];
  std::size_t n = 0;
  for (std::size_t k = 0; k < K; ++k) {
    for (int j = 0; j < m; ++j, ++n) {
      const double psh = ps[2 * n + 1];
      const double ps1 = ps[2 * n + 2];
      ehs::rk4_step(pc, X, v, dt, ps0, psh, ps1);
      ps0 = ps1;
    }
  }
  return X[0];
}

using FloorFn = double (*)(const SimSpec&, double);

double rk4_steps(const SimSpec& s) { return static_cast<double>(s.last_sample()) * s.steps_per_sample(); }

void step_counters(benchmark::State& st, const SimSpec& s) {
  // per_step: CPU time per RK4 step (the Invert flag turns the rate into s/step).
  st.counters["per_step"] =
      benchmark::Counter(rk4_steps(s), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// ---------------------------------------------------------------------------------------------
// Benchmarks.

void bm_rk4_step(benchmark::State& st, const SimSpec& spec) {
  const ehs::PlantCoefficients pc = ehs::coefficients(spec.plant);
  const double dt = spec.sim.dt;
  auto ps_at = [&](double t) { return spec.plant.Ps * (1.0 + ehs::supply_eps(spec.plant.supply, t)); };
  std::vector<std::array<double, 3>> ps(1024);  // pre-computed stage pressures of 1024 steps
  for (std::size_t n = 0; n < ps.size(); ++n)
    ps[n] = {ps_at(n * dt), ps_at(n * dt + 0.5 * dt), ps_at((n + 1) * dt)};
  double v = 1.0;
  benchmark::DoNotOptimize(v);
  PlantState<double> X{0.0, 0.0, 0.0};
  std::size_t i = 0, n = 0;
  for (auto _ : st) {
    const auto& p = ps[i++ & 1023];
    ehs::rk4_step(pc, X, v, dt, p[0], p[1], p[2]);
    benchmark::DoNotOptimize(X);
    if (++n == 62830) {  // restart a horizon's worth of steps so the state stays in range
      n = 0;
      X = {0.0, 0.0, 0.0};
    }
  }
}

void bm_supply_eps(benchmark::State& st, const SimSpec& spec) {
  double t = 0.0;
  for (auto _ : st) {
    double e = ehs::supply_eps(spec.plant.supply, t);
    benchmark::DoNotOptimize(e);
    t += 1e-3;
    if (t > 62.83) t = 0.0;
  }
}

void bm_trajectory(benchmark::State& st, const SimSpec& spec) {
  double t = 0.0;
  for (auto _ : st) {
    std::array<double, 4> xd = spec.trajectory.at(t);
    benchmark::DoNotOptimize(xd);
    t += 2e-3;
    if (t > 62.83) t = 0.0;
  }
}

/// control_law alone (d = 0) or with the compensator evaluated first, on recorded states.
void bm_control_law(benchmark::State& st, const SimSpec& spec, const Fuzzy& fz, const std::vector<Rec>& recs) {
  const std::size_t mask = recs.size() - 1;
  std::size_t i = 0;
  for (auto _ : st) {
    const Rec& r = recs[i++ & mask];
    double d = 0.0;
    if (fz) d = (*fz)(r.X[0] - r.xd[0], r.X[1] - r.xd[1]);
    double u = ehs::control_law(spec.controller, spec.model, r.X, r.xd, d);
    benchmark::DoNotOptimize(u);
  }
}

/// Everything ehs::simulate does once per controller sample except the plant steps:
/// trajectory, compensator, control law, saturation, dead-zone, divergence checks, metrics.
void bm_sample_overhead(benchmark::State& st, const SimSpec& spec, const Fuzzy& fz, const std::vector<Rec>& recs) {
  const std::size_t mask = recs.size() - 1;
  ehs::MetricsAccumulator acc(spec.controller_period());
  std::size_t i = 0;
  for (auto _ : st) {
    const Rec& r = recs[i++ & mask];
    const std::array<double, 4> xd = spec.trajectory.at(r.t);
    const double e = r.X[0] - xd[0], de = r.X[1] - xd[1];
    const double d = fz ? (*fz)(e, de) : 0.0;
    const double u = ehs::control_law(spec.controller, spec.model, r.X, xd, d);
    const double usat = ehs::saturate(u, spec.plant.u_max);
    double v = ehs::dead_zone(usat, spec.plant.dead_zone);
    if (!(std::fabs(r.X[0]) <= spec.sim.x_limit) || !(std::fabs(u) <= spec.sim.u_limit) ||
        !std::isfinite(r.X[1]) || !std::isfinite(r.X[2])) {
      st.SkipWithError("diverged state");
      break;
    }
    acc.add(r.t, r.X[0], e, u, usat);
    benchmark::DoNotOptimize(v);
  }
  ehs::Metrics m = acc.finish();
  benchmark::DoNotOptimize(m);
}

/// Random TSK inputs: 2^16 pre-generated points (1 MB, streamed). Far more than a branch
/// predictor can learn: with a few thousand points, cycled millions of times, it learns part of
/// the sequence and the figure drifts from run to run (N = 7 measured 13 to 28 ns with 4096).
constexpr std::size_t kTskPoints = std::size_t{1} << 16;

void bm_tsk(benchmark::State& st, const TskCompensator<double>& f) {
  const auto& ce = f.centers_e();
  const auto& cde = f.centers_de();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ue(ce.front(), ce.back()), ude(cde.front(), cde.back());
  std::vector<std::array<double, 2>> pts(kTskPoints);
  for (auto& p : pts) p = {ue(rng), ude(rng)};
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& p = pts[i++ & (kTskPoints - 1)];
    double d = f(p[0], p[1]);
    benchmark::DoNotOptimize(d);
  }
}

void bm_floor(benchmark::State& st, const SimSpec& spec, FloorFn floor_fn) {
  double v = 1.0;  // effective valve command, V (x ends near 0.85 m after 62.8 s: PL stays far below Ps)
  for (auto _ : st) {
    benchmark::DoNotOptimize(v);
    double x = floor_fn(spec, v);
    benchmark::DoNotOptimize(x);
  }
  step_counters(st, spec);
}

void bm_sim(benchmark::State& st, const SimSpec& spec, const Fuzzy& fz, bool trace) {
  const TskCompensator<double>* f = fz ? &*fz : nullptr;
  std::vector<ehs::TraceRow> rows;
  ehs::Metrics m;
  for (auto _ : st) {
    m = trace ? ehs::simulate_trace(spec, f, rows) : ehs::simulate_metrics(spec, f);
    benchmark::DoNotOptimize(m);
    benchmark::ClobberMemory();
  }
  if (m.diverged) {
    st.SkipWithError(("diverged at t = " + fmt("%.3f", m.diverged_at_s) + " s").c_str());
    return;
  }
  step_counters(st, spec);
  st.counters["mse"] = m.mse;
}

double thread_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return (v.size() % 2) ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

/// The closed loop and the bare floor back to back in every iteration (their order alternates),
/// each timed on the thread's CPU clock: the ratio is the median of the per-pair ratios, so a
/// change of machine load between benchmarks (this suite often runs on shared cores) cannot
/// bias it. Counters: ratio, sim_ms, floor_ms (medians).
void bm_paired(benchmark::State& st, const SimSpec& spec, const Fuzzy& fz, FloorFn floor_fn) {
  const TskCompensator<double>* f = fz ? &*fz : nullptr;
  std::vector<double> r, ts, tf;
  double v = 1.0;
  ehs::Metrics m;
  bool sim_first = false;
  for (auto _ : st) {
    double a = 0, b = 0;
    auto run_sim = [&] {
      const double t0 = thread_cpu_ms();
      m = ehs::simulate_metrics(spec, f);
      benchmark::DoNotOptimize(m);
      a = thread_cpu_ms() - t0;
    };
    auto run_floor = [&] {
      const double t0 = thread_cpu_ms();
      benchmark::DoNotOptimize(v);
      double x = floor_fn(spec, v);
      benchmark::DoNotOptimize(x);
      b = thread_cpu_ms() - t0;
    };
    if (sim_first) {
      run_sim();
      run_floor();
    } else {
      run_floor();
      run_sim();
    }
    sim_first = !sim_first;
    ts.push_back(a);
    tf.push_back(b);
    r.push_back(a / b);
  }
  if (m.diverged) {
    st.SkipWithError("diverged");
    return;
  }
  st.counters["ratio"] = median(r);
  st.counters["sim_ms"] = median(ts);
  st.counters["floor_ms"] = median(tf);
}

/// TSK at N sets vs 7 sets, interleaved: each iteration evaluates the same random points
/// with both compensators (order alternating); the ratio is the median of the per-block ratios.
void bm_tsk_paired(benchmark::State& st, const TskCompensator<double>& f7, const TskCompensator<double>& fn) {
  std::mt19937_64 rng(12345);
  const auto& ce = f7.centers_e();
  const auto& cde = f7.centers_de();
  std::uniform_real_distribution<double> ue(ce.front(), ce.back()), ude(cde.front(), cde.back());
  std::vector<std::array<double, 2>> pts(kTskPoints);
  for (auto& p : pts) p = {ue(rng), ude(rng)};
  auto block = [&](const TskCompensator<double>& f) {
    const double t0 = thread_cpu_ms();
    for (const auto& p : pts) {
      double d = f(p[0], p[1]);
      benchmark::DoNotOptimize(d);
    }
    return thread_cpu_ms() - t0;
  };
  std::vector<double> r, t7, tn;
  bool n_first = false;
  for (auto _ : st) {
    double a, b;
    if (n_first) {
      b = block(fn);
      a = block(f7);
    } else {
      a = block(f7);
      b = block(fn);
    }
    n_first = !n_first;
    t7.push_back(a);
    tn.push_back(b);
    r.push_back(b / a);
  }
  st.counters["ratio"] = median(r);
  st.counters["N31_ns"] = median(tn) * 1e6 / pts.size();  // per evaluation
  st.counters["N7_ns"] = median(t7) * 1e6 / pts.size();
}

// ---------------------------------------------------------------------------------------------
// Registration (after the configs are loaded, so a bad config fails before anything runs).

struct Case {
  std::string name;  // benchmark-name fragment (no regex metacharacters)
  SimSpec spec;
  Fuzzy fuzzy;
};

Case load_case(const char* tag, const char* file) {
  const ehs::Config c = ehs::load_config(paper_config(file));
  Case k{tag, c.spec, std::nullopt};
  if (c.fuzzy) k.fuzzy = c.fuzzy->make();
  return k;
}

SimSpec with_horizon(SimSpec s, double h) {
  s.sim.horizon_s = h;
  return s;
}

/// With the per-spec tables (when the library has them): the closed loops as the Evaluator runs
/// them, against the floor that reads its pressures from the same table, and against the
/// sine floor.
template <class S = SimSpec>
void register_with_tables(const Case& fl, const Case& fl_heur, const Case& sm_equal, double T) {
  if constexpr (has_tables<S>::value) {
    using benchmark::kMillisecond;
    using benchmark::RegisterBenchmark;
    const std::string floor_t = "floor_tables/" + horizon_tag(T);
    RegisterBenchmark(floor_t.c_str(), [s = with_tables<S>(fl_heur.spec)](benchmark::State& st) {
      bm_floor(st, s, bare_floor_tables<S>);
    })->Unit(kMillisecond);
    for (const Case* c : {&fl, &fl_heur, &sm_equal}) {
      const std::string name = "sim/" + c->name + "/metrics_tables/" + horizon_tag(T);
      RegisterBenchmark(name.c_str(), [s = with_tables<S>(c->spec), fz = c->fuzzy](benchmark::State& st) {
        bm_sim(st, s, fz, false);
      })->Unit(kMillisecond);
      ratios().push_back({name, floor_t, c == &fl_heur ? 1.3 : 0.0, c == &fl_heur ? 6.0 : 0.0});
      ratios().push_back({name, "floor/" + horizon_tag(T), 0, 0});
    }
    for (const Case* c : {&fl_heur, &sm_equal}) {
      const std::string name = "paired/" + c->name + "_tables/" + horizon_tag(T);
      RegisterBenchmark(name.c_str(), [s = with_tables<S>(c->spec), fz = c->fuzzy](benchmark::State& st) {
        bm_paired(st, s, fz, bare_floor_tables<S>);
      })->Unit(kMillisecond)->MinTime(1.0);
      paired_targets()[name] = {c == &fl_heur ? 1.3 : 0.0, c == &fl_heur ? 6.0 : 0.0};
    }
  }
}

void register_all() {
  using benchmark::kMicrosecond;
  using benchmark::kMillisecond;
  using benchmark::kNanosecond;
  using benchmark::RegisterBenchmark;

  const Case fl = load_case("FL", "fl.json");
  const Case fl_heur = load_case("FL_heuristic", "fl_heuristic.json");
  const Case sm = load_case("SMsat", "sm_sat.json");
  const Case sm_equal = load_case("SMsat_equal", "sm_sat_equal.json");

  const double T = fl_heur.spec.sim.horizon_s;  // one period of x_d, 62.83 s
  const std::vector<double> horizons = {T / 4, T / 2, T, 2 * T};

  // --- parts ---
  RegisterBenchmark("part/rk4_step", [s = fl_heur.spec](benchmark::State& st) { bm_rk4_step(st, s); })
      ->Unit(kNanosecond);
  RegisterBenchmark("part/supply_eps_sine", [s = fl_heur.spec](benchmark::State& st) { bm_supply_eps(st, s); })
      ->Unit(kNanosecond);
  RegisterBenchmark("part/trajectory_at", [s = fl_heur.spec](benchmark::State& st) { bm_trajectory(st, s); })
      ->Unit(kNanosecond);

  const auto fl_recs = std::make_shared<std::vector<Rec>>(record_states(fl_heur.spec, fl_heur.fuzzy));
  const auto sm_recs = std::make_shared<std::vector<Rec>>(record_states(sm_equal.spec, sm_equal.fuzzy));
  auto controller = [](const std::string& name, const Case& c, bool with_fuzzy,
                       std::shared_ptr<std::vector<Rec>> recs) {
    Fuzzy fz = with_fuzzy ? c.fuzzy : std::nullopt;
    RegisterBenchmark(("controller/" + name).c_str(), [s = c.spec, fz, recs](benchmark::State& st) {
      bm_control_law(st, s, fz, *recs);
    })->Unit(kNanosecond);
  };
  controller("FL", fl_heur, false, fl_recs);
  controller("FL_heuristic", fl_heur, true, fl_recs);
  controller("SMsat", sm_equal, false, sm_recs);
  controller("SMsat_equal", sm_equal, true, sm_recs);
  RegisterBenchmark("controller/sample_overhead/FL_heuristic",
                    [s = fl_heur.spec, fz = fl_heur.fuzzy, r = fl_recs](benchmark::State& st) {
                      bm_sample_overhead(st, s, fz, *r);
                    })
      ->Unit(kNanosecond);
  RegisterBenchmark("controller/sample_overhead/SMsat_equal",
                    [s = sm_equal.spec, fz = sm_equal.fuzzy, r = sm_recs](benchmark::State& st) {
                      bm_sample_overhead(st, s, fz, *r);
                    })
      ->Unit(kNanosecond);

  const auto fl_out = ehs::paper::fl_outputs();
  const auto sm_out = ehs::paper::sm_outputs();
  for (const auto rules : {ehs::RuleBase::paired, ehs::RuleBase::grid}) {
    const std::string rb = ehs::name_of(rules);
    for (const int n : {7, 15, 31}) {
      RegisterBenchmark(("tsk/" + rb + "/N=" + std::to_string(n)).c_str(),
                        [f = equal_compensator(n, rules, 0.12, 0.03, fl_out)](benchmark::State& st) { bm_tsk(st, f); })
          ->Unit(kNanosecond);
    }
    ratios().push_back({"tsk/" + rb + "/N=31", "tsk/" + rb + "/N=7", 2.0, 0.0});
  }

  // --- the bare floor and the closed loops ---
  auto floor_name = [](double h) { return "floor/" + horizon_tag(h); };
  for (const double h : horizons) {
    RegisterBenchmark(floor_name(h).c_str(), [s = with_horizon(fl_heur.spec, h)](benchmark::State& st) {
      bm_floor(st, s, bare_floor);
    })->Unit(kMillisecond);
  }
  auto sim = [&](const Case& c, bool trace, double h, double target_ratio, double target_ms) {
    const std::string name = "sim/" + c.name + (trace ? "/trace/" : "/metrics/") + horizon_tag(h);
    RegisterBenchmark(name.c_str(), [s = with_horizon(c.spec, h), fz = c.fuzzy, trace](benchmark::State& st) {
      bm_sim(st, s, fz, trace);
    })->Unit(kMillisecond);
    ratios().push_back({name, floor_name(h), target_ratio, target_ms});
  };
  sim(fl, false, T, 0, 0);
  sim(fl_heur, false, T, 1.3, 6.0);  // the targets
  sim(fl_heur, true, T, 0, 0);
  sim(sm, false, T, 0, 0);
  sim(sm_equal, false, T, 0, 0);
  sim(sm_equal, true, T, 0, 0);
  for (const double h : horizons)
    if (h != T) sim(fl_heur, false, h, 0, 0);

  // --- the same ratios measured pairwise (closed loop and floor interleaved in one benchmark) ---
  auto paired = [&](const Case& c, double target_ratio, double target_ms, double h) {
    const std::string name = "paired/" + c.name + "/" + horizon_tag(h);
    RegisterBenchmark(name.c_str(), [s = with_horizon(c.spec, h), fz = c.fuzzy](benchmark::State& st) {
      bm_paired(st, s, fz, bare_floor);
    })->Unit(kMillisecond)->MinTime(1.0);
    paired_targets()[name] = {target_ratio, target_ms};
  };
  for (const auto rules : {ehs::RuleBase::paired, ehs::RuleBase::grid}) {
    const std::string name = std::string("paired/tsk_") + ehs::name_of(rules) + "/N=31_vs_N=7";
    RegisterBenchmark(name.c_str(), [f7 = equal_compensator(7, rules, 0.12, 0.03, fl_out),
                                     f31 = equal_compensator(31, rules, 0.12, 0.03, fl_out)](benchmark::State& st) {
      bm_tsk_paired(st, f7, f31);
    })->Unit(benchmark::kMicrosecond)->MinTime(0.5);
    paired_targets()[name] = {rules == ehs::RuleBase::paired ? 2.0 : 0.0, 0.0};
  }
  paired(fl, 0, 0, T);
  paired(fl_heur, 1.3, 6.0, T);
  paired(sm, 0, 0, T);
  paired(sm_equal, 0, 0, T);
  for (const double h : horizons)
    if (h != T) paired(fl_heur, 0, 0, h);  // cost vs horizon, free of load drift
  register_with_tables(fl, fl_heur, sm_equal, T);

  // --- cost vs N: equally spaced sets, study outputs interpolated, full 62.83 s simulation ---
  struct Family {
    const Case* base;
    std::string tag;
    double e_max, de_max;
    const std::vector<double>* out7;
  };
  const Family fams[] = {{&fl, "FL_equalN", 0.12, 0.03, &fl_out}, {&sm, "SMsat_equalN", 0.005, 0.0086, &sm_out}};
  for (const Family& fam : fams) {
    for (const auto rules : {ehs::RuleBase::paired, ehs::RuleBase::grid}) {
      const std::string rb = ehs::name_of(rules);
      for (const int n : {7, 15, 31}) {
        const std::string name = "simN/" + fam.tag + "/" + rb + "/N=" + std::to_string(n);
        Fuzzy fz = equal_compensator(n, rules, fam.e_max, fam.de_max, *fam.out7);
        RegisterBenchmark(name.c_str(), [s = fam.base->spec, fz](benchmark::State& st) {
          bm_sim(st, s, fz, false);
        })->Unit(kMillisecond);
        ratios().push_back({name, floor_name(T), 0, 0});
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    register_all();
  } catch (const std::exception& e) {
    std::cerr << "ehs_bench: " << e.what() << "\n";
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
