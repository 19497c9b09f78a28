#include "ehs/tune/ceres_search.hpp"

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

}  // namespace ehs
