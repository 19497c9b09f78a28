#include "ehs/tune/sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include "ehs/plant/plant.hpp"

namespace ehs {

KvSensitivity kv_sensitivity(const Config& c, const Parameterization& par, const ObjectiveSpec& obj, int threads,
                             const FuzzySpec& tuned) {
  KvSensitivity s;
  std::vector<SimSpec> perturbed;
  for (int i = 0; i < 8; ++i) {
    const double d = 1e-9 * (static_cast<double>(i) - 3.5) / 3.5;
    SimSpec p = c.spec;
    p.plant.kv *= (1.0 + d);
    p.model = NominalModel(p.plant);
    perturbed.push_back(p);
    s.relative_perturbations.push_back(d);
  }
  const Evaluator pe(par, perturbed, obj, threads);
  const auto ms = pe.evaluate_spec(&tuned);
  const TskCompensator<double> tc = tuned.make();
  s.mse_nominal = simulate_metrics(c.spec, &tc).mse;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& m : ms) {
    lo = std::min(lo, m.mse);
    hi = std::max(hi, m.mse);
    s.mse.push_back(m.mse);
  }
  s.mse_min = lo;
  s.mse_max = hi;
  s.relative_spread = s.mse_nominal > 0 ? (hi - lo) / s.mse_nominal : 0.0;
  return s;
}

}  // namespace ehs
