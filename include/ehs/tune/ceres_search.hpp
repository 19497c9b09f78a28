#pragma once
/// \file
/// The Ceres methods: bounded least squares on the trajectory residuals of every training
/// scenario, restarted while it still improves (see ceres_search()).

#include <functional>
#include <string>
#include <vector>

#include "ehs/optimizers/problem.hpp"
#include "ehs/sim/simulator.hpp"
#include "ehs/eval/parameterization.hpp"

namespace ehs {

struct CeresMethod {
  const char* name;
  const char* summary;
  bool dogleg;    ///< trust region: dogleg (else Levenberg-Marquardt)
  bool numeric;   ///< central-difference Jacobians (else autodiff through the closed loop)
};
const std::vector<CeresMethod>& ceres_methods();
const CeresMethod* find_ceres_method(const std::string& name);

/// Minimizes the mean MSE over `scenarios` from x0 with method `m`: iterations = max_evals/10
/// shared by every restart. Ceres stops as soon as a projected step vanishes at a bound, which
/// on this non-smooth objective happens early; a fresh solve from where it stopped (trust
/// region reset) keeps going while it improves by 1e-4 relative, at most 50 rounds.
/// RunResult::f is Ceres' sum of squares (the tuner re-scores it with its evaluator).
RunResult ceres_search(const CeresMethod& m, const std::vector<SimSpec>& scenarios, const Parameterization& par,
                       const std::vector<double>& x0, const StopCriteria& stop, int threads, const ProgressFn& progress);

/// One stage of the horizon continuation: the horizon solved on, the full-horizon objective of
/// the stage's optimum, and the evaluations it took.
struct CeresStage {
  double horizon_s = 0;
  double objective = 0;
  long evaluations = 0;
};

/// The stage horizons of tuning.ceres_continuation: h_i = first * factor^i while below T, then
/// T itself ({T} when first <= 0 or first >= T).
std::vector<double> continuation_horizons(double first_s, double factor, double horizon_s);

/// Horizon continuation for the Ceres methods. The FL + paired loop is chaotic over the full
/// horizon (docs/MODEL.md section 8): its Jacobian through 31k samples measures the rounding
/// path more than the basin, and LM stops within a few iterations. On a few seconds the loop has
/// not yet lost memory of its start, so the gradient is meaningful. Each stage runs
/// ceres_search() on every scenario cut to horizon h (the metric window inside it), warm-started
/// from the previous stage's optimum; every stage's optimum is scored with `full` (the
/// objective on the full horizon); a plain full-horizon solve from x0 runs first (stage 0), and
/// the best of all stages and x0 is returned: never worse than the start or than plain Ceres.
/// RunResult::f is that full-horizon objective. `stages` (if given): one CeresStage per stage.
RunResult ceres_continuation(const CeresMethod& m, const std::vector<SimSpec>& scenarios, const Parameterization& par,
                             const std::vector<double>& x0, const StopCriteria& stop, int threads,
                             const ProgressFn& progress, const std::vector<double>& horizons,
                             const std::function<double(const std::vector<double>&)>& full,
                             std::vector<CeresStage>* stages);

}  // namespace ehs
