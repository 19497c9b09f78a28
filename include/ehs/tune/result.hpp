#pragma once
/// \file
/// The tuned result as a type (after Ceres' Solver::Summary): what tune() found, measured on
/// the training scenarios, the replicas, fresh kv perturbations and the held-out scenarios.
/// to_json() writes the tuned-result JSON (README "Tuned JSON"), from_json() reads it back,
/// including results written before a section existed (the optional members).
///
/// A number that is not finite is written as null and read back as NaN (members marked "null").

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/optimizers/problem.hpp"
#include "ehs/sim/metrics.hpp"
#include "ehs/tune/ceres_search.hpp"
#include "ehs/tune/sensitivity.hpp"

namespace ehs {

/// One scenario's metrics (written only when there are several scenarios).
struct ScenarioMetrics {
  std::string name;
  Metrics metrics;
};

/// A fuzzy set (or none) on the training or the held-out scenarios: "start", "tuned",
/// "uncompensated", "reference" and the same under "validation".
struct PointResult {
  double objective = 0;                      ///< the replicas' aggregate when replicated; null
  std::optional<double> objective_nominal;   ///< replica 0's objective (replicated runs); null
  Metrics metrics;                           ///< mean over the scenarios
  std::vector<ScenarioMetrics> scenarios;    ///< per scenario, when there are several
  std::optional<FuzzySpec> fuzzy;            ///< reference: the set; start: the set the search started from
  // "tuned" of the training scenarios only:
  std::optional<bool> all_diverged;
  std::optional<double> improvement_vs_start;  ///< 1 - mse_tuned / mse_start
  std::optional<double> ratio_to_reference;    ///< mse_tuned / mse_reference
};

/// Median, min, max and the values of one quantity over replicas or perturbations (null).
struct Spread {
  double median = 0, min = 0, max = 0;
  std::vector<double> values;
};

/// A set on kv perturbations: objective, mse (m^2), chattering (V/s), effort (V^2), max |e| (m).
struct PerturbedPoint {
  Spread objective, mse, chattering, effort, max_abs_e;
  bool any_diverged = false;
};

struct ReplicaSummary {
  int count = 1;
  ReplicaAggregate aggregate = ReplicaAggregate::median;
  std::vector<double> kv_relative;
  PerturbedPoint tuned;
};

/// One metric constraint at one point: value, margin = limit - value (both null), holds.
struct ConstraintAt {
  double value = 0, margin = 0;
  bool holds = true;
};
struct ConstraintItem {
  std::string name;  ///< "chattering_max", "effort_max", "max_abs_e_max"
  double limit = 0;
  ConstraintLimit::Basis basis = ConstraintLimit::Basis::value;
  double factor = 1;  ///< the config's factor (1 for a plain value)
  ConstraintAt start, tuned;
  std::optional<ConstraintAt> reference;
};
struct ConstraintSummary {
  bool feasible = true;
  double relative_tolerance = 1e-9;
  std::vector<ConstraintItem> items;
};

struct FreshPerturbations {
  int count = 0;
  std::vector<double> kv_relative;
  PerturbedPoint tuned, start;
  std::optional<PerturbedPoint> reference;
  std::optional<double> tuned_ratio_to_reference;  ///< median mse tuned / reference
  std::optional<double> median_vs_nominal;         ///< median mse / nominal mse - 1
};

struct ValidationSummary {
  PointResult start, tuned, uncompensated;
  std::optional<PointResult> reference;
  double generalization_gap = 0;  ///< held-out minus training objective of the tuned point
};

struct ParameterResult {
  std::string name;
  double lower = 0, upper = 0, start = 0, tuned = 0;
};

struct StartRun {
  std::size_t start = 0;  ///< index into the start points
  double objective = 0;
  long evaluations = 0;
  std::string stop_reason;
};

struct ContinuationStep {
  double level = 0;             ///< chattering limit, V/s
  double mse = 0, chattering = 0;  ///< null
  bool feasible = true;
  long evaluations = 0;
};
struct ContinuationSummary {
  int levels = 0;
  double uncompensated_chattering = 0;
  std::vector<ContinuationStep> steps;
  /// When the chain ended above the start set and the start set satisfies the limits (a small
  /// budget): the last level searched again from the start set; `from_start_returned` = that
  /// search's point is the result (it was better), so a chain is never worse than a feasible start.
  std::optional<ContinuationStep> from_start;
  bool from_start_returned = false;
};

/// tuning.ceres_continuation as run: the stages of the best start (horizon, full-horizon
/// objective of its optimum, evaluations).
struct CeresContinuationSummary {
  double first_horizon_s = 0, factor = 0;
  std::vector<CeresStage> stages;
};

struct TuneResult {
  std::string tool_name = "ehstune", tool_version;
  bool complete = true;  ///< false when the progress callback stopped the search
  std::string method;
  std::uint64_t seed = 0;
  int threads = 0;
  int starts = 1;
  StopCriteria stop;
  std::string config_file;
  std::string config_hash;
  /// The resolved config with the tuned fuzzy set, as to_json(Config) wrote it: kept as the
  /// document so results written by an older config writer read back unchanged (config()).
  nlohmann::json config;
  PointResult start, tuned, uncompensated;
  std::optional<PointResult> reference;
  std::optional<ReplicaSummary> replicas;
  std::optional<ConstraintSummary> constraints;  ///< also the top-level "feasible"
  std::optional<FreshPerturbations> fresh_perturbations;
  std::optional<ValidationSummary> validation;
  std::vector<ParameterResult> parameters;
  long evaluations = 0;
  std::vector<StartRun> per_start;
  std::string stop_reason;
  std::vector<HistoryPoint> history;  ///< best-so-far of the winning start
  KvSensitivity sensitivity;
  std::optional<ContinuationSummary> continuation;
  std::optional<CeresContinuationSummary> ceres_continuation;
  double wall_time_s = 0;

  bool feasible() const { return !constraints || constraints->feasible; }
  /// The config (with the tuned set) parsed; ConfigError if it does not validate.
  Config parsed_config() const;
  /// The set the search started from: "start.fuzzy" when written, else rebuilt as for results
  /// written before it was (see start_set()).
  std::optional<FuzzySpec> start_fuzzy(const std::string& result_file = "", std::string* how = nullptr) const;
  /// One paragraph, what `ehstune tune` prints: "cobyla: done, MSE 1e-06 -> 5e-07 (50.00 %
  /// better), chattering ... V/s, N evaluations, T s".
  std::string brief_report() const;
};

nlohmann::json to_json(const TuneResult& r);
/// Reads a tuned-result document; ConfigError naming `file` when it is not one.
TuneResult tune_result_from_json(const nlohmann::json& j, const std::string& file = "");
/// nlohmann's ADL hooks: `nlohmann::json j = tune(c, o);` writes the document,
/// `j.get<TuneResult>()` reads it (tune_result_from_json without a file name).
void to_json(nlohmann::json& j, const TuneResult& r);
void from_json(const nlohmann::json& j, TuneResult& r);

/// THE test for "is this a tuned result?": an object with "tool", "config" and a "tuned" point
/// with its metrics.
bool is_tuned_result(const nlohmann::json& j);

/// The start set of a result written without "start.fuzzy": the tuned config's fuzzy section
/// with the recorded start values of the free parameters put back, or, when it still holds
/// that start, the config file the tuning started from ("config_file", looked up as given and
/// in every folder above `result_file`). `how` says which. nullopt when neither works.
std::optional<FuzzySpec> rebuild_start_set(const TuneResult& r, const std::string& result_file, std::string* how);

}  // namespace ehs
