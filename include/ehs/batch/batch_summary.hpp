#pragma once
/// \file
/// The summary of a batch: <out_dir>/summary.json and summary.md (or <stem>.json/.md of a shard).

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"

namespace ehs {

/// One job of summary.json: the job as the jobs file names it, its status, and the figures of
/// its tuned result (nullopt, written as null, where there is no result or the figure is null).
struct BatchSummaryEntry {
  std::string job, config, method;
  std::uint64_t seed = 0;
  int starts = 1;
  JobStatus status = JobStatus::pending;
  bool complete = false;                  ///< the result's "complete" (false without a result)
  std::optional<double> objective, mse;   ///< tuned, training scenarios; mse in m^2
  std::optional<double> chattering;       ///< tuned, V/s
  std::optional<double> validation_objective, validation_mse;  ///< tuned, held-out scenarios
  std::optional<long> evaluations;
  std::optional<double> wall_time_s;
  std::optional<std::string> file;        ///< the result, relative to the summary's folder
  std::optional<std::string> error;       ///< failed jobs only: the one-line message
};

/// summary.json as a type (after Ceres' Solver::Summary): one entry per job, in file order.
struct BatchSummary {
  std::vector<BatchSummaryEntry> jobs;

  std::size_t count(JobStatus s) const;
  /// A few lines: "batch: 18 jobs: 18 done, 0 skipped, 0 interrupted, 0 not run, 0 failed",
  /// the lowest training MSE and its job, the evaluations and wall time summed over the results.
  std::string brief_report() const;
};

/// The summary of batch `b` as run (`r.jobs` in the order of `b.jobs`; a missing outcome is pending).
BatchSummary batch_summary(const Batch& b, const BatchReport& r);
nlohmann::json to_json(const BatchSummary& s);
nlohmann::json to_json(const BatchSummaryEntry& e);
/// Reads summary.json; ConfigError "FILE: /3/seed: ... (expected ...)" when it is not one. job,
/// config, method, seed, starts, status (and error, for a failed job) are required; a missing
/// figure reads as false or null; an unknown key is an error.
BatchSummary batch_summary_from_json(const nlohmann::json& j, const std::string& file = "");
/// One entry (`path` its JSON pointer, e.g. "/3"); ConfigError as above.
BatchSummaryEntry batch_summary_entry_from_json(const nlohmann::json& j, const std::string& file, const std::string& path);
/// nlohmann's ADL hooks (batch_summary_from_json without a file name).
void to_json(nlohmann::json& j, const BatchSummary& s);
void from_json(const nlohmann::json& j, BatchSummary& s);

/// Writes <out_dir>/<stem>.json and <stem>.md atomically; sets rep.summary_json/md.
void write_summary(const Batch& b, BatchReport& rep, const std::string& stem);

/// summary.json: to_json(batch_summary(b, r)), one entry per job (job, config, method, seed,
/// starts, status, complete, objective, mse, chattering, validation_objective, validation_mse,
/// evaluations, wall_time_s, file relative to the summary's folder; null where there is no
/// result; error for failed jobs).
nlohmann::json summary_json(const Batch& b, const BatchReport& r);
/// summary.md: the same as a Markdown table, then ehs::results_table over the results.
std::string summary_markdown(const Batch& b, const BatchReport& r);

}  // namespace ehs
