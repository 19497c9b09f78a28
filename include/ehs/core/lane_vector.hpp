#pragma once
/// \file
/// The scalar types the one closed-loop body (plant, controller, compensator, metrics) is
/// written for, and the few operations it needs beyond arithmetic:
///
///   scalar       double, ceres::Jet           Lanes<W, Isa>: W doubles side by side
///   mask         bool                         LaneInt<W, Isa> (all bits set = true)
///   select(m,a,b) m ? a : b                   per lane: a where m, else b
///   lnot(m)      !m                           ~m
///   any_of(m)    m                            some lane true
///
/// The body never branches on a value: it computes both sides and selects, so one lane takes
/// exactly the value its scalar branch would have produced (the side not taken is discarded
/// whatever it holds; IEEE operations do not trap). Arithmetic on Lanes is GCC vector
/// arithmetic, element-wise and correctly rounded like the scalar operation, and the project
/// builds with -ffp-contract=off (no fused multiply-add anywhere), so lane l of a Lanes result is
/// bit for bit the double the same expression gives. `Isa` is a tag type from the instruction-set
/// region of src/sim/lane_kernel.cpp that instantiates the body (it supplies a correctly
/// rounded vector square root and a lane test); distinct tags keep each region's inline
/// instantiations distinct symbols.

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "ehs/core/scalar.hpp"

/// Every function of the closed-loop body is forced inline: a Lanes instantiation is then
/// compiled with the instruction set of the region that calls it (GCC/clang inline a function
/// into a caller whose target is a superset of its own), and the double/Jet loops keep the
/// RK4 stages in registers (docs/performance.md).
#define EHS_INLINE [[gnu::always_inline]] inline

namespace ehs {

template <int W, class Isa>
struct LaneInt;

/// GCC vector types of W lanes (vector_size cannot depend on a template parameter).
template <int W>
struct VectorOf;
#define EHS_VECTOR_OF(w)                                                    \
  template <>                                                              \
  struct VectorOf<w> {                                                     \
    typedef double Double __attribute__((vector_size(8 * w)));             \
    typedef std::int64_t Int __attribute__((vector_size(8 * w)));          \
  };
EHS_VECTOR_OF(2)
EHS_VECTOR_OF(4)
EHS_VECTOR_OF(8)
#undef EHS_VECTOR_OF

/// W doubles, one per lane.
template <int W, class Isa>
struct Lanes {
  using V = typename VectorOf<W>::Double;
  static constexpr int width = W;
  V v;

  Lanes() = default;
  EHS_INLINE Lanes(double x) : v(V{} + x) {}  // NOLINT: a double broadcasts, as in scalar code
  EHS_INLINE explicit Lanes(V x) : v(x) {}
  EHS_INLINE double operator[](int l) const { return v[l]; }
  EHS_INLINE void set(int l, double x) { v[l] = x; }
  EHS_INLINE Lanes& operator+=(const Lanes& b) { v += b.v; return *this; }
};

/// W 64-bit integers: lane masks (all bits set = true, 0 = false) and table indices.
template <int W, class Isa>
struct LaneInt {
  using V = typename VectorOf<W>::Int;
  static constexpr int width = W;
  V v;

  LaneInt() = default;
  EHS_INLINE LaneInt(std::int64_t x) : v(V{} + x) {}  // NOLINT
  EHS_INLINE explicit LaneInt(V x) : v(x) {}
  EHS_INLINE std::int64_t operator[](int l) const { return v[l]; }
  EHS_INLINE void set(int l, std::int64_t x) { v[l] = x; }
};

template <class T>
struct is_lanes : std::false_type {};
template <int W, class I>
struct is_lanes<Lanes<W, I>> : std::true_type {};
template <class T>
inline constexpr bool is_lanes_v = is_lanes<T>::value;

/// The mask and index types of a scalar: bool and int, or LaneInt for Lanes.
template <class T>
struct LaneTraits {
  using Mask = bool;
  using Index = int;
  using Value = double;  ///< what a plain double of the model (a reference, a pressure) is
};
template <int W, class I>
struct LaneTraits<Lanes<W, I>> {
  using Mask = LaneInt<W, I>;
  using Index = LaneInt<W, I>;
  using Value = Lanes<W, I>;
};
template <class T>
using mask_t = typename LaneTraits<T>::Mask;
template <class T>
using index_t = typename LaneTraits<T>::Index;
template <class T>
using value_t = typename LaneTraits<T>::Value;

// --- scalars (double, Jet): masks are bool ---

template <class T>
EHS_INLINE T select(bool m, const T& a, const T& b) {
  return m ? a : b;
}
EHS_INLINE bool lnot(bool m) { return !m; }
EHS_INLINE bool any_of(bool m) { return m; }

/// sgn() of the value: 1, -1 or 0 (zero and NaN), a double for double and Jet.
template <class T>
EHS_INLINE double sign_of(const T& x) {
  return sgn(x);
}

// --- Lanes ---

#define EHS_LANES_BINARY(op)                                                                           \
  template <int W, class I>                                                                            \
  EHS_INLINE Lanes<W, I> operator op(const Lanes<W, I>& a, const Lanes<W, I>& b) {                     \
    return Lanes<W, I>(a.v op b.v);                                                                    \
  }                                                                                                    \
  template <int W, class I>                                                                            \
  EHS_INLINE Lanes<W, I> operator op(const Lanes<W, I>& a, double b) {                                 \
    return Lanes<W, I>(a.v op b);                                                                      \
  }                                                                                                    \
  template <int W, class I>                                                                            \
  EHS_INLINE Lanes<W, I> operator op(double a, const Lanes<W, I>& b) {                                 \
    return Lanes<W, I>(a op b.v);                                                                      \
  }
EHS_LANES_BINARY(+)
EHS_LANES_BINARY(-)
EHS_LANES_BINARY(*)
EHS_LANES_BINARY(/)
#undef EHS_LANES_BINARY

template <int W, class I>
EHS_INLINE Lanes<W, I> operator-(const Lanes<W, I>& a) {
  return Lanes<W, I>(-a.v);
}

#define EHS_LANES_COMPARE(op)                                                                          \
  template <int W, class I>                                                                            \
  EHS_INLINE LaneInt<W, I> operator op(const Lanes<W, I>& a, const Lanes<W, I>& b) {                   \
    return LaneInt<W, I>(a.v op b.v);                                                                  \
  }                                                                                                    \
  template <int W, class I>                                                                            \
  EHS_INLINE LaneInt<W, I> operator op(const Lanes<W, I>& a, double b) {                               \
    return LaneInt<W, I>(a.v op b);                                                                    \
  }                                                                                                    \
  template <int W, class I>                                                                            \
  EHS_INLINE LaneInt<W, I> operator op(double a, const Lanes<W, I>& b) {                               \
    return LaneInt<W, I>(a op b.v);                                                                    \
  }
EHS_LANES_COMPARE(<)
EHS_LANES_COMPARE(<=)
EHS_LANES_COMPARE(>)
EHS_LANES_COMPARE(>=)
#undef EHS_LANES_COMPARE

// Integer lanes: mask logic and index arithmetic.
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator&(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v & b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator|(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v | b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator+(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v + b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator-(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v - b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator*(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v * b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> operator==(const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(a.v == b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> lnot(const LaneInt<W, I>& m) {
  return LaneInt<W, I>(~m.v);
}
template <int W, class I>
EHS_INLINE bool any_of(const LaneInt<W, I>& m) {
  return I::any(m.v);
}

template <int W, class I>
EHS_INLINE Lanes<W, I> select(const LaneInt<W, I>& m, const Lanes<W, I>& a, const Lanes<W, I>& b) {
  return Lanes<W, I>(m.v ? a.v : b.v);
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> select(const LaneInt<W, I>& m, const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return LaneInt<W, I>(m.v ? a.v : b.v);
}

/// Correctly rounded square root of every lane (the instruction set's; never of a negative
/// number in the body).
template <int W, class I>
EHS_INLINE Lanes<W, I> sqrt(const Lanes<W, I>& x) {
  return Lanes<W, I>(I::sqrt(x.v));
}
/// |x|: clears the sign bit (NaN stays NaN, as std::fabs).
template <int W, class I>
EHS_INLINE Lanes<W, I> fabs(const Lanes<W, I>& x) {
  using M = typename LaneInt<W, I>::V;
  using V = typename Lanes<W, I>::V;
  return Lanes<W, I>((V)((M)x.v & 0x7fffffffffffffffLL));
}
/// std::tanh lane by lane (only the Coulomb-friction term uses it).
template <int W, class I>
EHS_INLINE Lanes<W, I> tanh(const Lanes<W, I>& x) {
  Lanes<W, I> r;
  for (int l = 0; l < W; ++l) r.v[l] = std::tanh(x.v[l]);
  return r;
}
/// sgn() lane by lane: 1, -1 or 0 (zero and NaN).
template <int W, class I>
EHS_INLINE Lanes<W, I> sign_of(const Lanes<W, I>& x) {
  return select(x > 0.0, Lanes<W, I>(1.0), select(x < 0.0, Lanes<W, I>(-1.0), Lanes<W, I>(0.0)));
}

/// |value|: the value part's magnitude for double and Jet (a comparison needs no derivative),
/// fabs of every lane for Lanes.
template <class T>
EHS_INLINE auto value_abs(const T& x) {
  if constexpr (is_lanes_v<T>)
    return fabs(x);
  else
    return std::fabs(value_of(x));
}

}  // namespace ehs
