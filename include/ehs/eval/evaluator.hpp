#pragma once
/// \file
/// Parallel evaluator: runs batches of (parameter vector, scenario) closed-loop simulations
/// across OpenMP threads, each thread advancing up to kMaxLanes simulations together
/// (sim/lanes.hpp).
///
/// Thread-safety contract: an Evaluator is immutable after construction; every task builds its
/// own compensator and simulation state on its own stack/heap, nothing mutable is shared, and
/// each result lands in its own slot. Reductions (scenario aggregation) run afterwards in a
/// fixed order, so the results are bit-identical for any thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/eval/parameterization.hpp"
#include "ehs/sim/simulator.hpp"

namespace ehs {

/// How per-scenario metrics become one objective value.
struct ObjectiveSpec {
  double w_chattering = 0;         ///< m^2 per V/s
  double w_effort = 0;             ///< m^2 per V^2
  double divergence_penalty = 1;   ///< m^2; a diverged run costs penalty*(2 - t_div/T)
  Aggregate aggregate = Aggregate::mean;
  double cvar_alpha = 0.25;        ///< cvar: mean of the worst ceil(alpha*S) scenarios
};

/// One scenario's cost: mse + w_c*chattering + w_e*effort, or the divergence penalty.
double scenario_cost(const Metrics& m, const ObjectiveSpec& o, double horizon_s);
/// Aggregates per-scenario costs (fixed order; cvar sorts a copy).
double aggregate_costs(std::span<const double> costs, const ObjectiveSpec& o);

/// The replicas of every candidate: replica r runs each scenario with the true and nominal kv
/// scaled by (1 + kv_relative[r]); the candidate's objective is `aggregate` over the replicas'
/// objectives. The default is the nominal loop alone (kv_relative = {0}).
///
/// Why: the FL + paired-rule loops are chaotic (docs/MODEL.md section 8): a 1e-10 change of kv
/// moves their MSE by percents, so minimizing the nominal MSE also selects lucky rounding paths.
/// The median over K loops that differ by ~1e-9 measures the point, not the path.
struct ReplicaSpec {
  std::vector<double> kv_relative{0.0};
  ReplicaAggregate aggregate = ReplicaAggregate::median;
};

/// `spec` with kv scaled by (1 + rel) in the plant and in the controller's nominal model (the
/// precomputed tables do not depend on kv and are kept).
SimSpec perturb_kv(const SimSpec& spec, double rel);

/// The K relative kv perturbations of tuning.replicas = K: replica 0 is the nominal loop (0), the
/// others uniform in [-1e-9, 1e-9], drawn from `seed` (stream 0).
std::vector<double> replica_perturbations(int k, std::uint64_t seed);
/// n further perturbations for reporting (stream 1), none equal to 0 or to any of `used`.
std::vector<double> fresh_perturbations(int n, std::uint64_t seed, const std::vector<double>& used);

/// Median (mean of the middle two for even n), mean or max of `v` (fixed order).
double aggregate_replicas(std::span<const double> v, ReplicaAggregate a);

struct Evaluation {
  double objective = 0;
  std::vector<Metrics> scenarios;  ///< replica 0's per-scenario metrics (the nominal loop by default)
  bool any_diverged = false;       ///< in any scenario of any replica
  std::vector<double> replica_objectives;  ///< one per replica
  std::vector<Metrics> replica_metrics;    ///< per replica: mean_metrics over the scenarios
};

class Evaluator {
 public:
  Evaluator(Parameterization par, std::vector<SimSpec> scenarios, ObjectiveSpec objective, int threads,
            ReplicaSpec replicas = {});

  const Parameterization& parameterization() const { return par_; }
  const std::vector<SimSpec>& scenarios() const { return scenarios_; }
  const ObjectiveSpec& objective() const { return objective_; }
  const ReplicaSpec& replicas() const { return replicas_; }
  int threads() const { return threads_; }

  /// Evaluates every candidate on every scenario, in parallel; result i belongs to xs[i].
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& xs) const;
  Evaluation evaluate(std::span<const double> x) const;
  /// One simulation (thread-safe; used by the Ceres residuals and tests).
  Metrics simulate_one(std::span<const double> x, std::size_t scenario) const;
  /// Metrics of an arbitrary fuzzy section (or none) on every scenario, in parallel; a section
  /// with a reduced `precision` runs on the scalar simulator in that precision (not in lanes).
  std::vector<Metrics> evaluate_spec(const FuzzySpec* f) const;
  /// An arbitrary fuzzy section (or none) on every scenario of every replica, like evaluate(x).
  Evaluation evaluate_replicas(const FuzzySpec* f) const;
  double objective_of(std::span<const Metrics> per_scenario) const;

 private:
  bool lanes_ok() const;
  /// Runs every compensator (null = none) on every replica of every scenario.
  /// `variant` (not null): the compensators run in that precision instead (scalar simulator).
  std::vector<Evaluation> evaluate_comps(const std::vector<const TskCompensator<double>*>& comps,
                                         const CompensatorVariant* variant = nullptr) const;
  Parameterization par_;
  std::vector<SimSpec> scenarios_;
  ObjectiveSpec objective_;
  int threads_;
  ReplicaSpec replicas_;
  std::vector<SimSpec> runs_;  ///< replica r of scenario s at r*S + s (empty: the nominal scenarios_ alone)
};

/// Default thread count: every core OpenMP sees.
int default_threads();

}  // namespace ehs
