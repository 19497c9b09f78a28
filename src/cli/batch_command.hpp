#pragma once
/// \file
/// `ehstune batch JOBS.json [--shard K/N | --merge]` (a farm under mpirun/srun: docs/mpi.md).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "ehs/batch/batch.hpp"

namespace ehs::cli {

/// The options of `batch`, and of `pareto`, which runs its weights as a batch.
struct BatchArgs {
  std::string file, out_dir, method, shard;
  bool merge = false;
  int threads = 0, weights = 0, levels = 0, starts = 1, max_evals = 2000;
  std::uint64_t seed = 0;
  double w_max = 0;
  bool force = false, quiet = false;
  std::string summary_stem = "summary";
};

/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_batch_command(CLI::App& app, BatchArgs& a);
/// Runs the batch, a shard of it, its --merge, or (more than one MPI rank) the MPI farm.
int run_batch(const BatchArgs& a);

/// Runs a batch with SIGINT/SIGTERM stopping it (through the progress callback), job lines on
/// stderr and, on a terminal, a live line of the running jobs.
ehs::BatchReport run_batch_cli(const ehs::Batch& b, const BatchArgs& a);
/// 128+signal when stopped by one, the first job error (main maps it), 1 when a tuned point
/// diverged in every scenario, else 0.
int batch_exit_code(const ehs::Batch& b, const ehs::BatchReport& r);

}  // namespace ehs::cli
