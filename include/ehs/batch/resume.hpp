#pragma once
/// \file
/// Resume: a stored output that is complete and matches its job is kept, not tuned again.

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"

namespace ehs {

/// Why a stored output does not satisfy `job` ("" when it does: complete, and the same
/// config_hash, method, seed, starts and stop criteria).
std::string stale_reason(const BatchJob& job, const nlohmann::json& result);

/// The resume scan: sizes rep.jobs, sets every output path, marks complete and matching outputs
/// skipped (unless force), and returns the indices of the jobs still to run, in file order.
std::vector<std::size_t> scan_outputs(const Batch& b, bool force, BatchReport& rep,
                                      const std::function<void(const std::string&)>& log);

}  // namespace ehs
