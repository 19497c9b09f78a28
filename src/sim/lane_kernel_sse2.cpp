// The sse2 lane kernel: lane_kernel.inc compiled for the x86-64 baseline (two lanes per register).
// Only types tagged with this file's Isa are instantiated here, so nothing this file emits can
// stand in for a baseline function elsewhere (tests/lanes_test.cpp checks the object files'
// weak symbols).
#include <cmath>
#include <cstring>
#include <type_traits>
#include <immintrin.h>

#include "lane_kernel.hpp"

namespace ehs::detail::sse2 {
/// The lanes of a vector as register-sized pieces.
template <class R, class V, class F>
[[gnu::always_inline]] inline V by_piece(V x, F f) {
  constexpr int pieces = sizeof(V) / sizeof(R);
  R p[pieces];
  std::memcpy(p, &x, sizeof x);
  for (int i = 0; i < pieces; ++i) p[i] = f(p[i]);
  std::memcpy(&x, p, sizeof x);
  return x;
}

struct Isa {
  template <class V>
  [[gnu::always_inline]] static V sqrt(V x) {
    return by_piece<__m128d>(x, [](__m128d p) { return _mm_sqrt_pd(p); });
  }
  template <class M>
  [[gnu::always_inline]] static bool any(M m) {
    __m128d p[sizeof(M) / 16];
    std::memcpy(p, &m, sizeof m);
    int bits = 0;
    for (const __m128d& q : p) bits |= _mm_movemask_pd(q);
    return bits != 0;
  }
};
#include "lane_kernel.inc"
}  // namespace ehs::detail::sse2
