#include "ehs/tune/start_points.hpp"

#include "ehs/plant/plant.hpp"  // splitmix64

namespace ehs {

std::vector<std::vector<double>> start_points(const std::vector<double>& x0, const std::vector<double>& lo,
                                              const std::vector<double>& hi, int starts, std::uint64_t seed) {
  std::vector<std::vector<double>> pts{x0};
  for (int k = 1; k < starts; ++k) {
    std::vector<double> x(x0.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::uint64_t z = splitmix64(splitmix64(seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(k))) + i);
      const double u = static_cast<double>(z >> 11) / 9007199254740992.0;
      x[i] = lo[i] + u * (hi[i] - lo[i]);
    }
    pts.push_back(std::move(x));
  }
  return pts;
}

std::optional<std::size_t> best_run(const std::vector<RunResult>& runs) {
  auto better = [](const RunResult& a, const RunResult& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (!a.feasible && a.max_violation != b.max_violation) return a.max_violation < b.max_violation;
    return a.f < b.f;
  };
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].x.empty()) continue;
    if (!best || better(runs[k], runs[*best])) best = k;
  }
  return best;
}

}  // namespace ehs
