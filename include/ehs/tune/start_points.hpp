#pragma once
/// \file
/// Multi-start: the seeded start points and which run wins.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "ehs/optimizers/problem.hpp"

namespace ehs {

/// Seeded starting points for multi-start: start 0 is x0, start k a uniform draw in the box
/// (splitmix64 of the seed and k, so a point does not depend on how many are drawn).
std::vector<std::vector<double>> start_points(const std::vector<double>& x0, const std::vector<double>& lo,
                                              const std::vector<double>& hi, int starts, std::uint64_t seed);

/// The index of the best run, in a fixed order: feasible before infeasible, then the objective
/// (infeasible ones: the least violation); ties go to the lowest index. Runs that never
/// evaluated (empty x) are skipped; nullopt when none did.
std::optional<std::size_t> best_run(const std::vector<RunResult>& runs);

}  // namespace ehs
