#pragma once
/// \file
/// The MSE-chattering front by the epsilon-constraint method (`ehstune pareto --levels K`):
/// minimize the objective subject to chattering <= eps_i for K levels eps_i, evenly spaced from
/// the uncompensated loop's chattering up to that of the unconstrained optimum, with the
/// reference (heuristic) set's chattering added as a level of its own. The levels are tuned in
/// ascending order, each from the point of the level below (which is feasible for it), the
/// lowest one from the start set with every rule output 0 (the uncompensated loop, feasible at
/// eps_0). Since each search only accepts feasible points that improve on its start, the MSE
/// never increases from one level to the next: the front is monotone by construction.
/// (A weighted sum mse + w*chattering only finds the convex hull of the front and jumps over
/// its non-convex parts; this finds every level asked for.)

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs {

struct FrontOptions {
  int levels = 8;  ///< K >= 2 evenly spaced chattering levels (the reference's is added)
  TuneOptions tune;
  /// Called after each level with its index and tuned document (e.g. to write it); may be empty.
  std::function<void(std::size_t, const nlohmann::json&)> on_level;
};

/// K values evenly spaced from lo to hi (both included), plus `extra` when it lies strictly
/// inside and is not already one of them; ascending.
std::vector<double> front_levels(double lo, double hi, int k, double extra);

/// Runs the epsilon-constraint front of `c` (its tuning.constraints other than chattering_max
/// are kept). Returns pareto.json's document: mode "epsilon", the levels, and per point the
/// level, mse, chattering, effort, objective, feasible, the fresh-perturbation median / min / max
/// of the MSE, and on_front (non-dominated in (fresh median MSE, chattering)).
nlohmann::json epsilon_front(const Config& c, const FrontOptions& o);

std::string front_markdown(const nlohmann::json& front);

}  // namespace ehs
