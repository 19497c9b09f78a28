#pragma once
/// \file
/// Private to src/sim: the vector part of simulate_lanes(). lanes.cpp resolves a batch
/// (LaneBatch: each lane's coefficients, tables and compensator), and the kernel of one
/// instruction set (lane_kernel.inc, compiled in lane_kernel_<isa>.cpp) runs the closed-loop body of
/// sim/closed_loop.hpp on Lanes of all kLaneWidth simulations at once, sample by sample and step
/// by step like simulate<double>(), so every lane is bit-identical to running it alone.
///
/// Lanes that are unused or have diverged are "parked": X = 0, v = 0, inactive. They keep
/// computing on these values (exact zeros in the plant) and their results are masked out.

#include <array>
#include <cstdint>

#include "ehs/sim/simulator.hpp"

namespace ehs::detail {

inline constexpr int kLaneWidth = 8;  // == kMaxLanes

/// The lanes' TSK compensators in the kernel's layout: centres transposed (row j holds centre j
/// of every lane, +inf past a lane's last), per-lane rule base, t-norm and outputs. Lanes with
/// `on` = 0 take the compensation the scalar code computes (none, or a compensator the scan
/// cannot hold).
inline constexpr int kLaneMaxCentres = 64;

struct alignas(64) LaneFuzzy {
  using Row = double[kLaneWidth];
  int rows = 0;                 ///< rows in use (the most centres of any lane and input)
  bool any = false;             ///< some lane has on = 1
  bool all_paired = true;       ///< every lane with on = 1 has paired rules (paired_out holds them)
  bool all_product = true;      ///< every lane with on = 1 has the product t-norm
  // One row more than centres: the scan reads row j + 1 with row j (+inf and 0 past the last).
  alignas(64) double ce[kLaneMaxCentres + 1][kLaneWidth];
  alignas(64) double cde[kLaneMaxCentres + 1][kLaneWidth];
  alignas(64) double paired_out[kLaneMaxCentres + 1][kLaneWidth];  ///< outputs of paired lanes, transposed
  alignas(64) Row paired_out_last;                             ///< their last output
  alignas(64) Row ce_last, cde_last;                 ///< last centre
  alignas(64) std::int64_t ce_n1[kLaneWidth];        ///< N_e - 1
  alignas(64) std::int64_t cde_n1[kLaneWidth];       ///< N_de - 1
  alignas(64) std::int64_t on[kLaneWidth];           ///< -1 = the kernel evaluates this lane's compensator
  alignas(64) std::int64_t paired[kLaneWidth];       ///< -1 = paired rules
  alignas(64) std::int64_t product[kLaneWidth];      ///< -1 = product t-norm
  alignas(64) std::int64_t nde[kLaneWidth];          ///< N_de (row length of a grid)
  const double* out[kLaneWidth];                     ///< rule outputs (a lone 0 where on = 0)
};

/// One batch, resolved by simulate_lanes(). Lanes n.. are parked copies of lane 0.
struct LaneBatch {
  int n = 0;
  const SimSpec* spec[kLaneWidth]{};
  LoopCoefficients<double> coef[kLaneWidth];  ///< their flags (plant terms) agree across lanes
  const SimTables* tab[kLaneWidth]{};         ///< fitting tables or null
  const SimTables* shared = nullptr;          ///< the table every lane reads, if one does
  const TskCompensator<double>* scalar_tsk[kLaneWidth]{};  ///< compensators outside `fuzzy` (else null)
  bool any_scalar_tsk = false;
  LaneFuzzy fuzzy;
  // Set by resolve_timing() (lanes.cpp) from lane 0 and the tables, so that the kernels call no
  // baseline inline function (SimSpec's members, in_window, the std::vector/std::array
  // accessors, the metrics' constructors): at -O0 such a function is emitted out of line in
  // every file that calls it, the AVX files' copy with AVX code, and the linker may keep that
  // copy for every caller (scripts/check-lane-symbols.sh).
  double tc = 0.0, dt = 0.0;  ///< controller period, plant step
  double t_window = 0.0;      ///< samples at t >= t_window are in the metrics window (in_window)
  int m = 0;                  ///< plant steps per controller sample
  std::size_t K = 0;          ///< the last sample
  const double* xd_shared = nullptr;    ///< `shared`'s reference rows, 4 doubles per sample
  const double* ps_shared = nullptr;    ///< `shared`'s supply pressures (MODEL.md stage times)
  const double* tab_xd[kLaneWidth]{};   ///< the same per lane (null: computed by lane_reference)
  const double* tab_ps[kLaneWidth]{};
};

/// Fills b's timing and raw table rows from b.spec[0], b.tab and b.shared.
void resolve_timing(LaneBatch& b);

/// What the kernel hands back for one lane: its metric sums (the window counters and the
/// fields of BasicMetricSums in its zip_fields order) and how it ended; lanes.cpp finishes the
/// metrics with MetricsAccumulator (baseline code).
inline constexpr int kMetricSumFields = 9;
struct LaneSums {
  std::size_t n;
  double t_first, t_last;
  double field[kMetricSumFields];
  bool diverged;
  double diverged_at_s;
};

/// Scalar helpers the kernels call out of line (compiled for the baseline target in lanes.cpp,
/// so no instruction-set region instantiates them).
double lane_tsk(const TskCompensator<double>& f, double e, double de);
double lane_supply_pressure(const SimSpec& s, double t);
void lane_reference(const SimSpec& s, double t, double* row);  ///< row[0..3] = x_d, its derivatives

/// The kernel of one instruction set.
struct LaneOps {
  const char* name;
  void (*run)(const LaneBatch& b, LaneSums* out);
  /// The lane floor (benchmarks): `steps` plant steps of every lane from rest with v held,
  /// supply from b.shared; returns the sum of the final positions.
  double (*plant_steps)(const LaneBatch& b, std::size_t steps, double v);
};

/// Index 0 is the portable kernel (the compiler's own vectors), then the target's: on x86-64
/// SSE2 (baseline), AVX2 and AVX-512F where the compiler supports them.
/// `lane_ops_available(i)` tells whether this CPU can run kernel i.
int lane_ops_count();
const LaneOps& lane_ops(int i);
bool lane_ops_available(int i);

}  // namespace ehs::detail
