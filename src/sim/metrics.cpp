#include "ehs/sim/metrics.hpp"

#include <nlohmann/json.hpp>

namespace ehs {

Metrics MetricsAccumulator::finish() const {
  Metrics m;
  m.samples = s_.n;
  if (s_.n == 0) return m;
  const double n = static_cast<double>(s_.n);
  m.mse = s_.se2 / n;
  m.rmse = std::sqrt(m.mse);
  const double mean = s_.sx / n;
  m.std_x = std::sqrt(std::fmax(0.0, s_.sx2 / n - mean * mean));
  m.max_abs_e = s_.max_e;
  m.iae = s_.sae * tc_;
  m.effort = s_.su2 / n;
  m.chattering = (s_.t_last > s_.t_first) ? s_.chat / (s_.t_last - s_.t_first) : 0.0;
  m.max_abs_u = s_.max_u;
  return m;
}

nlohmann::json to_json(const Metrics& m) {
  // Non-finite values never reach an output file: a diverged run reports what it had.
  auto f = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"mse", f(m.mse)},       {"rmse", f(m.rmse)},           {"std_x", f(m.std_x)},
                      {"max_abs_e", f(m.max_abs_e)}, {"iae", f(m.iae)},       {"effort", f(m.effort)},
                      {"chattering", f(m.chattering)}, {"max_abs_u", f(m.max_abs_u)}, {"samples", m.samples},
                      {"diverged", m.diverged}};
  if (m.diverged) j["diverged_at_s"] = m.diverged_at_s;
  return j;
}

Metrics mean_metrics(const Metrics* m, std::size_t n) {
  Metrics r;
  if (n == 0) return r;
  double diverged_at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r.mse += m[i].mse;
    r.rmse += m[i].rmse;
    r.std_x += m[i].std_x;
    r.iae += m[i].iae;
    r.effort += m[i].effort;
    r.chattering += m[i].chattering;
    r.max_abs_e = std::fmax(r.max_abs_e, m[i].max_abs_e);
    r.max_abs_u = std::fmax(r.max_abs_u, m[i].max_abs_u);
    r.samples += m[i].samples;
    if (m[i].diverged && !r.diverged) diverged_at = m[i].diverged_at_s;
    r.diverged |= m[i].diverged;
  }
  const double k = static_cast<double>(n);
  r.mse /= k;
  r.rmse /= k;
  r.std_x /= k;
  r.iae /= k;
  r.effort /= k;
  r.chattering /= k;
  r.diverged_at_s = diverged_at;
  return r;
}

}  // namespace ehs
