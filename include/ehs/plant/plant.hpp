#pragma once
/// \file
/// The "true" electro-hydraulic plant (docs/MODEL.md section 1).
///
///     x''' = -a0*x - a1*x' - a2*x'' + b(X, v, t) * v,        v = DZ(sat(u))
///     a0 = 4*beta*Ctp*Ks/(Vt*Mt)
///     a1 = Ks/Mt + 4*beta*Ap^2/(Vt*Mt) + 4*beta*Ctp*Bt/(Vt*Mt)
///     a2 = Bt/Mt + 4*beta*Ctp/Vt
///     PL = (Mt*x'' + Bt*x' + Ks*x)/Ap
///     b  = 4*beta*Ap/(Vt*Mt) * Cd*w*kv * sqrt(max(0, Ps(t) - sgn(v)*PL)/rho)
///
/// Two terms real rigs show, both off by default (the study's plant is the one above):
/// - Coulomb friction Ff = Fc*tanh(x'/wf) (smoothed over the velocity width wf so the model
///   stays differentiable). It enters the force balance Mt*x'' + Bt*x' + Ks*x + Ff = Ap*PL, so
///     PL    = (Mt*x'' + Bt*x' + Ks*x + Ff)/Ap
///     x''' += -4*beta*Ctp/(Vt*Mt) * Ff - Fc/(wf*Mt) * (1 - tanh^2(x'/wf)) * x''
/// - First-order valve dynamics with time constant tau: the spool s (in volts of command)
///   follows s' = (sat(u) - s)/tau and the dead-zone acts on the spool, v = DZ(s). With u held
///   over a plant step the spool is integrated exactly, s(t0 + h) = sat(u) + (s(t0) - sat(u))*e^(-h/tau),
///   and the RK4 stages see v at t0, t0 + dt/2 and t0 + dt.
/// The parameters are templated on their scalar S (double, or ceres::Jet when `ehstune identify`
/// differentiates the trajectory with respect to them); the state on its scalar T.

#include <array>
#include <cstdint>
#include <type_traits>

#include "ehs/core/lane_vector.hpp"
#include "ehs/core/number_range.hpp"
#include "ehs/core/scalar.hpp"

namespace ehs {

/// Non-symmetric dead-zone of the valve, volts (docs/MODEL.md section 1, step 2).
template <class S>
struct BasicDeadZone {
  S delta_l{-0.1};  ///< left break point, V
  S delta_r{1.5};   ///< right break point, V
  S m_l{1.0};       ///< left slope
  S m_r{1.0};       ///< right slope
};
using DeadZone = BasicDeadZone<double>;

enum class FluctuationProfile { none, constant, sine, random };

/// Supply-pressure fluctuation eps(t): Ps(t) = Ps_hat*(1 + eps(t)).
struct SupplyFluctuation {
  FluctuationProfile profile = FluctuationProfile::sine;
  double amplitude = 0.12;     ///< relative (0.12 = 12 %)
  double frequency_hz = 0.05;  ///< sine frequency, Hz
  double phase = 0.0;          ///< sine phase, rad
  double hold_s = 1.0;         ///< random: hold time of each draw, s
  std::uint64_t seed = 0;      ///< random: seed
};

/// What the config, `to_json` and `ehstune identify` know of one scalar plant parameter: a row of
/// BasicPlantParams::zip_fields.
struct PlantField {
  enum class Group {
    study,          ///< the study's parameters, keys of "plant"
    dead_zone,      ///< keys of "plant.dead_zone" (read and written with that object)
    optional_term,  ///< the optional terms of real rigs: off by default, written only when used
  };
  const char* name;   ///< path under "plant": "kv", "dead_zone.delta_l"
  const char* unit;   ///< "" for a dimensionless parameter
  NumberRange range;  ///< what the config accepts
  Group group = Group::study;
  bool identifiable = false;  ///< `ehstune identify --free` may fit it (README "Identification")
  double lo = 0.0, hi = 0.0;  ///< identify: physical bounds of the estimate
  double zero_scale = 1.0;    ///< identify: search scale when the start value is 0
  double zero_start = 0.0;    ///< identify: start used when the config's 0 is outside [lo, hi]

  /// The key in the JSON object the parameter lives in ("delta_l" for "dead_zone.delta_l").
  constexpr const char* key() const { return group == Group::dead_zone ? name + sizeof("dead_zone.") - 1 : name; }
  /// This row, fittable by identify within [lo, hi].
  constexpr PlantField fit(double l, double h, double zscale = 1.0, double zstart = 0.0) const {
    PlantField f = *this;
    f.identifiable = true, f.lo = l, f.hi = h, f.zero_scale = zscale, f.zero_start = zstart;
    return f;
  }
};

/// Physical parameters. Defaults: docs/MODEL.md table with the paper presets.
///
/// A new scalar parameter is its member here and its row in zip_fields() below: the config
/// parser, `to_json`, plant_as() (double to ceres::Jet) and `ehstune identify --free` all iterate
/// that one list (docs/architecture.md, "Adding a plant term").
template <class S>
struct BasicPlantParams {
  S Mt{250.0};     ///< total moving mass, kg
  S Vt{6e-5};      ///< total actuator volume, m^3
  S Ap{3e-4};      ///< piston area, m^2
  S Ks{75.0};      ///< load spring, N/m
  S Bt{100.0};     ///< viscous friction, N s/m
  S beta{7e8};     ///< effective bulk modulus, Pa
  S Ctp{2e-12};    ///< total leakage coefficient, m^3/(s Pa)
  S Cd{0.6};       ///< discharge coefficient
  S w{2.5e-2};     ///< orifice area gradient, m
  S rho{850.0};    ///< oil density, kg/m^3
  S Ps{7e6};       ///< nominal supply pressure Ps_hat, Pa
  S kv{3e-6};      ///< valve gain, m/V
  double u_max = 6.0;  ///< voltage limit, V
  BasicDeadZone<S> dead_zone;
  SupplyFluctuation supply;
  S valve_time_constant_s{0.0};             ///< tau of the first-order valve, s (0 = ideal valve)
  S coulomb_friction_N{0.0};                ///< Coulomb friction force Fc, N (0 = none)
  double coulomb_friction_width_mps = 1e-2;  ///< smoothing width wf of tanh(x'/wf), m/s

  /// Every scalar parameter once, in the order the parser reads them (an error names the first
  /// bad one: the study's, the dead zone's, then the optional terms; the supply fluctuation is
  /// read apart): f(row, member of each of p...).
  template <class F, class... P>
  static void zip_fields(F&& f, P&... p) {
    using G = PlantField::Group;
    constexpr NumberRange pos = NumberRange::positive(), nonneg = NumberRange::non_negative(), any{};
    f(PlantField{"Mt", "kg", pos}.fit(1e-3, 1e7), p.Mt...);
    f(PlantField{"Vt", "m^3", pos}.fit(1e-9, 10.0, 1e-5), p.Vt...);
    f(PlantField{"Ap", "m^2", pos}.fit(1e-8, 10.0, 1e-4), p.Ap...);
    f(PlantField{"Ks", "N/m", nonneg}.fit(0.0, 1e10, 100.0), p.Ks...);
    f(PlantField{"Bt", "N s/m", nonneg}.fit(0.0, 1e9, 100.0), p.Bt...);
    f(PlantField{"beta", "Pa", pos}.fit(1e6, 1e11, 1e8), p.beta...);
    f(PlantField{"Ctp", "m^3/(s Pa)", nonneg}.fit(0.0, 1e-6, 1e-12), p.Ctp...);
    f(PlantField{"Cd", "", pos}.fit(1e-3, 1.0, 0.6), p.Cd...);
    f(PlantField{"w", "m", pos}.fit(1e-6, 10.0, 1e-2), p.w...);
    f(PlantField{"rho", "kg/m^3", pos}, p.rho...);
    f(PlantField{"Ps", "Pa", pos}, p.Ps...);
    f(PlantField{"kv", "m/V", pos}.fit(1e-10, 1e-1, 1e-6), p.kv...);
    f(PlantField{"u_max", "V", pos}, p.u_max...);
    f(PlantField{"dead_zone.delta_l", "V", any, G::dead_zone}.fit(-1000.0, 1000.0), p.dead_zone.delta_l...);
    f(PlantField{"dead_zone.delta_r", "V", any, G::dead_zone}.fit(-1000.0, 1000.0), p.dead_zone.delta_r...);
    f(PlantField{"dead_zone.m_l", "", pos, G::dead_zone}.fit(1e-3, 1e3), p.dead_zone.m_l...);
    f(PlantField{"dead_zone.m_r", "", pos, G::dead_zone}.fit(1e-3, 1e3), p.dead_zone.m_r...);
    f(PlantField{"valve_time_constant_s", "s", {0.0, 10.0, false, false}, G::optional_term}.fit(1e-4, 10.0, 1e-2, 5e-3),
      p.valve_time_constant_s...);
    f(PlantField{"coulomb_friction_N", "N", {0.0, 1e9, false, false}, G::optional_term}.fit(0.0, 1e8, 10.0),
      p.coulomb_friction_N...);
    f(PlantField{"coulomb_friction_width_mps", "m/s", {0.0, 1e3, true, false}, G::optional_term},
      p.coulomb_friction_width_mps...);
  }
};
using PlantParams = BasicPlantParams<double>;

/// The parameters in another scalar (identification: double to ceres::Jet).
template <class S>
BasicPlantParams<S> plant_as(const PlantParams& p) {
  BasicPlantParams<S> q;
  BasicPlantParams<S>::zip_fields([](const PlantField&, auto& dst, const auto& src) { dst = std::remove_cvref_t<decltype(dst)>(src); }, q, p);
  q.supply = p.supply;
  return q;
}

/// Coefficients derived once from the parameters: everything the plant's right-hand side
/// reads (the closed-loop body holds these, not the parameters). `zip_fields` visits the S
/// fields of one or several coefficient sets in one fixed order (the lane loader transposes
/// scalar sets into Lanes with it); the two flags are batch-wide (src/sim/lanes.cpp).
template <class S>
struct BasicPlantCoefficients {
  S a0{0.0}, a1{0.0}, a2{0.0};
  S b_gain{0.0};  ///< 4*beta*Ap/(Vt*Mt) * Cd*w*kv / sqrt(rho): b = b_gain*sqrt(max(0, Ps - sgn*PL))
  S inv_Ap{0.0};
  S Mt{0.0}, Bt{0.0}, Ks{0.0};  ///< of the load pressure
  bool friction = false;  ///< the Coulomb term is on (then Fc, f0, f1 and inv_wf are used)
  S Fc{0.0};               ///< Coulomb force, N
  S f0{0.0};               ///< 4*beta*Ctp/(Vt*Mt)
  S f1{0.0};               ///< Fc/(wf*Mt)
  S inv_wf{0.0};           ///< 1/wf

  template <class F, class... C>
  static void zip_fields(F&& f, C&... c) {
    f(c.a0...), f(c.a1...), f(c.a2...), f(c.b_gain...), f(c.inv_Ap...), f(c.Mt...), f(c.Bt...), f(c.Ks...);
    f(c.Fc...), f(c.f0...), f(c.f1...), f(c.inv_wf...);
  }
};
using PlantCoefficients = BasicPlantCoefficients<double>;

/// True when the plant is the study's: every optional term at its default (so to_json leaves
/// them out and the study's configs and their hashes stay as they were).
template <class S>
bool standard_plant(const BasicPlantParams<S>& p) {
  bool standard = true;
  const BasicPlantParams<S> d;
  BasicPlantParams<S>::zip_fields(
      [&](const PlantField& f, const auto& a, const auto& b) {
        if (f.group == PlantField::Group::optional_term && value_of(a) != value_of(b)) standard = false;
      },
      p, d);
  return standard;
}

/// `force_friction` keeps the Coulomb term on at Fc = 0 (identification, where Fc is a free
/// parameter whose derivative must exist at a start of 0).
template <class S>
BasicPlantCoefficients<S> coefficients(const BasicPlantParams<S>& p, bool force_friction = false) {
  using std::sqrt;
  BasicPlantCoefficients<S> c;
  const S vm = p.Vt * p.Mt;
  c.a0 = 4.0 * p.beta * p.Ctp * p.Ks / vm;
  c.a1 = p.Ks / p.Mt + 4.0 * p.beta * p.Ap * p.Ap / vm + 4.0 * p.beta * p.Ctp * p.Bt / vm;
  c.a2 = p.Bt / p.Mt + 4.0 * p.beta * p.Ctp / p.Vt;
  c.b_gain = 4.0 * p.beta * p.Ap / vm * p.Cd * p.w * p.kv / sqrt(p.rho);
  c.inv_Ap = 1.0 / p.Ap;
  c.Mt = p.Mt, c.Bt = p.Bt, c.Ks = p.Ks;
  c.friction = force_friction || value_of(p.coulomb_friction_N) != 0.0;
  if (c.friction) {
    c.Fc = p.coulomb_friction_N;
    c.f0 = 4.0 * p.beta * p.Ctp / vm;
    c.inv_wf = S(1.0 / p.coulomb_friction_width_mps);
    c.f1 = p.coulomb_friction_N * c.inv_wf / p.Mt;
  }
  return c;
}

// --- The plant's part of the closed-loop body (core/lane_vector.hpp: T is double, ceres::Jet
// or Lanes; S, the coefficients' scalar, is double, Jet or the same Lanes). Every branch is a
// select; on a Jet it compares the value part, and the derivative follows the side selected.

/// sat(u): clamp to [-u_max, u_max].
template <class T, class U>
EHS_INLINE T saturate(const T& u, const U& u_max) {
  return select(u > u_max, T(u_max), select(u < -u_max, T(-u_max), u));
}

/// DZ(u): m_r*(u - delta_r) above delta_r, m_l*(u - delta_l) below delta_l, 0 between.
template <class T, class S>
EHS_INLINE T dead_zone(const T& u, const BasicDeadZone<S>& dz) {
  return select(u >= dz.delta_r, T(dz.m_r * (u - dz.delta_r)),
                select(u <= dz.delta_l, T(dz.m_l * (u - dz.delta_l)), T(0.0)));
}

/// The SplitMix64 mixer named by docs/MODEL.md (random supply profile).
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Relative supply fluctuation eps(t).
inline double supply_eps(const SupplyFluctuation& f, double t) {
  switch (f.profile) {
    case FluctuationProfile::none:
      return 0.0;
    case FluctuationProfile::constant:
      return f.amplitude;
    case FluctuationProfile::sine:
      return f.amplitude * std::sin(2.0 * M_PI * f.frequency_hz * t + f.phase);
    case FluctuationProfile::random: {
      const auto k = static_cast<std::uint64_t>(std::floor(t / f.hold_s + 1e-12));
      const double u01 = static_cast<double>(splitmix64((f.seed << 32) ^ k) >> 11) / 9007199254740992.0;
      return f.amplitude * (2.0 * u01 - 1.0);
    }
  }
  return 0.0;
}

/// Load pressure PL = (Mt*x'' + Bt*x' + Ks*x)/Ap, Pa.
template <class T, class S>
EHS_INLINE T load_pressure(const BasicPlantCoefficients<S>& c, const T& x, const T& xd, const T& xdd) {
  return (c.Mt * xdd + c.Bt * xd + c.Ks * x) * c.inv_Ap;
}

/// Orifice input gain b at supply pressure `ps` for a valve command of sign `s`:
/// b_gain*sqrt(max(0, ps - s*PL)). Never takes the root of a negative number (nor of a NaN);
/// at a closed orifice it is a constant 0 (no infinite derivative).
template <class T, class S, class P, class G>
EHS_INLINE T input_gain(const BasicPlantCoefficients<S>& c, const P& ps, const G& s, const T& PL) {
  using std::sqrt;
  const T dp = ps - s * PL;
  const auto open = dp > 0.0;
  // (Lanes compute both sides: the root of max(dp, 0), never of a negative number or NaN.)
  return choose(
      open, [&]() EHS_LAMBDA { return T(c.b_gain * sqrt(select(open, dp, T(0.0)))); },
      [&]() EHS_LAMBDA { return T(0.0); });
}

/// Plant state X = [x, x', x''].
template <class T>
using PlantState = std::array<T, 3>;

/// The plant's load pressure with the forces of its optional terms,
/// PL = (Mt*x'' + Bt*x' + Ks*x + Ff)/Ap, and what plant_rhs() needs of them again.
template <class T>
struct PlantLoad {
  T PL;
  T th;  ///< tanh(x'/wf) (friction only)
};
template <class T, class S>
EHS_INLINE PlantLoad<T> plant_load(const BasicPlantCoefficients<S>& c, const PlantState<T>& X) {
  using std::tanh;
  PlantLoad<T> L{load_pressure(c, X[0], X[1], X[2]), T(0.0)};
  // An optional term adds its force to PL here and its part of x''' in plant_rhs(): the two
  // halves of its formula (the file's header).
  if (c.friction) {
    L.th = tanh(X[1] * c.inv_wf);
    L.PL = L.PL + c.Fc * L.th * c.inv_Ap;
  }
  return L;
}
template <class T, class S>
EHS_INLINE T plant_load_pressure(const BasicPlantCoefficients<S>& c, const PlantState<T>& X) {
  return plant_load(c, X).PL;
}

/// dX/dt of the true plant for an effective valve command v of sign s (constant over the stage).
/// (The terms are applied in sequence, x3 = x3 - ..., the same operations in the same order as
/// the one expression they replace, so every result is unchanged bit for bit.)
template <class T, class S, class P, class G>
EHS_INLINE PlantState<T> plant_rhs(const BasicPlantCoefficients<S>& c, const PlantState<T>& X, const T& v, const G& s,
                                   const P& ps) {
  const PlantLoad<T> L = plant_load(c, X);
  const T b = input_gain(c, ps, s, L.PL);
  T x3 = -c.a0 * X[0] - c.a1 * X[1] - c.a2 * X[2] + b * v;
  if (c.friction) x3 = x3 - c.f0 * (c.Fc * L.th) - c.f1 * (1.0 - L.th * L.th) * X[2];
  return {X[1], X[2], x3};
}
template <class T, class S, class P>
EHS_INLINE PlantState<T> plant_rhs(const BasicPlantCoefficients<S>& c, const PlantState<T>& X, const T& v, const P& ps) {
  return plant_rhs(c, X, v, sign_of(v), ps);
}

/// One classic RK4 step of length dt from time t, the effective valve command being v0, vh and
/// v1 at t, t + dt/2 and t + dt (all equal for an ideal valve) with signs s0, sh, s1. (Forced
/// inline + unrolled: at -O2 GCC otherwise keeps the 3-element loops rolled and spills every
/// stage through the stack, ~0.7x the speed; docs/performance.md.) `ps0`, `psh`, `ps1` are the
/// supply pressure at the same times (evaluated by the caller, once per distinct stage time).
template <class T, class S, class P, class G>
EHS_INLINE void rk4_step(const BasicPlantCoefficients<S>& c, PlantState<T>& X, const T& v0, const G& s0, const T& vh,
                         const G& sh, const T& v1, const G& s1, double dt, const P& ps0, const P& psh, const P& ps1) {
  const PlantState<T> k1 = plant_rhs(c, X, v0, s0, ps0);
  PlantState<T> Y;
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) Y[i] = X[i] + (0.5 * dt) * k1[i];
  const PlantState<T> k2 = plant_rhs(c, Y, vh, sh, psh);
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) Y[i] = X[i] + (0.5 * dt) * k2[i];
  const PlantState<T> k3 = plant_rhs(c, Y, vh, sh, psh);
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) Y[i] = X[i] + dt * k3[i];
  const PlantState<T> k4 = plant_rhs(c, Y, v1, s1, ps1);
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) X[i] = X[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

/// rk4_step() with the three stage commands (their signs taken here).
template <class T, class S, class P>
EHS_INLINE void rk4_step(const BasicPlantCoefficients<S>& c, PlantState<T>& X, const T& v0, const T& vh, const T& v1,
                         double dt, const P& ps0, const P& psh, const P& ps1) {
  rk4_step(c, X, v0, sign_of(v0), vh, sign_of(vh), v1, sign_of(v1), dt, ps0, psh, ps1);
}

/// rk4_step() with an ideal valve: v constant over the step.
template <class T, class S, class P>
EHS_INLINE void rk4_step(const BasicPlantCoefficients<S>& c, PlantState<T>& X, const T& v, double dt, const P& ps0,
                         const P& psh, const P& ps1) {
  const auto s = sign_of(v);
  rk4_step(c, X, v, s, v, s, v, s, dt, ps0, psh, ps1);
}

/// The effective valve commands at the three RK4 stage times of one plant step with a
/// first-order valve: the spool, at its exact solution for the held command `usat`, through the
/// dead-zone. `eh` = e^(-dt/(2 tau)), `e1` = e^(-dt/tau); `spool` advances to the step's end.
template <class T>
struct ValveStages {
  T v0, vh, v1;
};
template <class T, class S>
EHS_INLINE ValveStages<T> valve_stages(const BasicDeadZone<S>& dz, T& spool, const T& usat, const S& eh, const S& e1) {
  const T sh = usat + (spool - usat) * eh;
  const T s1 = usat + (spool - usat) * e1;
  ValveStages<T> r{dead_zone(spool, dz), dead_zone(sh, dz), dead_zone(s1, dz)};
  spool = s1;
  return r;
}

}  // namespace ehs
