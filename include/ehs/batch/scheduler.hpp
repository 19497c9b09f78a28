#pragma once
/// \file
/// Running a batch on the cores of one machine.
///
/// Scheduling: with J pending jobs and C cores, min(J, C) jobs run at once, each with
/// max(1, C / min(J, C)) threads, taken in file order from a shared queue (the dynamic,1
/// schedule of an OpenMP team). NLopt methods that are not re-entrant (sbplx, praxis, the
/// global ones: see NloptMethod::reentrant) never run two at once: a worker skips ahead to the
/// next re-entrant job, or waits (so J counts the pending non-re-entrant jobs as one). Every
/// job's output is the same for any thread count (timing fields and "threads" aside).

#include <cstddef>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"

namespace ehs {

Schedule plan_schedule(std::size_t pending_jobs, int cores);

/// Called with evaluations = 0 (and best NaN) before a job starts, then after each of its
/// evaluations, then once with finished = true (whose return value is ignored). Calls are
/// serialized. Returning false stops the batch: running jobs stop and write their best point so
/// far, no further job starts.
struct BatchProgress {
  std::size_t job = 0;  ///< index into Batch::jobs
  int evaluations = 0;
  double best = 0;
  bool finished = false;
};
using BatchProgressFn = std::function<bool(const BatchProgress&)>;

struct BatchOptions {
  int threads = 0;     ///< cores to use (0 = every core)
  bool force = false;  ///< redo every job, even a finished one
  std::string summary_stem = "summary";  ///< <out_dir>/<stem>.json and .md
  BatchProgressFn progress;
  /// One human-readable line per event (job skipped, started, finished); serialized.
  std::function<void(const std::string&)> log;
};

/// Runs the batch: skips up-to-date outputs (unless force), runs the rest with the schedule
/// above, writes every output atomically, then out_dir/summary.json and summary.md (also when
/// stopped). Throws OutputError when out_dir cannot take a file (before any work). Job errors do
/// not stop the other jobs: they are reported (JobStatus::failed); see rethrow_first_error.
BatchReport run_batch(const Batch& b, const BatchOptions& o);

// --- The pieces of run_batch (for drivers that schedule jobs themselves: MPI) ---

/// Tunes one job with `threads` threads: the result run_batch writes (progress as TuneOptions).
TuneResult tune_job(const BatchJob& job, int threads, const std::function<bool(int, double)>& progress);
/// Writes `r` atomically to out.file and sets the outcome (done or interrupted); returns the log line.
std::string record_result(const BatchJob& job, TuneResult r, JobOutcome& out);
/// Marks the outcome failed (`e` may be null); returns the log line.
std::string record_failure(const BatchJob& job, const std::string& error, std::exception_ptr e, JobOutcome& out);
/// Creates `dir` if needed and checks that a file can be written there; OutputError otherwise.
void check_out_dir(const std::string& dir);
/// Every file the batch (or shard) will write, checked before any work: a job output or summary
/// name in out_dir that is a FIFO, device or socket is refused at once, not after the run.
/// `option` names the setting in the message ("out_dir" or "--out-dir").
void check_batch_outputs(const Batch& b, const std::string& stem, const std::string& option);

}  // namespace ehs
