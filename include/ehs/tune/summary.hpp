#pragma once
/// \file
/// Markdown tables over tuned results (used by `ehstune summary`, batch and reports).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/tune/result.hpp"

namespace ehs {

struct ResultRow {
  std::string label;      ///< e.g. the file stem
  TuneResult result;
};

/// One row per result: config, method, seed, starts, MSE of the start, the reference
/// (heuristic) set and the tuned point, tuned/reference, improvement over the start,
/// chattering and effort (start -> tuned), evaluations, wall time and the kv sensitivity.
std::string results_table(const std::vector<ResultRow>& rows);

/// Loads a tuned-result file as its document; ConfigError when it is not one.
nlohmann::json load_result(const std::string& file);
/// Loads a tuned-result file as a TuneResult; ConfigError naming the file and the JSON path of
/// what is wrong.
TuneResult read_result(const std::string& file);

}  // namespace ehs
