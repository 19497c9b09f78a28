#pragma once
/// \file
/// The closed loop: RK4 plant at dt, controller sampled every Tc = 1/controller_rate_hz with
/// zero-order hold (docs/MODEL.md §2). Samples t_k = k*Tc, k = 0..floor(T/Tc + 1e-9); the
/// controller reads the exact state at t_k, then the plant is integrated over [t_k, t_{k+1});
/// nothing is integrated after the last sample. Plant step n covers [n*dt, (n+1)*dt); the supply
/// pressure is evaluated at each distinct RK4 stage time.
///
/// Templated on the scalar T (double or ceres::Jet): only the compensator's tuned values need to
/// be T, but the state then depends on them, so the whole loop runs in T. The loop allocates
/// nothing, makes no virtual call and does no I/O; an observer (inlined) sees every sample.

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "ehs/control/controller.hpp"
#include "ehs/fuzzy/precision.hpp"
#include "ehs/fuzzy/tsk.hpp"
#include "ehs/plant/plant.hpp"
#include "ehs/sim/closed_loop.hpp"
#include "ehs/sim/metrics.hpp"
#include "ehs/sim/trajectory.hpp"

namespace ehs {

struct SimulationParams {
  double dt = 1e-3;                  ///< plant step, s
  double controller_rate_hz = 500;   ///< controller sampling rate, Hz
  double horizon_s = 0;              ///< T, s (0 = one period of x_d, resolved by the config)
  double t_start = 0;                ///< metric window start, s
  double x_limit = 10.0;             ///< |x| beyond this (m) is divergence
  double u_limit = 1e6;              ///< |u| beyond this (V, commanded) is divergence
};

struct SimSpec;

/// Values of a simulation that do not depend on the compensator, computed once and shared
/// read-only by every run of the same spec: the supply pressure at every RK4 stage time
/// (ps[i] at t = i*dt/2 as the loop writes it: n*dt and n*dt + 0.5*dt) and the desired
/// trajectory at every sample. They hold exactly what the loop would compute on the fly, so a
/// run with tables is bit-identical to one without; they only save ~160k sin/cos per run.
struct SimTables {
  std::vector<double> ps;
  std::vector<std::array<double, 4>> xd;
};

/// Everything a simulation needs except the compensator (plain data, copyable, thread-safe).
struct SimSpec {
  PlantParams plant;          ///< the true plant
  NominalModel model;         ///< the controller's nominal model
  ControllerParams controller;
  Trajectory trajectory;
  SimulationParams sim;
  /// Optional precomputed tables (see SimTables); must be rebuilt after any change to the spec.
  std::shared_ptr<const SimTables> tables;

  double controller_period() const { return 1.0 / sim.controller_rate_hz; }
  int steps_per_sample() const { return static_cast<int>(std::lround(controller_period() / sim.dt)); }
  std::size_t last_sample() const {
    return static_cast<std::size_t>(std::floor(sim.horizon_s / controller_period() + 1e-9));
  }
};

/// What an observer sees at each controller sample.
template <class T>
struct Sample {
  std::size_t k;
  double t;
  const PlantState<T>& X;
  const std::array<double, 4>& xd;
  const T& e;
  const T& de;
  const T& u;       ///< commanded, before saturation
  const T& v;       ///< effective valve command DZ(sat(u)) (with a first-order valve: its steady state)
  double ps;        ///< supply pressure at t_k, Pa
  bool in_window;   ///< t_start <= t_k
};

struct NoObserver {
  template <class S>
  void operator()(const S&) const {}
};

/// Supply pressure at time t, Pa.
inline double supply_pressure(const PlantParams& p, double t) { return p.Ps * (1.0 + supply_eps(p.supply, t)); }

/// Builds the tables of `spec` (as it is now).
std::shared_ptr<const SimTables> make_tables(const SimSpec& spec);
/// True when make_tables(a) and make_tables(b) hold the same values (same supply pressure and
/// fluctuation, trajectory and timing), so one table can serve both (e.g. a sweep over kv).
bool same_tables(const SimSpec& a, const SimSpec& b);

/// The metric window: samples at t >= window_start() (t_start to 1e-12 s); in_window() is that test.
inline double window_start(const SimulationParams& sim) { return sim.t_start - 1e-12; }
inline bool in_window(const SimulationParams& sim, double t) { return t >= window_start(sim); }

/// The tables of `spec` if they fit it: tables made for another horizon or step are ignored
/// rather than read past their end.
inline const SimTables* fitting_tables(const SimSpec& spec) {
  const SimTables* tab = spec.tables.get();
  const std::size_t K = spec.last_sample();
  if (tab && (tab->xd.size() != K + 1 || tab->ps.size() != 2 * K * static_cast<std::size_t>(spec.steps_per_sample()) + 1))
    return nullptr;
  return tab;
}

/// The coefficients the closed-loop body reads (sim/closed_loop.hpp) for `spec`.
inline LoopCoefficients<double> loop_coefficients(const SimSpec& spec) {
  LoopCoefficients<double> c;
  c.plant = coefficients(spec.plant);
  c.control = control_coefficients(spec.controller, spec.model);
  c.u_max = spec.plant.u_max;
  c.dead_zone = spec.plant.dead_zone;
  c.x_limit = spec.sim.x_limit;
  c.u_limit = spec.sim.u_limit;
  // First-order valve (plant.hpp): e^(-dt/(2 tau)), e^(-dt/tau).
  const double tau = spec.plant.valve_time_constant_s, dt = spec.sim.dt;
  c.valve = tau > 0.0;
  c.eh = c.valve ? std::exp(-0.5 * dt / tau) : 0.0;
  c.e1 = c.valve ? std::exp(-dt / tau) : 0.0;
  return c;
}

/// Runs the closed loop and returns its metrics. `fuzzy` may be null (no compensation). `Comp`
/// is TskCompensator<T>, or for T = double one of the reduced-precision variants
/// (fuzzy/precision.hpp): anything with `T operator()(const T& e, const T& de) const`, resolved
/// at compile time, so the loop makes no virtual call.
template <class T, class Comp, class Observer = NoObserver>
Metrics simulate(const SimSpec& spec, const Comp* fuzzy, Observer&& observe = {}) {
  const LoopCoefficients<double> c = loop_coefficients(spec);
  const double tc = spec.controller_period();
  const double dt = spec.sim.dt;
  const int m = spec.steps_per_sample();
  const std::size_t K = spec.last_sample();
  const SimTables* tab = fitting_tables(spec);

  PlantState<T> X{T(0.0), T(0.0), T(0.0)};
  T spool = T(0.0);  // a first-order valve's spool starts at rest
  MetricsAccumulator::Sums acc;
  double ps0 = tab ? tab->ps[0] : supply_pressure(spec.plant, 0.0);
  std::size_t n = 0;  // plant step index
  for (std::size_t k = 0; k <= K; ++k) {
    const double t = static_cast<double>(k) * tc;
    const std::array<double, 4> xd = tab ? tab->xd[k] : spec.trajectory.at(t);
    const T e = X[0] - xd[0];
    const T de = X[1] - xd[1];
    const T d = fuzzy ? (*fuzzy)(e, de) : T(0.0);
    const ControlOutput<T> o = controller_sample(c, X, xd, d);
    const bool window = in_window(spec.sim, t);
    observe(Sample<T>{k, t, X, xd, e, de, o.u, o.v, ps0, window});
    if (o.diverged) {
      Metrics r = MetricsAccumulator(tc, acc).finish();
      r.diverged = true;
      r.diverged_at_s = t;
      return r;
    }
    if (window) acc.add(true, t, value_of(X[0]), value_of(e), value_of(o.u), value_of(o.u_sat));
    if (k == K) break;
    for (int j = 0; j < m; ++j, ++n) {
      double psh, ps1;
      if (tab) {
        psh = tab->ps[2 * n + 1];
        ps1 = tab->ps[2 * n + 2];
      } else {
        psh = supply_pressure(spec.plant, static_cast<double>(n) * dt + 0.5 * dt);
        ps1 = supply_pressure(spec.plant, static_cast<double>(n + 1) * dt);
      }
      plant_step(c, X, spool, o.u_sat, o.v, o.s, dt, ps0, psh, ps1);
      ps0 = ps1;
    }
  }
  return MetricsAccumulator(tc, acc).finish();
}

/// One row of a trace at the controller rate. After the first eight (t, x, x_d, e, de, u, v, Ps):
/// the rest of what the controller read at t_k, x' and x'' of the plant and x_d', x_d'' and the jerk x_d^(3)
/// (so a controller can be replayed sample by sample, e.g. the exported C code).
struct TraceRow {
  double t, x, x_d, e, de, u, v, Ps;
  double dx = 0, ddx = 0, dx_d = 0, ddx_d = 0, dddx_d = 0;
};

/// Most rows a trace may hold (simulate_trace throws std::length_error beyond; the CLI says
/// so at /simulation/horizon_s before the run): 10^6 rows, 104 MB in memory (13 doubles a row), ~300 MB of CSV.
inline constexpr std::size_t kMaxTraceRows = 1000000;

/// double-precision entry points (compiled once in src/sim/simulator.cpp).
Metrics simulate_metrics(const SimSpec& spec, const TskCompensator<double>* fuzzy);
/// The trace stops at the last row whose values are all finite (a diverging run).
Metrics simulate_trace(const SimSpec& spec, const TskCompensator<double>* fuzzy, std::vector<TraceRow>& trace);
/// The same with the compensator in any precision (`fuzzy.precision`): the variant is chosen
/// once, outside the loop (std::visit), and the double one is exactly the calls above.
Metrics simulate_metrics(const SimSpec& spec, const CompensatorVariant& fuzzy);
Metrics simulate_trace(const SimSpec& spec, const CompensatorVariant& fuzzy, std::vector<TraceRow>& trace);

}  // namespace ehs
