// The avx512 lane kernel: lane_kernel.inc compiled with -mavx512f (CMakeLists.txt; eight lanes per register).
// Only types tagged with this file's Isa are instantiated here, so nothing this file emits can
// stand in for a baseline function elsewhere (tests/lanes_test.cpp checks the object files'
// weak symbols).
#include <cmath>
#include <cstring>
#include <type_traits>
#include <immintrin.h>

#include "lane_kernel.hpp"

namespace ehs::detail::avx512 {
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

// (_mm512_sqrt_pd draws GCC 12's false -Wuninitialized, PR105593; the masked form is the same.)
struct Isa {
  template <class V>
  [[gnu::always_inline]] static V sqrt(V x) {
    return by_piece<__m512d>(x, [](__m512d p) { return _mm512_maskz_sqrt_pd(0xFF, p); });
  }
  template <class M>
  [[gnu::always_inline]] static bool any(M m) {
    __m512i p;
    std::memcpy(&p, &m, sizeof m);
    return _mm512_test_epi64_mask(p, p) != 0;
  }
};
#include "lane_kernel.inc"
}  // namespace ehs::detail::avx512
