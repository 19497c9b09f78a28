#pragma once
/// \file
/// The closed loop's body, written once for every scalar (core/lane_vector.hpp): what one
/// controller sample computes from the measured state, and what one plant step integrates.
/// simulate<T>() (sim/simulator.hpp) runs it for double and ceres::Jet, the lane kernel
/// (src/sim/lane_kernel.inc) for Lanes of 8 simulations at once; both drive it over the same
/// samples and steps, so a lane's metrics are bit-identical to its simulation alone.
///
///   controller sample k:  d = TSK(e, e'), u = control_law(X, x_d, d), v = DZ(sat(u)),
///                         diverged when |x| > x_limit, |u| > u_limit or x', x'' not finite
///   plant step n:         RK4 over [n dt, (n+1) dt) with v held (or the first-order valve's
///                         spool following sat(u) exactly, plant.hpp)

#include <array>
#include <cfloat>

#include "ehs/control/controller.hpp"
#include "ehs/core/lane_vector.hpp"
#include "ehs/plant/plant.hpp"

namespace ehs {

/// Everything the body reads, resolved once per simulation (per lane: a Lanes value). The
/// two flags (Coulomb friction, first-order valve) select code, so a lane batch shares them.
template <class S>
struct LoopCoefficients {
  BasicPlantCoefficients<S> plant;     ///< the true plant
  BasicControlCoefficients<S> control; ///< controller and nominal model
  S u_max{6.0};                        ///< saturation, V
  BasicDeadZone<S> dead_zone;
  S x_limit{10.0}, u_limit{1e6};       ///< divergence limits
  bool valve = false;                  ///< first-order valve (then eh, e1 are used)
  S eh{0.0}, e1{0.0};                  ///< e^(-dt/(2 tau)), e^(-dt/tau)

  template <class F, class... C>
  static void zip_fields(F&& f, C&... c) {
    BasicPlantCoefficients<S>::zip_fields(f, c.plant...);
    BasicControlCoefficients<S>::zip_fields(f, c.control...);
    f(c.u_max...), f(c.dead_zone.delta_l...), f(c.dead_zone.delta_r...), f(c.dead_zone.m_l...);
    f(c.dead_zone.m_r...), f(c.x_limit...), f(c.u_limit...), f(c.eh...), f(c.e1...);
  }
};

/// What one controller sample produces.
template <class T>
struct ControlOutput {
  T u;         ///< commanded, before saturation
  T u_sat;     ///< sat(u) (the spool's target with a first-order valve)
  T v;         ///< DZ(sat(u)), the effective valve command of an ideal valve
  value_t<T> s;  ///< sgn(v)
  mask_t<T> diverged;
};

/// The divergence test of a sample: !(|x| <= x_limit) || !(|u| <= u_limit) || x' or x'' not
/// finite (NaN fails every comparison).
template <class T, class S>
EHS_INLINE mask_t<T> diverging(const LoopCoefficients<S>& c, const PlantState<T>& X, const T& u) {
  return lnot(value_abs(X[0]) <= c.x_limit) | lnot(value_abs(u) <= c.u_limit) | lnot(value_abs(X[1]) <= DBL_MAX) |
         lnot(value_abs(X[2]) <= DBL_MAX);
}

/// One controller sample for state X, desired xd and compensation d.
template <class T, class S, class R>
EHS_INLINE ControlOutput<T> controller_sample(const LoopCoefficients<S>& c, const PlantState<T>& X,
                                              const std::array<R, 4>& xd, const T& d) {
  ControlOutput<T> o;
  o.u = control_law(c.control, X, xd, d);
  o.u_sat = saturate(o.u, c.u_max);
  o.v = dead_zone(o.u_sat, c.dead_zone);
  o.s = sign_of(o.v);
  o.diverged = diverging(c, X, o.u);
  return o;
}

/// One plant step of length dt with the sample's held command (v of sign s, or the spool
/// following u_sat), supply pressure ps0, psh, ps1 at the stage times.
template <class T, class S, class G, class P>
EHS_INLINE void plant_step(const LoopCoefficients<S>& c, PlantState<T>& X, T& spool, const T& u_sat, const T& v,
                           const G& s, double dt, const P& ps0, const P& psh, const P& ps1) {
  if (c.valve) {
    const ValveStages<T> vs = valve_stages(c.dead_zone, spool, u_sat, c.eh, c.e1);
    rk4_step(c.plant, X, vs.v0, vs.vh, vs.v1, dt, ps0, psh, ps1);
  } else {
    rk4_step(c.plant, X, v, s, v, s, v, s, dt, ps0, psh, ps1);
  }
}

}  // namespace ehs
