#pragma once
/// \file
/// Lane-batched closed loops: up to kMaxLanes independent simulations (scenarios or candidates)
/// advanced together. One simulation alone is latency-bound (every RK4 stage waits on the
/// previous one's square root); lanes side by side in SIMD registers (structure of arrays, one
/// vector instruction for the same operation of 2, 4 or 8 lanes) fill the pipeline and cut the
/// instruction count. Each lane performs exactly the operations of simulate<double>() in the
/// same order, so every lane's metrics are bit-identical to running it alone, whichever
/// instruction set runs them (docs/performance.md, "Lanes").

#include <cstddef>
#include <string>
#include <vector>

#include "ehs/sim/simulator.hpp"

namespace ehs {

inline constexpr int kMaxLanes = 8;

/// True when two specs can share a lane batch (same step, rate, horizon and window).
bool lane_compatible(const SimSpec& a, const SimSpec& b);

/// Runs n <= kMaxLanes simulations together: lane i simulates specs[i] with compensator
/// fuzzy[i] (may be null) and writes out[i]. The specs must be lane_compatible. The lanes run
/// in lockstep (a batch costs about the same for 2 lanes as for 8), so n = 1 runs the scalar
/// simulate_metrics() instead. Lanes whose plants differ in their optional terms (Coulomb
/// friction, first-order valve) run as separate batches, one per combination. Allocates nothing.
void simulate_lanes(const SimSpec* const* specs, const TskCompensator<double>* const* fuzzy, Metrics* out, int n);

/// The vector kernels simulate_lanes() can use in this build on this CPU: "generic" (the
/// compiler's portable vectors) first, then the target's (on x86-64: "sse2", then "avx2" and
/// "avx512" where the CPU has them). By default it uses the last one.
std::vector<std::string> lane_isas();
/// The instruction set simulate_lanes() uses now.
std::string lane_isa();
/// Makes simulate_lanes() use `name` (one of lane_isas(), or "" for the default), process-wide;
/// returns false and changes nothing if it is not available. For tests and benchmarks: results
/// do not depend on it.
bool set_lane_isa(const std::string& name);

}  // namespace ehs
