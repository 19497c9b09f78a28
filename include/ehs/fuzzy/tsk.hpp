#pragma once
/// \file
/// Zero-order TSK fuzzy compensator with triangular membership functions (docs/MODEL.md §4).
///
/// Each input has N sorted centres c_1 < ... < c_N. MF j peaks at c_j and falls linearly to 0
/// at c_{j-1} and c_{j+1}; the first and last are shoulders (1 beyond c_1 and c_N). The MFs form
/// a strong partition, so at most two neighbouring MFs are non-zero at any input: they are found
/// by binary search (cost O(log N)) instead of scanning all N sets.
///
///     d(e, e') = sum_r w_r*D_r / sum_r w_r,   d = 0 where every w_r = 0
///
/// Rule bases: `paired` (rule r: "if e is E_r and e' is dE_r then d = D_r", the study's form)
/// and `grid` (every combination (i, j) with its own output D[i][j]). Firing strength: product
/// (default) or min of the two memberships.

#include <algorithm>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "ehs/core/lane_vector.hpp"
#include "ehs/core/scalar.hpp"

namespace ehs {

enum class RuleBase { paired, grid };
enum class TNorm { product, min };

/// The (at most) two active MFs of one input: indices lo, lo+1 with memberships mu_lo, mu_hi.
/// At a shoulder or exactly on a centre only `lo` is active (count == 1).
template <class T>
struct Activation {
  int lo = 0;
  int count = 1;
  T mu_lo = T(1.0);
  T mu_hi = T(0.0);
};

/// Locates x among sorted centres and returns the active memberships.
template <class T>
Activation<T> activate(std::span<const T> c, const T& x) {
  Activation<T> a;
  const int n = static_cast<int>(c.size());
  const double xv = value_of(x);
  if (n == 1 || !(xv > value_of(c[0]))) return a;  // left shoulder, a single set, or NaN
  if (xv >= value_of(c[n - 1])) {
    a.lo = n - 1;
    return a;  // right shoulder
  }
  // First centre strictly greater than x; c[0] <= x < c[n-1] so 1 <= hi <= n-1.
  const auto it = std::upper_bound(c.begin(), c.end(), xv,
                                   [](double v, const T& ci) { return v < value_of(ci); });
  const int hi = static_cast<int>(it - c.begin());
  a.lo = hi - 1;
  const T width = c[hi] - c[hi - 1];
  a.mu_hi = (x - c[hi - 1]) / width;
  a.mu_lo = (c[hi] - x) / width;
  a.count = (value_of(a.mu_hi) > 0.0) ? 2 : 1;
  return a;
}

/// Membership of MF j at x (reference form, O(1) given j; used by tests and exports).
template <class T>
T membership(std::span<const T> c, int j, const T& x) {
  const int n = static_cast<int>(c.size());
  const double xv = value_of(x);
  if (j == 0 && xv <= value_of(c[0])) return T(1.0);
  if (j == n - 1 && xv >= value_of(c[n - 1])) return T(1.0);
  if (j > 0 && xv > value_of(c[j - 1]) && xv <= value_of(c[j])) return (x - c[j - 1]) / (c[j] - c[j - 1]);
  if (j < n - 1 && xv >= value_of(c[j]) && xv < value_of(c[j + 1])) return (c[j + 1] - x) / (c[j + 1] - c[j]);
  return T(0.0);
}

/// The active sets of one input in the form the rule combination reads: index `lo`, whether
/// lo + 1 is active too (`two`), the two memberships. The scalar compensator gets it from
/// activate() (binary search); the lane kernel from a scan of all centres (src/sim/lane_kernel.inc).
template <class T>
struct ActiveSets {
  index_t<T> lo{};
  mask_t<T> two{};
  T mu_lo{1.0}, mu_hi{0.0};
};

template <class T>
ActiveSets<T> active_sets(const Activation<T>& a) {
  return {a.lo, a.count == 2, a.mu_lo, a.mu_hi};
}

/// d(e, e') from the active sets of both inputs: the (at most) four rules (lo_e + i, lo_d + j),
/// i, j in {0, 1}, in that order (i outer), each term added where the rule fires. `paired`
/// fires only (i, j) with equal indices; `product` picks the t-norm. `D(i, j, fire)` is rule
/// (lo_e + i, lo_d + j)'s output where `fire` (any finite value elsewhere).
template <class T, class Out>
EHS_INLINE T tsk_combine(const ActiveSets<T>& ae, const ActiveSets<T>& ad, const mask_t<T>& paired,
                         const mask_t<T>& product, Out&& D) {
  using I = index_t<T>;
  const mask_t<T> grid = lnot(paired);
  const mask_t<T> f00 = grid | (ae.lo == ad.lo);
  const mask_t<T> f01 = ad.two & (grid | (ae.lo == ad.lo + I(1)));
  const mask_t<T> f10 = ae.two & (grid | (ae.lo + I(1) == ad.lo));
  const mask_t<T> f11 = ae.two & ad.two & (grid | (ae.lo == ad.lo));
  T num(0.0), den(0.0);
  auto add = [&](const mask_t<T>& fire, const T& me, const T& md, int i, int j) EHS_LAMBDA {
    const T w = select(product, T(me * md), select(me <= md, me, md));
    num = choose(fire, [&]() EHS_LAMBDA { return T(num + w * D(i, j, fire)); }, [&]() EHS_LAMBDA { return num; });
    den = choose(fire, [&]() EHS_LAMBDA { return T(den + w); }, [&]() EHS_LAMBDA { return den; });
  };
  add(f00, ae.mu_lo, ad.mu_lo, 0, 0);
  add(f01, ae.mu_lo, ad.mu_hi, 0, 1);
  add(f10, ae.mu_hi, ad.mu_lo, 1, 0);
  add(f11, ae.mu_hi, ad.mu_hi, 1, 1);
  return select(den > 0.0, T(num / den), T(0.0));
}

/// A compensator instance. Holds its own copies of centres and outputs (sized at set-up;
/// evaluation allocates nothing). `outputs` has N entries for `paired`, N_e*N_de (row-major,
/// row i over the MFs of e) for `grid`.
template <class T>
class TskCompensator {
 public:
  TskCompensator() = default;
  TskCompensator(RuleBase rules, TNorm tnorm, std::vector<T> centers_e, std::vector<T> centers_de,
                 std::vector<T> outputs)
      : rules_(rules), tnorm_(tnorm), ce_(std::move(centers_e)), cde_(std::move(centers_de)),
        out_(std::move(outputs)) {}

  T operator()(const T& e, const T& de) const {
    const ActiveSets<T> ae = active_sets(activate<T>(ce_, e));
    const ActiveSets<T> ad = active_sets(activate<T>(cde_, de));
    const bool paired = rules_ == RuleBase::paired;
    const int nde = static_cast<int>(cde_.size());
    return tsk_combine(ae, ad, paired, tnorm_ == TNorm::product, [&](int i, int j, bool) EHS_LAMBDA -> const T& {
      return paired ? out_[ae.lo + i] : out_[(ae.lo + i) * nde + ad.lo + j];
    });
  }

  RuleBase rules() const { return rules_; }
  TNorm tnorm() const { return tnorm_; }
  const std::vector<T>& centers_e() const { return ce_; }
  const std::vector<T>& centers_de() const { return cde_; }
  const std::vector<T>& outputs() const { return out_; }

 private:
  RuleBase rules_ = RuleBase::paired;
  TNorm tnorm_ = TNorm::product;
  std::vector<T> ce_, cde_, out_;
};

/// Expands a 1-D output vector of N values into the classic diagonal grid table
/// D[i][j] = D[clamp(i + j - (N-1)/2, 0, N-1)] (docs/MODEL.md §4), row-major N x N.
template <class T>
std::vector<T> diagonal_table(std::span<const T> d) {
  const int n = static_cast<int>(d.size());
  std::vector<T> table(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) table[i * n + j] = d[std::clamp(i + j - (n - 1) / 2, 0, n - 1)];
  return table;
}

}  // namespace ehs
