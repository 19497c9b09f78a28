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
/// The same for a lambda of the body: `[&](int g) EHS_LAMBDA { ... }`.
#define EHS_LAMBDA __attribute__((always_inline))

namespace ehs {

/// GCC vector types of W elements E (vector_size cannot depend on a template parameter).
template <class E, int W>
struct VectorOf;
#define EHS_VECTOR_OF(E, w)                                       \
  template <>                                                    \
  struct VectorOf<E, w> {                                        \
    typedef E type __attribute__((vector_size(sizeof(E) * w)));  \
  };
EHS_VECTOR_OF(double, 2)
EHS_VECTOR_OF(double, 4)
EHS_VECTOR_OF(double, 8)
EHS_VECTOR_OF(std::int64_t, 2)
EHS_VECTOR_OF(std::int64_t, 4)
EHS_VECTOR_OF(std::int64_t, 8)
#undef EHS_VECTOR_OF

/// W values E, one per lane, held as W / Isa::kWidth registers of the instruction set (a vector
/// wider than the registers would be lowered lane by lane for selects). Two element types:
/// Lanes (doubles) and LaneInt (64-bit lane masks, all bits set = true, and table indices).
template <class E, int W, class Isa>
struct LaneArray {
  static constexpr int width = W;
  static constexpr int kPer = Isa::kWidth;  ///< lanes per register
  static constexpr int kRegs = W / kPer;
  using V = typename VectorOf<E, kPer>::type;
  V r[kRegs];

  LaneArray() = default;
  EHS_INLINE LaneArray(E x) {  // NOLINT: a value broadcasts, as in scalar code
#pragma GCC unroll 8
    for (int g = 0; g < kRegs; ++g) r[g] = V{} + x;
  }
  // Copies register by register: a plain struct copy is done in 16-byte pieces (GCC's
  // move-by-pieces), which the next full-register load cannot forward from (a stall per copy).
  EHS_INLINE LaneArray(const LaneArray& o) {
#pragma GCC unroll 8
    for (int g = 0; g < kRegs; ++g) r[g] = o.r[g];
  }
  EHS_INLINE LaneArray& operator=(const LaneArray& o) {
#pragma GCC unroll 8
    for (int g = 0; g < kRegs; ++g) r[g] = o.r[g];
    return *this;
  }
  EHS_INLINE E operator[](int l) const { return r[l / kPer][l % kPer]; }
  EHS_INLINE void set(int l, E x) { r[l / kPer][l % kPer] = x; }
};
template <int W, class Isa>
using Lanes = LaneArray<double, W, Isa>;
template <int W, class Isa>
using LaneInt = LaneArray<std::int64_t, W, Isa>;

template <class T>
struct is_lanes : std::false_type {};
template <int W, class I>
struct is_lanes<LaneArray<double, W, I>> : std::true_type {};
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
struct LaneTraits<LaneArray<double, W, I>> {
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

/// Lazily evaluated select: for one controller only the side taken is computed (`m ? a() :
/// b()`), for lanes both, then selected per lane.
template <class M, class A, class B>
EHS_INLINE auto choose(const M& m, A&& a, B&& b) {
  if constexpr (std::is_same_v<M, bool>) {
    return m ? a() : b();
  } else {
    return select(m, a(), b());
  }
}

/// sgn() of the value: 1, -1 or 0 (zero and NaN), a double for double and Jet.
template <class T>
EHS_INLINE double sign_of(const T& x) {
  return sgn(x);
}

// --- Lanes: every operation register by register ---

/// out.r[g] = f(g) for every register g.
template <class Out, class F>
EHS_INLINE Out per_register(F&& f) {
  Out o;
#pragma GCC unroll 8
  for (int g = 0; g < Out::kRegs; ++g) o.r[g] = f(g);
  return o;
}

#define EHS_LANES_BINARY(op, Ret, A, B, ea, eb)                                   \
  template <int W, class I>                                                      \
  EHS_INLINE Ret<W, I> operator op(const A& a, const B& b) {                     \
    return per_register<Ret<W, I>>([&](int g) EHS_LAMBDA { return ea op eb; });             \
  }
#define EHS_LANES_ARITH(op)                                                                  \
  EHS_LANES_BINARY(op, Lanes, Lanes<W EHS_COMMA I>, Lanes<W EHS_COMMA I>, a.r[g], b.r[g])   \
  EHS_LANES_BINARY(op, Lanes, Lanes<W EHS_COMMA I>, double, a.r[g], b)                      \
  EHS_LANES_BINARY(op, Lanes, double, Lanes<W EHS_COMMA I>, a, b.r[g])
#define EHS_LANES_COMPARE(op)                                                                \
  EHS_LANES_BINARY(op, LaneInt, Lanes<W EHS_COMMA I>, Lanes<W EHS_COMMA I>, a.r[g], b.r[g]) \
  EHS_LANES_BINARY(op, LaneInt, Lanes<W EHS_COMMA I>, double, a.r[g], b)                    \
  EHS_LANES_BINARY(op, LaneInt, double, Lanes<W EHS_COMMA I>, a, b.r[g])
#define EHS_LANES_INT(op) \
  EHS_LANES_BINARY(op, LaneInt, LaneInt<W EHS_COMMA I>, LaneInt<W EHS_COMMA I>, a.r[g], b.r[g])
#define EHS_COMMA ,
EHS_LANES_ARITH(+)
EHS_LANES_ARITH(-)
EHS_LANES_ARITH(*)
EHS_LANES_ARITH(/)
EHS_LANES_COMPARE(<)
EHS_LANES_COMPARE(<=)
EHS_LANES_COMPARE(>)
EHS_LANES_COMPARE(>=)
EHS_LANES_INT(&)
EHS_LANES_INT(|)
EHS_LANES_INT(+)
EHS_LANES_INT(-)
EHS_LANES_INT(*)
EHS_LANES_INT(==)
#undef EHS_COMMA
#undef EHS_LANES_INT
#undef EHS_LANES_COMPARE
#undef EHS_LANES_ARITH
#undef EHS_LANES_BINARY

template <int W, class I>
EHS_INLINE Lanes<W, I> operator-(const Lanes<W, I>& a) {
  return per_register<Lanes<W, I>>([&](int g) EHS_LAMBDA { return -a.r[g]; });
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> lnot(const LaneInt<W, I>& m) {
  return per_register<LaneInt<W, I>>([&](int g) EHS_LAMBDA { return ~m.r[g]; });
}
template <int W, class I>
EHS_INLINE bool any_of(const LaneInt<W, I>& m) {
  typename LaneInt<W, I>::V a{};
#pragma GCC unroll 8
  for (int g = 0; g < LaneInt<W, I>::kRegs; ++g) a |= m.r[g];
  return I::any(a);
}

template <int W, class I>
EHS_INLINE Lanes<W, I> select(const LaneInt<W, I>& m, const Lanes<W, I>& a, const Lanes<W, I>& b) {
  return per_register<Lanes<W, I>>([&](int g) EHS_LAMBDA { return m.r[g] ? a.r[g] : b.r[g]; });
}
template <int W, class I>
EHS_INLINE LaneInt<W, I> select(const LaneInt<W, I>& m, const LaneInt<W, I>& a, const LaneInt<W, I>& b) {
  return per_register<LaneInt<W, I>>([&](int g) EHS_LAMBDA { return m.r[g] ? a.r[g] : b.r[g]; });
}

/// Correctly rounded square root of every lane (the instruction set's; never of a negative
/// number in the body).
template <int W, class I>
EHS_INLINE Lanes<W, I> sqrt(const Lanes<W, I>& x) {
  return per_register<Lanes<W, I>>([&](int g) EHS_LAMBDA { return I::sqrt(x.r[g]); });
}
/// |x|: clears the sign bit (NaN stays NaN, as std::fabs).
template <int W, class I>
EHS_INLINE Lanes<W, I> fabs(const Lanes<W, I>& x) {
  using M = typename LaneInt<W, I>::V;
  using V = typename Lanes<W, I>::V;
  return per_register<Lanes<W, I>>([&](int g) EHS_LAMBDA { return (V)((M)x.r[g] & 0x7fffffffffffffffLL); });
}
/// std::tanh lane by lane (only the Coulomb-friction term uses it).
template <int W, class I>
EHS_INLINE Lanes<W, I> tanh(const Lanes<W, I>& x) {
  Lanes<W, I> r;
  for (int l = 0; l < W; ++l) r.set(l, std::tanh(x[l]));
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
