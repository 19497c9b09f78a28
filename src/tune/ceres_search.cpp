#include "ehs/tune/ceres_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "ehs/optimizers/ceres_adapter.hpp"
#include "ehs/tune/residuals.hpp"

namespace ehs {

const std::vector<CeresMethod>& ceres_methods() {
  static const std::vector<CeresMethod> m = {
      {"ceres-lm", "Ceres Levenberg-Marquardt on the trajectory residuals, autodiff Jacobian through the closed loop",
       false, false},
      {"ceres-dogleg", "Ceres dogleg trust region on the trajectory residuals, autodiff Jacobian", true, false},
      {"ceres-lm-numeric", "Ceres Levenberg-Marquardt with parallel central-difference Jacobians", false, true},
  };
  return m;
}

const CeresMethod* find_ceres_method(const std::string& name) {
  for (const auto& m : ceres_methods())
    if (name == m.name) return &m;
  return nullptr;
}

RunResult ceres_search(const CeresMethod& m, const std::vector<SimSpec>& scenarios, const Parameterization& par,
                       const std::vector<double>& x0, const StopCriteria& stop, int threads, const ProgressFn& pf) {
  std::vector<std::shared_ptr<const ScenarioResiduals>> blocks;
  const double S = static_cast<double>(scenarios.size());
  for (const auto& s : scenarios) {
    const std::size_t n = window_samples(s);
    blocks.push_back(std::make_shared<const ScenarioResiduals>(
        ScenarioResiduals{s, par, 1.0 / std::sqrt(static_cast<double>(n) * S), n}));
  }
  CeresOptions co;
  co.dogleg = m.dogleg;
  co.jacobian = m.numeric ? CeresJacobian::numeric : CeresJacobian::autodiff;
  co.threads = threads;
  co.max_iterations = std::max(1, stop.max_evals / 10);
  co.max_time_s = stop.max_time_s;
  if (stop.ftol_rel > 0) co.function_tolerance = stop.ftol_rel;
  RunResult acc;
  std::vector<double> x = x0;
  int iterations_left = co.max_iterations;
  for (int round = 0; round < 50 && iterations_left > 0; ++round) {
    co.max_iterations = iterations_left;
    std::string report;
    RunResult r = ceres_minimize(blocks, par.lower(), par.upper(), x, co, pf, &report);
    if (std::getenv("EHS_CERES_REPORT")) std::fprintf(stderr, "%s\n", report.c_str());  // diagnostics
    iterations_left -= std::max(1, r.iterations);
    for (auto h : r.history) {
      h.evaluation += acc.evaluations;
      if (acc.history.empty() || h.best < acc.history.back().best) acc.history.push_back(h);
    }
    acc.evaluations += r.evaluations;
    acc.stop_reason = r.stop_reason;
    acc.interrupted = r.interrupted;
    const bool improved = acc.x.empty() || r.f < acc.f * (1.0 - 1e-4);
    if (acc.x.empty() || r.f < acc.f) {
      acc.x = r.x;
      acc.f = r.f;
    }
    x = acc.x;
    if (!improved || r.interrupted) break;
  }
  return acc;
}

std::vector<double> continuation_horizons(double first_s, double factor, double horizon_s) {
  std::vector<double> h;
  if (first_s > 0 && factor > 1)
    for (double x = first_s; x < horizon_s * (1 - 1e-9); x *= factor) h.push_back(x);
  h.push_back(horizon_s);
  return h;
}

RunResult ceres_continuation(const CeresMethod& m, const std::vector<SimSpec>& scenarios, const Parameterization& par,
                             const std::vector<double>& x0, const StopCriteria& stop, int threads, const ProgressFn& pf,
                             const std::vector<double>& horizons,
                             const std::function<double(const std::vector<double>&)>& full,
                             std::vector<CeresStage>* stages) {
  const auto t0 = std::chrono::steady_clock::now();
  RunResult acc;
  acc.x = x0;
  acc.f = full(x0);
  acc.stop_reason = "the start is the best point on the full horizon";
  std::vector<double> x = x0;
  // Stage 0 is the plain solve (full horizon, from x0), so that the result is never worse than
  // plain Ceres: on a smooth loop (SM + grid) it can be the better one.
  std::vector<double> stage_h = horizons;
  if (horizons.size() > 1) stage_h.insert(stage_h.begin(), horizons.back());
  for (std::size_t i = 0; i < stage_h.size(); ++i) {
    const double h = stage_h[i];
    if (i == 1) x = x0;  // the continuation proper starts from x0 too
    std::vector<SimSpec> cut = scenarios;
    bool empty = false;
    for (auto& s : cut) {
      if (h < s.sim.horizon_s) {
        s.sim.horizon_s = h;
        s.tables = make_tables(s);
      }
      empty |= window_samples(s) == 0;
    }
    if (empty) continue;  // a stage before the metric window starts
    // The budget is the whole continuation's, as for one solve: each stage gets what is left.
    StopCriteria st = stop;
    st.max_evals = stop.max_evals - static_cast<int>(acc.evaluations);
    if (st.max_evals <= 0) break;
    if (stop.max_time_s > 0) {
      const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (used >= stop.max_time_s) break;
      st.max_time_s = stop.max_time_s - used;
    }
    const long offset = acc.evaluations;
    ProgressFn spf;
    if (pf) spf = [&](int evals, double best) { return pf(static_cast<int>(offset + evals), best); };
    RunResult r = ceres_search(m, cut, par, x, st, threads, spf);
    if (r.x.empty()) break;
    const double f = full(r.x);
    acc.evaluations += r.evaluations;
    if (stages) stages->push_back({h, f, r.evaluations});
    if (f < acc.f) {
      acc.f = f;
      acc.x = r.x;
      acc.iterations = r.iterations;
      acc.stop_reason = r.stop_reason;
      acc.history.push_back({static_cast<int>(acc.evaluations), f});
    }
    acc.interrupted = r.interrupted;
    x = r.x;
    if (r.interrupted) break;
  }
  return acc;
}

}  // namespace ehs
