// The avx512 lane kernel: lane_kernel.inc compiled with -mavx512f (CMakeLists.txt; eight lanes per register).
// Only types tagged with this file's Isa are instantiated here, so nothing this file emits can
// stand in for a baseline function elsewhere (scripts/check-lane-symbols.sh checks the object).
#include <cmath>
#include <cstring>
#include <type_traits>
#include <immintrin.h>

#include "lane_kernel.hpp"

namespace ehs::detail::avx512 {
// (_mm512_sqrt_pd draws GCC 12's false -Wuninitialized, PR105593; the masked form is the same.)
struct Isa {
  static constexpr int kWidth = 8;  // lanes per register
  template <class V>
  [[gnu::always_inline]] static V sqrt(V x) {
    return (V)_mm512_maskz_sqrt_pd(0xFF, (__m512d)x);
  }
  template <class M>
  [[gnu::always_inline]] static bool any(M m) {
    return _mm512_test_epi64_mask((__m512i)m, (__m512i)m) != 0;
  }
};
#include "lane_kernel.inc"
}  // namespace ehs::detail::avx512
