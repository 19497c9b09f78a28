#pragma once
/// \file
/// `mpirun -n R ehstune batch JOBS.json` (built only with -DEHS_WITH_MPI=ON; docs/mpi.md): the
/// jobs of a batch (or of one shard) handed out to the ranks by the task farm, one job per
/// task. Every rank reads and validates the jobs file; rank 0 alone scans and writes the
/// outputs and the summary, which it rewrites while the farm runs so that even a rank 0 killed
/// without warning leaves the state of every job on disk. A job's output equals the
/// single-process batch's (timing fields aside): a job runs the same code on whichever rank.

#include <string>

#include "ehs/batch/batch.hpp"
#include "ehs/mpi/command.hpp"

namespace ehs::mpi {

/// The `batch` options a farm uses (no --merge: that runs no job and needs no farm).
struct BatchFarmArgs {
  std::string file, out_dir, shard;
  int threads = 0;  ///< per job (0: threads_per_rank)
  bool force = false, quiet = false;
};

struct BatchFarmOutcome {
  /// Rank 0 after the run: the caller judges it as a single-process batch (batch, report and
  /// stopped are set). Otherwise exit_code is this rank's exit code.
  bool judge = false;
  int exit_code = 0;
  ehs::Batch batch;
  ehs::BatchReport report;  ///< summary written
  bool stopped = false;     ///< a signal (to any rank) stopped the farm
};

/// Collective: every rank calls it. Job lines, the "stopped ... unfinished jobs" line and the
/// closing count on stderr, the summary paths on stdout (rank 0).
BatchFarmOutcome run_batch_farm(const CommandEnv& env, const BatchFarmArgs& a);

}  // namespace ehs::mpi
