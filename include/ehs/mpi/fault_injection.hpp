#pragma once
/// \file
/// Faults the MPI tests inject (tests/mpi_test.cpp), read from the environment: a rank that
/// dies without warning, and a rank that gets a signal of its own, each on the tasks it runs.
///
///     EHSTUNE_FAULT_KILL_RANK=R   rank R > 0 SIGKILLs itself when it starts a task
///     EHSTUNE_FAULT_TERM_RANK=R   rank R > 0 raises SIGTERM when it starts a task
///
/// Unset (every real run), neither does anything.

namespace ehs::mpi {

struct FaultInjection {
  int kill_rank = -1, term_rank = -1;  ///< -1: none
  /// The faults the environment asks for.
  static FaultInjection from_environment();
  /// Called by a task on `rank` before its work: dies or raises as asked.
  void on_task(int rank) const;
};

}  // namespace ehs::mpi
