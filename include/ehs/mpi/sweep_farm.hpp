#pragma once
/// \file
/// `mpirun -n R ehstune sweep CONFIG` (built only with -DEHS_WITH_MPI=ON; docs/mpi.md): blocks
/// of samples handed out by rank 0's task farm; each block comes back as a SweepBlockMessage
/// of raw Metrics (same binary on every rank). Every sample's metrics are the same whatever the
/// blocks, so the document equals the single-process one byte for byte.

#include <functional>
#include <string>
#include <vector>

#include "ehs/mpi/command.hpp"
#include "ehs/sim/metrics.hpp"
#include "ehs/sweep/sweep.hpp"

namespace ehs::mpi {

struct SweepFarmArgs {
  std::string config;
  ehs::SweepOptions options;
  int threads = 0;  ///< per rank (0: threads_per_rank)
  /// Rank 0, during the set-up: the output path, checked before any work (throws to refuse it).
  std::function<std::string()> output;
};

/// Blocks of 8..512 samples (whole lanes), about 8 per rank: small enough to balance, large
/// enough that a block's message (~100 B a sample) and its hand-out cost nothing.
std::size_t sweep_block_size(std::size_t samples, int ranks);

struct SweepFarmOutcome {
  /// Rank 0 with every sample's metrics: the caller writes the document (plan, metrics, out and
  /// how are set). Otherwise exit_code is this rank's exit code (nothing written).
  bool judge = false;
  int exit_code = 0;
  ehs::SweepPlan plan;
  std::vector<ehs::Metrics> metrics;  ///< one per sample, in sample order
  std::string out;                    ///< from SweepFarmArgs::output
  std::string how;                    ///< "W s, R MPI ranks x T thread(s), B blocks of N samples, blocks per rank: ..."
};

/// Collective: every rank calls it.
SweepFarmOutcome run_sweep_farm(const CommandEnv& env, const SweepFarmArgs& a);

}  // namespace ehs::mpi
