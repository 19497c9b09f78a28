// The compensator's float and Q-format variants (include/ehs/fuzzy/precision.hpp). The integer
// code here is the generated C's (src/report/export_c.cpp) line for line: change one, change both.
//
// Integer ranges (B-bit data, 2B-bit wide, ONE = 2^M):
//   q15: x - c_lo < width <= 2^16 - 1, so (x - c_lo)*2^15 + width/2 < 2^31; mu <= 2^15;
//        product mu_e*mu_de + 2^14 <= 2^30 + 2^14; sum w <= 2^16 (min; product ~2^15);
//        |D_q| <= 2^15 - 1, |num| + den/2 <= 2^16*(2^15 - 1) + 2^15 < 2^31.
//   q31: width < 2^32, (x - c_lo)*2^30 < 2^62; mu <= 2^30, product <= 2^60; sum w <= 2^31;
//        |num| <= 2^31*(2^31 - 1) < 2^62.
#include "ehs/fuzzy/precision.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace ehs {

const char* precision_name(Precision p) {
  switch (p) {
    case Precision::f64: return "double";
    case Precision::f32: return "float";
    case Precision::q31: return "q31";
    case Precision::q15: return "q15";
  }
  return "double";
}

namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <class T>
void check_distinct(const std::vector<T>& q, const std::vector<double>& c, const char* input, const char* prec,
                    const std::string& step) {
  for (std::size_t i = 1; i < q.size(); ++i)
    if (!(q[i] > q[i - 1]))
      throw std::invalid_argument(std::string("centres ") + std::to_string(i - 1) + " and " + std::to_string(i) +
                                  " of " + input + " (" + fmt(c[i - 1]) + ", " + fmt(c[i]) + ") round to the same " +
                                  prec + " value (step " + step +
                                  "; expected centres at least one step apart: use a wider format)");
}

/// The largest f with round(m * 2^f) <= max (m > 0), or `fallback` when m == 0.
int frac_for(double m, double max, int fallback) {
  if (!(m > 0.0)) return fallback;
  int ex = 0;
  (void)std::frexp(m, &ex);  // m = f * 2^ex, f in [0.5, 1)
  int f = static_cast<int>(std::floor(std::log2(max))) + 1 - ex;
  while (std::floor(std::ldexp(m, f) + 0.5) > max) --f;
  while (std::floor(std::ldexp(m, f + 1) + 0.5) <= max) ++f;
  return f;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// float

FloatTsk::FloatTsk(const TskCompensator<double>& ref) {
  auto to_f = [](const std::vector<double>& v) {
    std::vector<float> f(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) f[i] = static_cast<float>(v[i]);
    return f;
  };
  std::vector<float> ce = to_f(ref.centers_e()), cde = to_f(ref.centers_de());
  check_distinct(ce, ref.centers_e(), "e", "float", "2^-24 relative");
  check_distinct(cde, ref.centers_de(), "e'", "float", "2^-24 relative");
  tsk_ = TskCompensator<float>(ref.rules(), ref.tnorm(), std::move(ce), std::move(cde), to_f(ref.outputs()));
}

namespace {

/// sum w_r in tsk_combine's order, for any floating scalar.
template <class T>
T firing_of(const TskCompensator<T>& c, T e, T de) {
  const Activation<T> a = activate<T>(c.centers_e(), e), b = activate<T>(c.centers_de(), de);
  const bool paired = c.rules() == RuleBase::paired, product = c.tnorm() == TNorm::product;
  T den(0);
  for (int i = 0; i < a.count; ++i)
    for (int j = 0; j < b.count; ++j) {
      if (paired && a.lo + i != b.lo + j) continue;
      const T me = i == 0 ? a.mu_lo : a.mu_hi, md = j == 0 ? b.mu_lo : b.mu_hi;
      den = den + (product ? T(me * md) : (me <= md ? me : md));
    }
  return den;
}

}  // namespace

double FloatTsk::firing(double e, double de) const {
  return firing_of<float>(tsk_, static_cast<float>(e), static_cast<float>(de));
}

double firing_strength(const TskCompensator<double>& c, double e, double de) { return firing_of<double>(c, e, de); }

// ---------------------------------------------------------------------------------------------
// Q formats

template <class F>
FixedTsk<F>::FixedTsk(const TskCompensator<double>& ref) : rules_(ref.rules()), tnorm_(ref.tnorm()) {
  const double max = static_cast<double>(kMax);
  // Centres: both ends must be representable; the negative end has one more step, but one rule
  // for both keeps the statement simple (|c| * 2^f <= 2^(B-1) - 1).
  frac_e_ = frac_for(max_abs(ref.centers_e()), max, F::kBits - 1);
  frac_de_ = frac_for(max_abs(ref.centers_de()), max, F::kBits - 1);
  frac_d_ = frac_for(max_abs(ref.outputs()), max, F::kBits - 1);
  auto q = [](const std::vector<double>& v, int f) {
    std::vector<Data> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = to_q(v[i], f);
    return out;
  };
  ce_ = q(ref.centers_e(), frac_e_);
  cde_ = q(ref.centers_de(), frac_de_);
  out_ = q(ref.outputs(), frac_d_);
  const char* name = precision_name(F::kPrecision);
  check_distinct(ce_, ref.centers_e(), "e", name, "2^" + std::to_string(-frac_e_) + " m");
  check_distinct(cde_, ref.centers_de(), "e'", name, "2^" + std::to_string(-frac_de_) + " m/s");
}

template <class F>
typename FixedTsk<F>::Data FixedTsk<F>::to_q(double v, int frac) {
  const double s = std::ldexp(v, frac);
  if (!(s == s)) return 0;
  if (s >= static_cast<double>(kMax)) return kMax;
  if (s <= static_cast<double>(kMin)) return kMin;
  return static_cast<Data>(std::floor(s + 0.5));
}

template <class F>
double FixedTsk<F>::to_real(Data q, int frac) {
  return std::ldexp(static_cast<double>(q), -frac);
}

template <class F>
typename FixedTsk<F>::Act FixedTsk<F>::activate_q(const std::vector<Data>& c, Data x) {
  Act a;
  const int n = static_cast<int>(c.size());
  if (n == 1 || !(x > c[0])) return a;  // left shoulder
  if (x >= c[n - 1]) {
    a.lo = n - 1;
    return a;  // right shoulder
  }
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {  // c[lo] <= x < c[hi]
    const int mid = lo + (hi - lo) / 2;
    if (x < c[mid])
      hi = mid;
    else
      lo = mid;
  }
  const Wide width = static_cast<Wide>(c[hi]) - static_cast<Wide>(c[hi - 1]);
  const Wide off = static_cast<Wide>(x) - static_cast<Wide>(c[hi - 1]);
  a.lo = hi - 1;
  a.mu_hi = static_cast<Wide>((off * kOne + width / 2) / width);
  a.mu_lo = kOne - a.mu_hi;
  a.count = a.mu_hi > 0 ? 2 : 1;
  return a;
}

template <class F>
template <bool kFiringOnly>
typename FixedTsk<F>::Wide FixedTsk<F>::combine(Data e, Data de) const {
  const Act a = activate_q(ce_, e), b = activate_q(cde_, de);
  const bool paired = rules_ == RuleBase::paired, product = tnorm_ == TNorm::product;
  const int nde = static_cast<int>(cde_.size());
  Wide num = 0, den = 0;
  for (int i = 0; i < a.count; ++i) {
    const int ie = a.lo + i;
    const Wide me = i == 0 ? a.mu_lo : a.mu_hi;
    for (int j = 0; j < b.count; ++j) {
      const int jd = b.lo + j;
      const Wide md = j == 0 ? b.mu_lo : b.mu_hi;
      if (paired && ie != jd) continue;
      const Wide w = product ? static_cast<Wide>((me * md + kOne / 2) >> F::kMuBits) : (me <= md ? me : md);
      num += w * static_cast<Wide>(paired ? out_[ie] : out_[ie * nde + jd]);
      den += w;
    }
  }
  if (kFiringOnly) return den;
  if (!(den > 0)) return 0;
  const Wide q = num >= 0 ? static_cast<Wide>((num + den / 2) / den) : static_cast<Wide>(-((-num + den / 2) / den));
  return q > kMax ? Wide(kMax) : (q < -Wide(kMax) ? -Wide(kMax) : q);
}

template <class F>
typename FixedTsk<F>::Data FixedTsk<F>::eval(Data e, Data de) const {
  return static_cast<Data>(combine<false>(e, de));
}

template <class F>
typename FixedTsk<F>::Wide FixedTsk<F>::firing_q(Data e, Data de) const {
  return combine<true>(e, de);
}

template <class F>
double FixedTsk<F>::firing(double e, double de) const {
  return std::ldexp(static_cast<double>(firing_q(to_q(e, frac_e_), to_q(de, frac_de_))), -F::kMuBits);
}

template class FixedTsk<Q31Format>;
template class FixedTsk<Q15Format>;

// ---------------------------------------------------------------------------------------------
// variants, band, bound

CompensatorVariant make_variant(const TskCompensator<double>& ref, Precision p) {
  switch (p) {
    case Precision::f32: return FloatTsk(ref);
    case Precision::q31: return Q31Tsk(ref);
    case Precision::q15: return Q15Tsk(ref);
    case Precision::f64: break;
  }
  return ref;
}

Precision precision_of(const CompensatorVariant& v) {
  constexpr Precision kOf[] = {Precision::f64, Precision::f32, Precision::q31, Precision::q15};
  return kOf[v.index()];
}

double jump_band_tau(Precision p) {
  switch (p) {
    case Precision::f32: return std::ldexp(1.0, -12);
    case Precision::q31: return std::ldexp(1.0, -16);
    case Precision::q15: return std::ldexp(1.0, -8);
    case Precision::f64: break;
  }
  return 0.0;
}

namespace {

double variant_firing(const CompensatorVariant& v, double e, double de) {
  return std::visit(
      [&](const auto& c) -> double {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, TskCompensator<double>>) return firing_strength(c, e, de);
        else return c.firing(e, de);
      },
      v);
}

double eval_variant(const CompensatorVariant& v, double e, double de) {
  return std::visit([&](const auto& c) { return c(e, de); }, v);
}

/// The input step of variant `v` near x (e: axis 0, e': axis 1).
double input_step(const CompensatorVariant& v, int axis, double x) {
  if (const auto* q = std::get_if<Q31Tsk>(&v)) return std::ldexp(1.0, -(axis == 0 ? q->frac_e() : q->frac_de()));
  if (const auto* q = std::get_if<Q15Tsk>(&v)) return std::ldexp(1.0, -(axis == 0 ? q->frac_e() : q->frac_de()));
  const double m = std::max(std::fabs(x), 1e-30);
  return std::get_if<FloatTsk>(&v) ? m * std::ldexp(1.0, -23) : m * std::ldexp(1.0, -52);
}

double output_step(const CompensatorVariant& v, double max_d) {
  if (const auto* q = std::get_if<Q31Tsk>(&v)) return std::ldexp(1.0, -q->frac_d());
  if (const auto* q = std::get_if<Q15Tsk>(&v)) return std::ldexp(1.0, -q->frac_d());
  return std::max(max_d, 1e-300) * std::ldexp(1.0, std::get_if<FloatTsk>(&v) ? -23 : -52);
}

std::vector<double> axis_points(const std::vector<double>& c, const CompensatorVariant& v, int axis) {
  std::vector<double> x;
  const double span = c.back() - c.front();
  const double lo = c.front() - 0.1 * span, hi = c.back() + 0.1 * span;
  for (int i = 0; i <= 64; ++i) x.push_back(lo + (hi - lo) * i / 64.0);
  for (double ci : c) {
    const double s = input_step(v, axis, ci);
    for (double k : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 8.0, 16.0, 64.0}) {
      x.push_back(ci + k * s);
      if (k > 0) x.push_back(ci - k * s);
    }
  }
  for (std::size_t i = 1; i < c.size(); ++i)
    for (double f : {1e-3, 1e-2, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 1 - 1e-3})
      x.push_back(c[i - 1] + f * (c[i] - c[i - 1]));
  return x;
}

}  // namespace

double precision_strength(const TskCompensator<double>& ref, const CompensatorVariant& v, double e, double de) {
  const double wd = firing_strength(ref, e, de), wv = variant_firing(v, e, de);
  if (wd > 0.0 && wv > 0.0) return std::min(wd, wv);
  if (wd > 0.0) return wd;
  if (wv > 0.0) return wv;
  return std::numeric_limits<double>::infinity();
}

bool in_jump_band(const TskCompensator<double>& ref, const CompensatorVariant& v, double e, double de) {
  return precision_strength(ref, v, e, de) < jump_band_tau(precision_of(v));
}

std::vector<double> precision_tiers(Precision p) {
  return {jump_band_tau(p), std::ldexp(1.0, -6), std::ldexp(1.0, -4), std::ldexp(1.0, -2)};
}

std::vector<std::pair<double, double>> precision_sample_points(const TskCompensator<double>& ref,
                                                               const CompensatorVariant& v, std::uint64_t seed,
                                                               std::size_t n_random, std::size_t* structured) {
  const std::vector<double>& ce = ref.centers_e();
  const std::vector<double>& cde = ref.centers_de();
  std::vector<std::pair<double, double>> p;
  const std::vector<double> xe = axis_points(ce, v, 0), xd = axis_points(cde, v, 1);
  p.reserve(xe.size() * xd.size() + n_random + n_random / 2);
  for (double e : xe)
    for (double de : xd) p.emplace_back(e, de);
  if (structured) *structured = p.size();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double se = ce.back() - ce.front(), sd = cde.back() - cde.front();
  auto ue = [&] { return ce.front() - 0.1 * se + 1.2 * se * u(rng); };
  auto ud = [&] { return cde.front() - 0.1 * sd + 1.2 * sd * u(rng); };
  for (std::size_t i = 0; i < n_random; ++i) p.emplace_back(ue(), ud());
  for (std::size_t i = 0; i < n_random / 2; ++i) {
    // Next to a centre line of one input (where the narrow sets make the slopes steepest).
    const bool on_e = (i & 1) == 0;
    const auto& c = on_e ? ce : cde;
    const double ci = c[static_cast<std::size_t>(u(rng) * static_cast<double>(c.size())) % c.size()];
    const double x = ci + (2.0 * u(rng) - 1.0) * 16.0 * input_step(v, on_e ? 0 : 1, ci);
    p.emplace_back(on_e ? x : ue(), on_e ? ud() : x);
  }
  return p;
}

PrecisionBound measure_precision_bound(const TskCompensator<double>& ref, const CompensatorVariant& v) {
  PrecisionBound b;
  b.precision = precision_of(v);
  b.tau = jump_band_tau(b.precision);
  b.max_abs_output = max_abs(ref.outputs());
  b.output_step = output_step(v, b.max_abs_output);
  for (double w : precision_tiers(b.precision)) b.tiers.push_back({w});
  std::vector<double> slope(b.tiers.size(), 0.0), wmin(b.tiers.size(), 1.0);
  constexpr std::size_t kUniform = 200000;
  std::size_t structured = 0, band_uniform = 0;
  const auto pts = precision_sample_points(ref, v, 1, kUniform, &structured);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto [e, de] = pts[i];
    ++b.points;
    const double dv = eval_variant(v, e, de);
    const double s = precision_strength(ref, v, e, de);
    if (s < b.tau) {
      ++b.band_points;
      if (i >= structured && i < structured + kUniform) ++band_uniform;
      b.band_max_abs = std::max(b.band_max_abs, std::fabs(dv));
      continue;
    }
    const double err = std::fabs(dv - ref(e, de));
    for (std::size_t ti = 0; ti < b.tiers.size(); ++ti) {
      PrecisionTier& t = b.tiers[ti];
      if (!(s >= t.min_strength)) continue;
      // Next to the corners the error scales like 1/W: track err*W and the smallest W seen, to
      // extrapolate to the tier's edge (W = its threshold) where the sample has no point.
      const double sw = std::min(s, 1.0);
      slope[ti] = std::max(slope[ti], err * sw);
      wmin[ti] = std::min(wmin[ti], sw);
      ++t.points;
      if (err > t.measured) {
        t.measured = err;
        t.worst_e = e;
        t.worst_de = de;
      }
    }
  }
  b.band_area = static_cast<double>(band_uniform) / static_cast<double>(kUniform);
  for (std::size_t ti = 0; ti < b.tiers.size(); ++ti) {
    PrecisionTier& t = b.tiers[ti];
    // The 1/W extrapolation from the smallest W seen down to the threshold, when the sample
    // reached near it (wmin < 2 * threshold; grid rules have W ~ 1 and keep the measured error).
    const double edge = wmin[ti] < 2.0 * t.min_strength ? slope[ti] / t.min_strength : 0.0;
    t.bound = 2.0 * std::max(t.measured, edge) + b.output_step;
  }
  b.bound = b.tiers[0].bound;
  b.measured = b.tiers[0].measured;
  b.worst_e = b.tiers[0].worst_e;
  b.worst_de = b.tiers[0].worst_de;
  return b;
}

}  // namespace ehs
