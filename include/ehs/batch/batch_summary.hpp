#pragma once
/// \file
/// The summary of a batch: <out_dir>/summary.json and summary.md (or <stem>.json/.md of a shard).

#include <nlohmann/json.hpp>
#include <string>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"

namespace ehs {

/// Writes <out_dir>/<stem>.json and <stem>.md atomically; sets rep.summary_json/md.
void write_summary(const Batch& b, BatchReport& rep, const std::string& stem);

/// summary.json: one entry per job (job, config, method, seed, starts, status, complete,
/// objective, mse, validation_objective, validation_mse, evaluations, wall_time_s, file relative
/// to the summary's folder; null where there is no result).
nlohmann::json summary_json(const Batch& b, const BatchReport& r);
/// summary.md: the same as a Markdown table, then ehs::results_table over the results.
std::string summary_markdown(const Batch& b, const BatchReport& r);

}  // namespace ehs
