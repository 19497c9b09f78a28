#pragma once
/// \file
/// Running one ehstune command on every MPI rank (built only with -DEHS_WITH_MPI=ON): the set-up
/// every rank does and agrees on, the farm stopped by a signal, and the texts the batch and
/// sweep farms share. The CLI lends its session and signal flag through CommandEnv, so the
/// farms here need nothing from src/cli/.

#include <atomic>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/mpi/farm.hpp"

namespace ehs::mpi {

/// What the CLI lends an MPI command.
struct CommandEnv {
  const Session& session;
  const std::atomic<int>& signal;  ///< the signal that stopped this rank (0: none); set by the handlers
  void (*stop_on_signals)();       ///< installs the SIGINT/SIGTERM handlers that set `signal`
};

/// Every rank reports its set-up outcome (0 or an exit code); rank 0's error is printed once,
/// another rank's only when rank 0 had none (e.g. a file missing on one node). Returns the
/// largest code on every rank, so all ranks stop together.
int agree(const CommandEnv& env, int code, const std::string& err);

/// Runs the set-up of an MPI command on every rank (validation: every rank reads the same
/// files), maps its exception to an exit code (ConfigError 2, OutputError 3, else 1), agrees on
/// the outcome with `agree`, and installs the SIGINT/SIGTERM handlers when all went well.
template <class F>
int agree_on_setup(const CommandEnv& env, F&& setup) {
  int code = 0;
  std::string err;
  try {
    setup();
  } catch (const ehs::ConfigError& e) {
    code = 2, err = e.what();
  } catch (const ehs::OutputError& e) {
    code = 3, err = e.what();
  } catch (const std::exception& e) {
    code = 1, err = e.what();
  }
  if (const int rc = agree(env, code, err)) return rc;
  env.stop_on_signals();
  return 0;
}

/// The farm on every rank, stopped by this rank's signal; an MPI failure ends the whole job.
FarmReport run_farm(const CommandEnv& env, const std::vector<std::uint64_t>& tasks, FarmHooks hooks);

/// Exit code of a rank other than 0 after the farm.
int worker_exit_code(const CommandEnv& env);

/// "signal 15", or "a signal to another rank" when this rank got none.
std::string stop_cause(const CommandEnv& env);

/// "6, 6": tasks each rank ran.
std::string per_rank_text(const FarmReport& fr);

}  // namespace ehs::mpi
