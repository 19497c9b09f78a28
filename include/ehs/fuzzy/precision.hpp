#pragma once
/// \file
/// The compensator as a controller without a double-precision FPU evaluates it (`fuzzy.precision`,
/// `ehstune export --format c --precision`): single precision, or Q-format fixed point.
///
/// - `float`: TskCompensator<float> on (float)e, (float)e' with the centres and outputs rounded
///   to float: the double algorithm (binary search, memberships, t-norm, weighted mean) in IEEE
///   single precision, operation for operation.
/// - `q31` / `q15`: inputs, centres and outputs are B-bit integers (B = 32 / 16) in units of a
///   power of two, v = v_q * 2^-f. f_e, f_de are the largest that hold every centre of that input
///   (the compensator is constant beyond the outer centres, so saturating an input there is
///   exact), f_d the largest that holds every rule output. Arithmetic in 2B-bit integers:
///
///       mu_hi = round((x - c_lo) * ONE / (c_hi - c_lo)),  mu_lo = ONE - mu_hi,  ONE = 2^M
///       w     = round(mu_e * mu_de / ONE)  (product)   or  min(mu_e, mu_de)
///       d_q   = round(sum w*D_q / sum w)   (0 where sum w = 0), saturated to +-(2^(B-1) - 1)
///
///   with M = 30 (q31) or 15 (q15), round = half away from zero; every intermediate fits its
///   2B-bit integer (see src/fuzzy/precision.cpp for the bounds). Inputs are converted from real
///   values by to_q(v, f) = saturate(floor(v * 2^f + 0.5)), NaN -> 0.
///
/// Each variant's operator()(double e, double de) converts, evaluates and converts back exactly
/// as the generated C (src/report/export_c.cpp) does, so the simulator and the C agree bit for
/// bit (tests/precision_test.cpp).
///
/// Error against the double compensator (measure_precision_bound): with paired rules the double
/// compensator jumps from D_r to 0 at the edge of a region where no rule fires, and next to that
/// edge its total firing strength W = sum w_r tends to 0 while d stays at D_r. No finite-precision
/// variant can follow it there. The stated bound therefore holds outside the *jump band*: the
/// inputs where 0 < W < tau for the double or for the variant (tau = 2^-8 for q15, 2^-16 for q31,
/// 2^-12 for float). Inside the band the variant returns a weighted mean of the outputs of the
/// rules it fires, or 0. Grid rules have no band (W >= 1 everywhere).

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "ehs/fuzzy/tsk.hpp"

namespace ehs {

enum class Precision { f64, f32, q31, q15 };

/// "double", "float", "q31", "q15".
const char* precision_name(Precision p);

struct Q31Format {
  using Data = std::int32_t;
  using Wide = std::int64_t;
  static constexpr int kBits = 32;
  static constexpr int kMuBits = 30;  // ONE = 2^30: sum w <= 2^31 and |sum w*D| < 2^62
  static constexpr Precision kPrecision = Precision::q31;
};
struct Q15Format {
  using Data = std::int16_t;
  using Wide = std::int32_t;
  static constexpr int kBits = 16;
  static constexpr int kMuBits = 15;  // ONE = 2^15: sum w <= 2^16 and |sum w*D| <= 2^16 * (2^15 - 1) < 2^31
  static constexpr Precision kPrecision = Precision::q15;
};

/// The single-precision compensator seen from double: d = (double)TSK_float((float)e, (float)e').
class FloatTsk {
 public:
  FloatTsk() = default;
  /// std::invalid_argument when two centres round to the same float.
  explicit FloatTsk(const TskCompensator<double>& ref);
  double operator()(double e, double de) const {
    return static_cast<double>(tsk_(static_cast<float>(e), static_cast<float>(de)));
  }
  /// Total firing strength at (e, e') as the variant computes it.
  double firing(double e, double de) const;
  const TskCompensator<float>& tsk() const { return tsk_; }

 private:
  TskCompensator<float> tsk_;
};

/// The Q-format compensator (F = Q31Format or Q15Format).
template <class F>
class FixedTsk {
 public:
  using Data = typename F::Data;
  using Wide = typename F::Wide;
  static constexpr Wide kOne = Wide(1) << F::kMuBits;
  static constexpr Data kMax = std::numeric_limits<Data>::max();
  static constexpr Data kMin = std::numeric_limits<Data>::min();

  FixedTsk() = default;
  /// Chooses the scalings from `ref`'s sets; std::invalid_argument when two centres of an input
  /// round to the same integer.
  explicit FixedTsk(const TskCompensator<double>& ref);

  /// d_q(e_q, e'_q): integer arithmetic only.
  Data eval(Data e, Data de) const;
  /// Total firing strength sum w (units of 2^-M).
  Wide firing_q(Data e, Data de) const;

  double operator()(double e, double de) const { return to_real(eval(to_q(e, frac_e_), to_q(de, frac_de_)), frac_d_); }
  double firing(double e, double de) const;

  /// saturate(floor(v * 2^frac + 0.5)), NaN -> 0.
  static Data to_q(double v, int frac);
  static double to_real(Data q, int frac);

  RuleBase rules() const { return rules_; }
  TNorm tnorm() const { return tnorm_; }
  int frac_e() const { return frac_e_; }
  int frac_de() const { return frac_de_; }
  int frac_d() const { return frac_d_; }
  const std::vector<Data>& centers_e() const { return ce_; }
  const std::vector<Data>& centers_de() const { return cde_; }
  const std::vector<Data>& outputs() const { return out_; }

 private:
  struct Act {
    int lo = 0, count = 1;
    Wide mu_lo = kOne, mu_hi = 0;
  };
  static Act activate_q(const std::vector<Data>& c, Data x);
  template <bool kFiringOnly>
  Wide combine(Data e, Data de) const;

  RuleBase rules_ = RuleBase::paired;
  TNorm tnorm_ = TNorm::product;
  int frac_e_ = 0, frac_de_ = 0, frac_d_ = 0;
  std::vector<Data> ce_, cde_, out_;
};

using Q31Tsk = FixedTsk<Q31Format>;
using Q15Tsk = FixedTsk<Q15Format>;
extern template class FixedTsk<Q31Format>;
extern template class FixedTsk<Q15Format>;

/// The compensator in one of the precisions; the simulator visits it once, outside its loop.
using CompensatorVariant = std::variant<TskCompensator<double>, FloatTsk, Q31Tsk, Q15Tsk>;

/// `ref` in precision `p` (std::invalid_argument as the constructors).
CompensatorVariant make_variant(const TskCompensator<double>& ref, Precision p);
Precision precision_of(const CompensatorVariant& v);

/// Total firing strength sum w_r of the double compensator (in tsk_combine's order).
double firing_strength(const TskCompensator<double>& c, double e, double de);

/// The threshold of the jump band (see the file comment): 2^-8 (q15), 2^-16 (q31), 2^-12 (float), 0 (double).
double jump_band_tau(Precision p);
/// The firing strength that decides the band and the tiers at (e, e'): with W_d, W_v the total
/// firing strengths of the double compensator and of the variant, min(W_d, W_v) where both
/// fire, the one that fires where only one does, +inf where neither does (both return 0).
double precision_strength(const TskCompensator<double>& ref, const CompensatorVariant& v, double e, double de);
/// True when (e, e') lies in the jump band of variant `v` of `ref`: precision_strength < tau.
bool in_jump_band(const TskCompensator<double>& ref, const CompensatorVariant& v, double e, double de);
/// The tiers of the stated error: the jump band's tau, then W >= 2^-6, 2^-4, 2^-2.
std::vector<double> precision_tiers(Precision p);

/// The sample points of the bound: per input, every centre and the points 1/2 .. 64 input steps
/// (LSB, or float ulp) either side, fractions 10^-3 .. 1 - 10^-3 of every segment and a uniform
/// grid over the outer centres +- 10 % of the span, all their combinations; then `n_random`
/// uniform points in that box and `n_random` / 2 within 16 steps of a centre line, from `seed`.
std::vector<std::pair<double, double>> precision_sample_points(const TskCompensator<double>& ref,
                                                               const CompensatorVariant& v, std::uint64_t seed,
                                                               std::size_t n_random, std::size_t* structured = nullptr);

/// The error where the firing strength is at least `min_strength` (precision_strength).
struct PrecisionTier {
  double min_strength = 0;
  double bound = 0;          ///< stated: 2 * max(measured, max(err*W) / min_strength) + one output step
  double measured = 0;       ///< largest |d_variant - d_double| seen there
  double worst_e = 0, worst_de = 0;  ///< where
  std::size_t points = 0;
};

/// The worst-case error of a variant against the double compensator, as the export states it.
/// Near a corner where few rules fire weakly, d is a ratio of two small weights and changes by a
/// whole D_r over a few input steps: the error there grows like step / (W * set width), so one
/// figure for all W >= tau would hide how good the variant is elsewhere; the tiers state it per W.
struct PrecisionBound {
  Precision precision = Precision::f64;
  double bound = 0;          ///< tiers[0].bound: everywhere outside the jump band
  double measured = 0;       ///< tiers[0].measured
  double worst_e = 0, worst_de = 0;  ///< tiers[0]'s
  std::vector<PrecisionTier> tiers;
  double output_step = 0;    ///< 2^-f_d (fixed) or ulp(max |D|) (float)
  double tau = 0;            ///< the jump band's threshold
  std::size_t points = 0;    ///< points evaluated
  std::size_t band_points = 0;  ///< of which in the jump band (not counted in `measured`)
  double band_area = 0;      ///< share of the uniform points (of the input box) in the band
  double band_max_abs = 0;   ///< largest |d_variant| in the band (<= max |D_r|)
  double max_abs_output = 0; ///< max |D_r| of the double compensator
};

/// Measures the error on precision_sample_points(ref, v, 1, 200000) (deterministic).
PrecisionBound measure_precision_bound(const TskCompensator<double>& ref, const CompensatorVariant& v);

}  // namespace ehs
