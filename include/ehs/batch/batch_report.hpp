#pragma once
/// \file
/// What a batch run reports: the status and result of every job, and the schedule it ran with.

#include <cstddef>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "ehs/batch/jobs_file.hpp"
#include "ehs/tune/result.hpp"

namespace ehs {

/// min(J, C) jobs at once, max(1, C / min(J, C)) threads each (at least 1 and 1).
struct Schedule {
  int concurrency = 1, threads_per_job = 1;
};

enum class JobStatus {
  pending,      ///< not run (the batch was stopped first)
  skipped,      ///< its output was already complete and matching
  done,         ///< tuned and written, complete
  interrupted,  ///< stopped; its best point so far written with "complete": false
  failed,       ///< an error (JobOutcome::error)
};
const char* name_of(JobStatus s);

struct JobOutcome {
  JobStatus status = JobStatus::pending;
  std::string file;           ///< the output path (<out_dir>/<name>.json)
  std::optional<TuneResult> result;  ///< its tuned result (none when there is none)
  std::string error;          ///< failed: the one-line message
  std::exception_ptr error_ptr;
};

struct BatchReport {
  std::vector<JobOutcome> jobs;  ///< same order as Batch::jobs
  Schedule schedule;
  bool stopped = false;          ///< the progress callback stopped the batch
  std::string summary_json, summary_md;  ///< the files written
  std::size_t count(JobStatus s) const;
};

/// Jobs neither done nor skipped (pending, interrupted, failed), in file order.
std::vector<std::size_t> unfinished_jobs(const BatchReport& r);

/// "a (pending: no output), b (failed: ...)" for the jobs `idx` of a report (unfinished_jobs).
std::string unfinished_list(const Batch& b, const BatchReport& r, const std::vector<std::size_t>& idx);

/// Rethrows the first failed job's exception (in job order), if any.
void rethrow_first_error(const BatchReport& r);

}  // namespace ehs
