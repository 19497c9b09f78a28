#pragma once
/// \file
/// `ehstune sweep CONFIG [--samples N] [--range KEY=RANGE ...]`: the Monte-Carlo metric
/// distribution over sampled plant variations (a farm under mpirun/srun: docs/mpi.md).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace ehs::cli {

struct SweepArgs {
  std::string config, out;
  std::int64_t samples = 1000;
  std::uint64_t seed = 0;
  std::vector<std::string> ranges;
  int threads = 0;
  bool force = false, quiet = false;
};

/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_sweep_command(CLI::App& app, SweepArgs& a);
/// plan -> evaluate (every sample) -> document -> write; under MPI the farm evaluates.
/// 128+signal when interrupted (nothing written), 1 when every sample diverged.
int run_sweep(const SweepArgs& a);

}  // namespace ehs::cli
