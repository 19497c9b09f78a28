#pragma once
/// \file
/// What the subcommands of ehstune share: option checks with one-line messages, the
/// SIGINT/SIGTERM stop flag their progress callbacks poll, output checks made before any work,
/// and (MPI builds) the MPI session main started.

#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "ehs/core/format.hpp"

#ifdef EHS_WITH_MPI
#include "ehs/mpi/command.hpp"
#include "ehs/mpi/farm.hpp"
#endif

namespace ehs::cli {


// --- option checks: one-line messages "--flag: is X (expected ...)" (CLI11 prefixes the flag) ---

/// A whole decimal number in [lo, hi], lo >= 0 (no sign, no hex, no exponent).
CLI::Validator whole_in(std::int64_t lo, std::uint64_t hi);
/// A finite decimal number >= 0 (> 0 when `positive`): "nan", "inf" and hex are refused.
CLI::Validator finite_number(bool positive);
/// --threads: 0 (all cores) or 1 to ehs::kMaxThreads; `zero_ok` false for dakota-driver.
CLI::Validator threads_check(bool zero_ok = true);

inline constexpr std::uint64_t kMaxInt = std::numeric_limits<int>::max();
/// --seed: any 64-bit unsigned value.
const CLI::Validator& seed_check();

// --- stopping on a signal: the handlers set g_signal, progress callbacks return g_signal == 0 ---

/// The signal that stopped the run (0: none).
extern std::atomic<int> g_signal;
/// Installs the SIGINT and SIGTERM handlers that set g_signal.
void stop_on_signals();

// --- output checks before any work ---

/// Fails early (before any work) when `path` cannot take the output file: a device, FIFO,
/// socket or folder, or a folder that cannot be written. Creates nothing (the folders are made
/// when the file is written), so an error found later leaves no empty folder behind.
void probe_writable(const std::string& path, const std::string& option = "--out");

/// The report plots a trace of every config: one over ehs::kMaxTraceRows is a config error
/// at its horizon, said before any work (files that are not configs are left to the report).
void check_trace_length(const std::string& file, const std::string& what);

#ifdef EHS_WITH_MPI
// --- MPI: `mpirun -n R ehstune batch|sweep ...` (docs/mpi.md) ---

extern std::unique_ptr<ehs::mpi::Session> g_mpi;  ///< set when an MPI launcher started us
/// More than one rank: batch and sweep run as MPI farms.
bool mpi_parallel();
/// The session and the stop flag, for the farms in src/mpi/.
ehs::mpi::CommandEnv mpi_env();
#endif

}  // namespace ehs::cli
