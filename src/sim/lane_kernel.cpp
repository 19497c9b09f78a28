// The table of lane kernels (lane_kernel.hpp). Each kernel is lane_kernel.inc compiled in its
// own file for one instruction set (lane_kernel_<isa>.cpp, with that instruction set's flags in
// CMakeLists.txt): the portable kernel always, and on x86-64 the SSE2 baseline, AVX2 and
// AVX-512F, selected at run time when the CPU has them. They are bit-identical to each other and
// to the scalar loop: IEEE +, -, *, / and sqrt are correctly rounded at every width, and the
// project's -ffp-contract=off forbids fused multiply-adds in every kernel (no -mfma either).
#include "lane_kernel.hpp"

namespace ehs::detail {

#define EHS_LANE_KERNEL(isa) \
  namespace isa {            \
  void run(const LaneBatch& b, LaneSums* out);  \
  double plant_steps(const LaneBatch& b, std::size_t steps, double v); \
  }
EHS_LANE_KERNEL(generic)
#if defined(EHS_LANES_X86)
EHS_LANE_KERNEL(sse2)
EHS_LANE_KERNEL(avx2)
EHS_LANE_KERNEL(avx512)
#endif
#undef EHS_LANE_KERNEL

namespace {
#if defined(EHS_LANES_X86)
const LaneOps kOps[] = {{"generic", generic::run, generic::plant_steps}, {"sse2", sse2::run, sse2::plant_steps}, {"avx2", avx2::run, avx2::plant_steps}, {"avx512", avx512::run, avx512::plant_steps}};
#else
const LaneOps kOps[] = {{"generic", generic::run, generic::plant_steps}};
#endif
}  // namespace

bool lane_ops_available(int i) {
#if defined(EHS_LANES_X86)
  __builtin_cpu_init();  // may run before libgcc's constructor (static initializers call this)
  switch (i) {
    case 0:
    case 1:
      return true;
    case 2:
      return __builtin_cpu_supports("avx2");
    case 3:
      return __builtin_cpu_supports("avx512f");
  }
  return false;
#else
  return i == 0;
#endif
}

int lane_ops_count() { return static_cast<int>(sizeof kOps / sizeof kOps[0]); }
const LaneOps& lane_ops(int i) { return kOps[i]; }

}  // namespace ehs::detail
