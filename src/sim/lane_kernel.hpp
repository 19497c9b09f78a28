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
  alignas(64) double ce[kLaneMaxCentres][kLaneWidth];
  alignas(64) double cde[kLaneMaxCentres][kLaneWidth];
  alignas(64) double paired_out[kLaneMaxCentres][kLaneWidth];  ///< outputs of paired lanes, transposed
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
  const SimSpec* spec[kLaneWidth];
  LoopCoefficients<double> coef[kLaneWidth];  ///< their flags (plant terms) agree across lanes
  const SimTables* tab[kLaneWidth];           ///< fitting tables or null
  const SimTables* shared = nullptr;          ///< the table every lane reads, if one does
  const TskCompensator<double>* scalar_tsk[kLaneWidth];  ///< compensators outside `fuzzy` (else null)
  bool any_scalar_tsk = false;
  LaneFuzzy fuzzy;
};

/// Scalar helpers the kernels call out of line (compiled for the baseline target in lanes.cpp,
/// so no instruction-set region instantiates them).
double lane_tsk(const TskCompensator<double>& f, double e, double de);
double lane_supply_pressure(const SimSpec& s, double t);
std::array<double, 4> lane_reference(const SimSpec& s, double t);

/// The kernel of one instruction set.
struct LaneOps {
  const char* name;
  void (*run)(const LaneBatch& b, Metrics* out);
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
