// The sse2 lane kernel: lane_kernel.inc compiled for the x86-64 baseline (two lanes per register).
// Only types tagged with this file's Isa are instantiated here, so nothing this file emits can
// stand in for a baseline function elsewhere (scripts/check-lane-symbols.sh checks the object).
#include <cmath>
#include <cstring>
#include <type_traits>
#include <immintrin.h>

#include "lane_kernel.hpp"

namespace ehs::detail::sse2 {
struct Isa {
  static constexpr int kWidth = 2;  // lanes per register
  template <class V>
  [[gnu::always_inline]] static V sqrt(V x) {
    return (V)_mm_sqrt_pd((__m128d)x);
  }
  template <class M>
  [[gnu::always_inline]] static bool any(M m) {
    return _mm_movemask_pd((__m128d)m) != 0;
  }
};
#include "lane_kernel.inc"
}  // namespace ehs::detail::sse2
