#pragma once
/// \file
/// Tracking metrics over the controller samples t_start <= t_k <= T (docs/MODEL.md §5).
///   mse = mean(e_k^2), rmse = sqrt(mse), std_x = population std of x_k, max_abs_e,
///   iae = sum|e_k|*Tc, effort = mean(sat(u_k)^2), chattering = sum|sat(u_k) - sat(u_{k-1})| /
///   (t_last - t_first), max_abs_u of the commanded u before the clamp.

#include <cmath>
#include <cstddef>
#include <nlohmann/json_fwd.hpp>

#include "ehs/core/lane_vector.hpp"

namespace ehs {

struct Metrics {
  double mse = 0, rmse = 0, std_x = 0, max_abs_e = 0, iae = 0, effort = 0, chattering = 0, max_abs_u = 0;
  std::size_t samples = 0;
  bool diverged = false;
  double diverged_at_s = 0;  ///< time of the sample that diverged (0 when not diverged)
};

/// Running sums over the samples in the window: the metrics' part of the closed-loop body
/// (core/lane_vector.hpp). `add` adds one sample where `keep` (a lane batch masks out the lanes
/// that diverged or are parked); the sample count and window times are common to all lanes.
template <class S>
struct BasicMetricSums {
  std::size_t n = 0;
  double t_first = 0, t_last = 0;
  S prev_usat{0.0}, se2{0.0}, sx{0.0}, sx2{0.0}, sae{0.0}, su2{0.0}, chat{0.0}, max_e{0.0}, max_u{0.0};

  template <class M>
  EHS_INLINE void add(const M& keep, double t, const S& x, const S& e, const S& u, const S& u_sat) {
    using std::fabs;
    if (n == 0)
      t_first = t;
    else
      chat = select(keep, S(chat + fabs(u_sat - prev_usat)), chat);
    prev_usat = select(keep, u_sat, prev_usat);
    t_last = t;
    se2 = select(keep, S(se2 + e * e), se2);
    sx = select(keep, S(sx + x), sx);
    sx2 = select(keep, S(sx2 + x * x), sx2);
    sae = select(keep, S(sae + fabs(e)), sae);
    su2 = select(keep, S(su2 + u_sat * u_sat), su2);
    // fmax(m, |y|) for m >= +0 that is never NaN: |y| where |y| > m, else m (also for NaN |y|).
    const S ae = fabs(e), au = fabs(u);
    max_e = select(keep & (ae > max_e), ae, max_e);
    max_u = select(keep & (au > max_u), au, max_u);
    ++n;
  }

  template <class F, class... C>
  static constexpr void zip_fields(F&& f, C&... c) {
    f(c.prev_usat...), f(c.se2...), f(c.sx...), f(c.sx2...), f(c.sae...), f(c.su2...), f(c.chat...);
    f(c.max_e...), f(c.max_u...);
  }
};

/// The sums of one simulation and the metrics they give.
class MetricsAccumulator {
 public:
  using Sums = BasicMetricSums<double>;
  explicit MetricsAccumulator(double tc) : tc_(tc) {}
  MetricsAccumulator(double tc, const Sums& s) : tc_(tc), s_(s) {}
  void add(double t, double x, double e, double u, double u_sat) { s_.add(true, t, x, e, u, u_sat); }
  Metrics finish() const;

 private:
  double tc_;
  Sums s_;
};

nlohmann::json to_json(const Metrics& m);

/// Field-wise mean over scenarios (fixed order; max_abs_* are maxima, diverged = any).
Metrics mean_metrics(const Metrics* m, std::size_t n);

}  // namespace ehs
