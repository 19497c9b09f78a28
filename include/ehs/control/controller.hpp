#pragma once
/// \file
/// The study's nonlinear controllers (docs/MODEL.md §3), with the fuzzy compensation d(e, e').
///
/// Feedback linearization (study Eq. 2/9), d in volts outside 1/b_hat:
///     u = (a_hat.X + x_d''' - k2*e'' - k1*e' - k0*e)/b_hat - d,  (p + lambda)^3 by default
/// Sliding mode (study Eq. 4/5/8/10), s = e'' + 2*lambda*e' + lambda^2*e, d inside 1/b_hat:
///     u = (a_hat.X + x_d''' - 2*lambda*e'' - lambda^2*e' - K*sw(s) - d)/b_hat
/// b_hat uses the nominal Ps_hat and the measured state; its sgn is the sign of the bracket it
/// divides; Ps_hat - sgn*PL is floored at 1e-9*Ps_hat.

#include <array>

#include "ehs/plant/plant.hpp"

namespace ehs {

enum class ControllerType { fl, sm };
enum class Switching { sign, sat };

struct ControllerParams {
  ControllerType type = ControllerType::fl;
  double lambda = 6.0;  ///< 1/s
  /// FL gains; when not set explicitly they follow (p + lambda)^3.
  bool gains_explicit = false;
  double k0 = 0, k1 = 0, k2 = 0;
  Switching switching = Switching::sat;
  double K = 1000.0;  ///< sliding gain, m/s^3
  double phi = 8.0;   ///< boundary layer, m/s^2

  std::array<double, 3> fl_gains() const {
    if (gains_explicit) return {k0, k1, k2};
    return {lambda * lambda * lambda, 3.0 * lambda * lambda, 3.0 * lambda};
  }
};

/// The controller's nominal model: a_hat and the gain of b_hat, with Ps_hat.
struct NominalModel {
  PlantParams params;
  PlantCoefficients coef;
  explicit NominalModel(const PlantParams& p = {}) : params(p), coef(coefficients(p)) {}
};

/// What control_law() reads: the controller's constants and its nominal model, resolved once
/// (FL gains, 2*lambda, lambda^2, the b_hat floor 1e-9*Ps_hat). Masks select the controller
/// and the switching function per lane (bool for one controller).
template <class S>
struct BasicControlCoefficients {
  mask_t<S> sm{};       ///< sliding mode (else feedback linearization)
  mask_t<S> sw_sign{};  ///< SM switching sgn(s) (else sat(s/phi))
  S k0{0.0}, k1{0.0}, k2{0.0};                ///< FL gains
  S lam2{0.0}, lamsq{0.0}, K{0.0}, phi{1.0};  ///< SM: 2*lambda, lambda^2, K, phi
  BasicPlantCoefficients<S> model;            ///< nominal a_hat, load pressure and b_gain
  S Ps{0.0}, floor{0.0};                      ///< Ps_hat and 1e-9*Ps_hat

  template <class F, class... C>
  static void zip_fields(F&& f, C&... c) {
    f(c.sm...), f(c.sw_sign...), f(c.k0...), f(c.k1...), f(c.k2...), f(c.lam2...), f(c.lamsq...), f(c.K...);
    f(c.phi...), f(c.Ps...), f(c.floor...);
    BasicPlantCoefficients<S>::zip_fields(f, c.model...);
  }
};
using ControlCoefficients = BasicControlCoefficients<double>;

inline ControlCoefficients control_coefficients(const ControllerParams& cp, const NominalModel& m) {
  ControlCoefficients c;
  c.sm = cp.type == ControllerType::sm;
  c.sw_sign = cp.switching == Switching::sign;
  const auto k = cp.fl_gains();
  c.k0 = k[0], c.k1 = k[1], c.k2 = k[2];
  c.lam2 = 2.0 * cp.lambda;
  c.lamsq = cp.lambda * cp.lambda;
  c.K = cp.K;
  c.phi = cp.phi;
  c.model = m.coef;
  c.Ps = m.params.Ps;
  c.floor = 1e-9 * m.params.Ps;
  return c;
}

/// Command u (volts, before saturation) for state X, desired x_d and its derivatives, and
/// compensation d: the controller's part of the closed-loop body (core/lane_vector.hpp). Both
/// controllers' brackets are formed and one is selected, so a lane batch may mix them.
template <class T, class S, class R>
EHS_INLINE T control_law(const BasicControlCoefficients<S>& c, const std::array<T, 3>& X, const std::array<R, 4>& xd,
                         const T& d) {
  using std::sqrt;
  const T e = X[0] - xd[0], de = X[1] - xd[1], dde = X[2] - xd[2];
  const BasicPlantCoefficients<S>& m = c.model;
  const T aX = m.a0 * X[0] + m.a1 * X[1] + m.a2 * X[2];
  const T PL = load_pressure(m, X[0], X[1], X[2]);
  const T bracket = choose(
      c.sm,
      [&]() EHS_LAMBDA {  // sliding mode
        const T s = dde + c.lam2 * de + c.lamsq * e;
        const T sw = choose(
            c.sw_sign, [&]() EHS_LAMBDA { return T(sign_of(s)); },
            [&]() EHS_LAMBDA {
              const T r = s / c.phi;
              return select(r > 1.0, T(1.0), select(r < -1.0, T(-1.0), r));
            });
        return T(aX + xd[3] - c.lam2 * dde - c.lamsq * de - c.K * sw - d);
      },
      [&]() EHS_LAMBDA { return T(aX + xd[3] - c.k2 * dde - c.k1 * de - c.k0 * e); });  // feedback linearization
  // b_hat(bracket): the sign is the bracket's; Ps_hat - sgn*PL floored at 1e-9*Ps_hat
  T dp = c.Ps - sign_of(bracket) * PL;
  dp = select(dp < c.floor, T(c.floor), dp);
  const T q = bracket / (m.b_gain * sqrt(dp));
  return select(c.sm, q, T(q - d));
}

/// control_law() from the controller's parameters (resolves the coefficients on every call).
template <class T>
T control_law(const ControllerParams& cp, const NominalModel& m, const std::array<T, 3>& X,
              const std::array<double, 4>& xd, const T& d) {
  return control_law(control_coefficients(cp, m), X, xd, d);
}

}  // namespace ehs
