// The generic lane kernel: lane_kernel.inc compiled for the compiler's portable vectors (every target; element-wise square root).
// Only types tagged with this file's Isa are instantiated here, so nothing this file emits can
// stand in for a baseline function elsewhere (scripts/check-lane-symbols.sh checks the object).
#include <cmath>
#include <cstring>
#include <type_traits>

#include "lane_kernel.hpp"

namespace ehs::detail::generic {
struct Isa {
  static constexpr int kWidth = 2;  // lanes per vector: 16 bytes, native on every SIMD target
  template <class V>
  [[gnu::always_inline]] static V sqrt(V x) {
    V r;
    for (int i = 0; i < kWidth; ++i) r[i] = std::sqrt(x[i]);  // never negative: see input_gain()
    return r;
  }
  template <class M>
  [[gnu::always_inline]] static bool any(M m) {
    bool a = false;
    for (int i = 0; i < kWidth; ++i) a = a || m[i] != 0;
    return a;
  }
};
#include "lane_kernel.inc"
}  // namespace ehs::detail::generic
