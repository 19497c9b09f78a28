#pragma once
/// \file
/// Tuning: searches the free MF centres and rule outputs of a config's fuzzy section with an
/// NLopt or Ceres method, from the config's own fuzzy section, and reports the result as a
/// TuneResult (to_json: the tuned-result JSON, README "Tuned JSON").

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/optimizers/problem.hpp"
#include "ehs/tune/methods.hpp"
#include "ehs/tune/result.hpp"
#include "ehs/tune/start_points.hpp"

namespace ehs {

/// One metric constraint of tuning.constraints, resolved to a limit: value(x) <= limit, where
/// value is the metric's mean over the training scenarios (max |e|: the maximum), aggregated
/// over the replicas like the objective.
struct MetricConstraint {
  enum class Metric { chattering, effort, max_abs_e };
  Metric metric = Metric::chattering;
  double limit = 0;
  const char* name() const;  ///< "chattering_max", "effort_max", "max_abs_e_max"
  /// The constrained value of an evaluation (infinity when a replica diverged).
  double value(const Evaluation& e, ReplicaAggregate a) const;
  /// c = (value - limit) / limit: <= 0 when it holds; 1e3 when the value is not finite.
  double normalized(const Evaluation& e, ReplicaAggregate a) const;
};

/// The tuning objective as a plain value type (satisfies JointProblem). Constraints: the
/// parameterization's outermost-centre constraints (with `order`), then the metric constraints,
/// which are required(): every method must honour them. A problem shares ownership of its
/// evaluator (immutable, so copies may call it from several threads): it never dangles.
class TuningProblem {
 public:
  explicit TuningProblem(std::shared_ptr<const Evaluator> ev, bool order = true,
                         std::vector<MetricConstraint> metric = {})
      : ev_(std::move(ev)), order_(order), metric_(std::move(metric)) {}
  /// Owns a copy of `ev`.
  explicit TuningProblem(const Evaluator& ev, bool order = true, std::vector<MetricConstraint> metric = {})
      : TuningProblem(std::make_shared<const Evaluator>(ev), order, std::move(metric)) {}
  std::size_t dim() const { return ev_->parameterization().dim(); }
  std::vector<double> lower() const { return ev_->parameterization().lower(); }
  std::vector<double> upper() const { return ev_->parameterization().upper(); }
  double fitness(std::span<const double> x) const { return ev_->evaluate(x).objective; }
  std::size_t num_constraints() const {
    return (order_ ? ev_->parameterization().num_constraints() : 0) + metric_.size();
  }
  void constraints(std::span<const double> x, std::span<double> c) const;
  double fitness_and_constraints(std::span<const double> x, std::span<double> c) const;
  bool required() const { return !metric_.empty(); }

 private:
  std::shared_ptr<const Evaluator> ev_;
  bool order_;
  std::vector<MetricConstraint> metric_;
};

struct TuneOptions {
  std::string method = "cobyla";
  std::uint64_t seed = 0;
  int threads = 0;  ///< 0 = every core
  int starts = 1;
  StopCriteria stop;
  /// Called with (evaluations, best objective); return false to stop early (SIGINT).
  ProgressFn progress;
  /// Start the search here instead of at the config's fuzzy section (which still sets the bounds
  /// and is reported as the start). Used by the continuation and the epsilon front.
  std::optional<FuzzySpec> warm_start;

  /// "" and true when the options can run; else false and *error says which one is wrong
  /// ("--starts: is 0 (expected an integer >= 1)"): a known method, starts >= 1, threads 0
  /// (every core) to kMaxThreads, max_evals >= 1, tolerances and the time limit finite and >= 0.
  bool is_valid(std::string* error) const;
};

/// Training scenarios of a config (the nominal spec alone when it lists none).
std::vector<SimSpec> training_scenarios(const Config& c);
/// Held-out scenarios (possibly none).
std::vector<SimSpec> validation_scenarios(const Config& c);
/// The objective (weights, penalty, aggregate) a config asks for.
ObjectiveSpec objective_spec(const Config& c);

/// The replicas a config asks for (tuning.replicas, tuning.replica_aggregate), drawn from `seed`.
ReplicaSpec replica_spec(const Config& c, std::uint64_t seed);
/// tuning.constraints resolved to limits ("reference" and "start" measured with `ev`, i.e. on
/// its scenarios and replicas). Throws ConfigError when such a basis diverges.
std::vector<MetricConstraint> resolve_constraints(const Config& c, const Evaluator& ev);
/// Number of fresh kv perturbations every tuned result is re-evaluated on.
inline constexpr int kFreshPerturbations = 16;

/// The checks tune() makes before any work: a fuzzy section to start from, a known method, and
/// for the Ceres methods a pure least-squares objective (no chattering/effort weight, mean
/// aggregate); the parameterization's bounds. Throws ConfigError.
void check_tunable(const Config& c, const std::string& method);

/// Runs the tuning (complete = false when the progress callback stopped it). Throws ConfigError
/// for invalid options (TuneOptions::is_valid) or a config that cannot be tuned, before any work.
/// `nlohmann::json doc = tune(c, o);` (or to_json) gives the tuned-result document.
TuneResult tune(const Config& c, const TuneOptions& o);

/// "" for a feasible result (or one without constraints), else what does not hold at the
/// returned point, e.g. "no feasible point found (chattering_max 10 V/s, the least infeasible
/// point found has 52.3 V/s)".
std::string infeasibility(const nlohmann::json& result);

/// FNV-1a 64 of the resolved config, hex.
std::string config_hash(const Config& c);

}  // namespace ehs
