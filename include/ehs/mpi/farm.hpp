#pragma once
/// \file
/// A task farm over MPI ranks (built only with -DEHS_WITH_MPI=ON; `ehstune batch` and
/// `ehstune sweep` under mpirun/srun).
///
/// Rank 0 hands out task indices one at a time as ranks ask for work (dynamic load balancing:
/// tuning jobs differ in length by 10x and more), and works on tasks itself in a second thread,
/// so R ranks are R workers. Every result travels back to rank 0 as an opaque byte string and
/// is handed to on_result on rank 0's main thread, in completion order: rank 0 is the only rank
/// that writes files. Only rank 0's main thread calls MPI (MPI_THREAD_FUNNELED); it polls with
/// MPI_Iprobe and a short sleep instead of a blocking receive, because Open MPI's blocking
/// receive spins and would take a core from rank 0's own worker.
///
/// Messages (ehs/mpi/message.hpp): rank r -> 0: Ready once, then a Result per task (the task, a
/// flag for "this rank got a signal and stops", the payload); 0 -> r: Task, or Stop. Payloads
/// are what `work` returns, opaque to the farm (a batch job's JobResultMessage, ~20-200 kB, or
/// a SweepBlockMessage). A message that does not decode ends the run as an MPI error does.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ehs::mpi {

/// True when an MPI launcher started this process (Open MPI's mpirun, MPICH/Hydra, PMIx or
/// Slurm's srun with PMI): the environment carries the launcher's rank variables.
bool launched_by_mpi();

/// MPI_Init_thread (FUNNELED) on construction, MPI_Finalize on destruction.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED).
  int local_size() const { return local_size_; }
  /// The MPI library's version string ("Open MPI v4.1.4, ...").
  static std::string library_version();
  /// Every rank waits for every other.
  void barrier() const;
  /// The largest `v` of all ranks, on every rank.
  int max_over_ranks(int v) const;
  /// Rank 0's value of `v` on every rank.
  int broadcast(int v) const;
  /// Ends the whole job at once (a rank that cannot go on): MPI_Abort.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

/// Default threads per rank: the cores this rank may run on (its affinity mask), but no more than
/// the node's cores divided by its ranks (ranks bound to a shared socket, or not bound).
int threads_per_rank(const Session& s);

struct FarmHooks {
  /// Runs task t (on any rank; on rank 0 in the worker thread) and returns its payload. An
  /// exception is reported on stderr and the task returns an empty payload.
  std::function<std::string(std::uint64_t task)> work;
  /// Rank 0, main thread: task t's payload, computed on `rank`.
  std::function<void(std::uint64_t task, int rank, std::string&& payload)> on_result;
  /// Polled on every rank (a signal): on rank 0 between messages, on the others after each
  /// task. True anywhere stops the run: rank 0 hands out no further task, running tasks still
  /// report (they see the signal too and stop early).
  std::function<bool()> stop;
  /// Rank 0, main thread, once, as soon as the run stops: say what is left and write the state
  /// down now, because a rank that died never reports and the launcher ends the job.
  std::function<void()> on_stop;
};

struct FarmReport {
  std::vector<std::uint64_t> unfinished;  ///< rank 0: tasks never handed out (after a stop)
  std::vector<int> tasks_per_rank;        ///< rank 0: how many tasks each rank ran
  bool stopped = false;                   ///< rank 0: a stop (any rank's) ended the run early
};

/// Collective: every rank calls it with the same task list (only rank 0's list is used).
/// Returns when every task has been reported and every rank told to stop.
FarmReport farm(const Session& s, const std::vector<std::uint64_t>& tasks, const FarmHooks& hooks);

}  // namespace ehs::mpi
