#pragma once
/// \file
/// How much a tuned set's MSE moves when kv moves by a rounding error: the set on 8 copies of
/// the nominal spec with kv scaled by (1 + d_i), d_i = 1e-9 (i - 3.5) / 3.5, i = 0..7.
/// relative_spread = (max - min) / nominal MSE; a chaotic loop shows a large spread.

#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"

namespace ehs {

struct KvSensitivity {
  std::string parameter = "kv";
  std::vector<double> relative_perturbations;  ///< d_i
  std::vector<double> mse;                     ///< m^2, one per d_i
  double mse_min = 0, mse_max = 0, mse_nominal = 0;
  double relative_spread = 0;
};

/// The sensitivity of `tuned` on c.spec, objective `obj` (the config's), `threads` threads.
KvSensitivity kv_sensitivity(const Config& c, const Parameterization& par, const ObjectiveSpec& obj, int threads,
                             const FuzzySpec& tuned);

}  // namespace ehs
