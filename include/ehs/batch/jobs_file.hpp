#pragma once
/// \file
/// The jobs file of `ehstune batch`: tuning jobs (configs x methods x seeds, each with optional
/// config overrides), read and validated before any work.
///
/// Jobs file (every path relative to the jobs file's folder, or absolute):
///
///     {"jobs": [{"config": "../paper/fl_equal.json", "method": "cobyla", "seed": 0, "starts": 1,
///                "max_evals": 2000, "overrides": {"tuning": {"w_chattering": 1e-7}}, "name": "fl.w"}],
///      "configs": ["../paper/sm_*.json"], "methods": ["cobyla", "bobyqa"], "seeds": [0, 1],
///      "starts": 1, "max_evals": 600, "out_dir": "results/batch/mine"}
///
/// "jobs" and the product form ("configs" x "methods" x "seeds") may both be present; the
/// top-level "starts", "max_evals", "xtol_rel", "ftol_rel", "max_time_s" and "overrides" are
/// the defaults of every job. "out_dir" (relative to the working directory, like --out-dir)
/// defaults to results/batch/<jobs-stem>/. A job without "name" is <config-stem>.<method>.s<seed>
/// (".2", ".3", ... appended while taken); "summary", "summary.*" and "pareto" are reserved.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs {

/// One tuning job, validated (its config parsed after the overrides).
struct BatchJob {
  std::string name;           ///< unique in the batch; the output is <out_dir>/<name>.json
  std::string config_file;    ///< the config's path (resolved against the jobs file's folder)
  nlohmann::json overrides;   ///< JSON merge patch applied to the config before parsing (null = none)
  Config config;              ///< the config after the overrides
  std::string config_hash;    ///< config_hash(config): what a resumable output must record
  std::string method = "cobyla";
  std::uint64_t seed = 0;
  int starts = 1;
  StopCriteria stop;
  std::string where;          ///< "FILE: /jobs/3" (for messages)
};

struct Batch {
  std::string file;     ///< the jobs file ("" for a batch built in code, e.g. pareto)
  std::string out_dir;  ///< where the outputs, summary.json and summary.md go
  std::vector<BatchJob> jobs;
};

/// results/batch/<jobs-stem>
std::string default_batch_out_dir(const std::string& jobs_file);

/// Reads and validates a jobs file: unknown keys, methods, missing config files, every config
/// parsed after its overrides and checked for tuning. A problem is a ConfigError
/// `FILE: /json/path: what is wrong (expected ...)`; a config's own error is prefixed by the job
/// (`JOBS: /jobs/2: CONFIG: /tuning/w_chattering: ...`).
Batch load_batch(const std::string& jobs_file);
Batch parse_batch(const nlohmann::json& j, const std::string& file);

/// Builds and validates one job (the config read from `config_file`, `overrides` merged in).
/// `where` prefixes every error ("FILE: /jobs/3"; empty: the config's own message only).
BatchJob make_job(const std::string& config_file, const nlohmann::json& overrides, const std::string& method,
                  std::uint64_t seed, int starts, const StopCriteria& stop, const std::string& name,
                  const std::string& where);

}  // namespace ehs
