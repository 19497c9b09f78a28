#pragma once
/// \file
/// The Ceres methods: bounded least squares on the trajectory residuals of every training
/// scenario, restarted while it still improves (see ceres_search()).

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

}  // namespace ehs
