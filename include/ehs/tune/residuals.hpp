#pragma once
/// \file
/// Trajectory residuals for the least-squares (Ceres) methods.

#include <cmath>
#include <cstddef>
#include <vector>

#include "ehs/sim/simulator.hpp"
#include "ehs/eval/parameterization.hpp"

namespace ehs {

/// Residuals of one scenario: r_k = e_k / sqrt(n*S), so that the sum of squares over all S
/// scenarios is the mean MSE (Ceres' cost = MSE/2).
struct ScenarioResiduals {
  SimSpec spec;
  Parameterization par;
  double scale;
  std::size_t n;
  std::size_t num_residuals() const { return n; }

  template <class T>
  bool operator()(T const* const* p, T* r) const {
    const FuzzySpec& b = par.base();
    std::vector<T> ce(b.centers_e.begin(), b.centers_e.end());
    std::vector<T> cde(b.centers_de.begin(), b.centers_de.end());
    std::vector<T> out(b.outputs.begin(), b.outputs.end());
    par.apply(p[0], ce, cde, out);
    if (b.rules == RuleBase::grid && !b.table) out = diagonal_table<T>(out);
    const TskCompensator<T> comp(b.rules, b.tnorm, std::move(ce), std::move(cde), std::move(out));
    std::size_t i = 0;
    const Metrics m = simulate<T>(spec, &comp, [&](const Sample<T>& s) {
      if (s.in_window && i < n) r[i++] = s.e * scale;
    });
    return !m.diverged && i == n;
  }
};

/// Number of controller samples inside the metric window (t_start <= t_k <= T).
inline std::size_t window_samples(const SimSpec& s) {
  std::size_t n = 0;
  const double tc = s.controller_period();
  for (std::size_t k = 0; k <= s.last_sample(); ++k)
    if (static_cast<double>(k) * tc >= s.sim.t_start - 1e-12) ++n;
  return n;
}


}  // namespace ehs
