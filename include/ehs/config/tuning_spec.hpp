#pragma once
/// \file
/// The config's tuning section as data (docs/configuration.md): what is free, the bounds, the
/// objective weights, the constraints and the replicas.

namespace ehs {

/// How the K replicas of a candidate become one value (`tuning.replica_aggregate`).
enum class ReplicaAggregate { median, mean, max };

/// `tuning.profile`: the defaults of the keys a config leaves out. `study` (the default): the
/// unconstrained tuning of the study's comparison (odd symmetry, no constraints, 1 replica);
/// `deploy`: the settings measured best for a compensator to deploy (results/deploy/README.md):
/// free symmetry, chattering <= the reference set's (or the start's, without a reference) and
/// effort <= 1.1x, 8 kv replicas for paired rules, continuation 6 for FL + paired rules. Only the
/// expanded keys are written back (tuning_json), so a resolved config reads the same without it.
enum class TuningProfile { study, deploy };

/// A limit of a tuning constraint (`tuning.constraints`): a value in the metric's unit, or a
/// factor times the same measure of the reference (the study's heuristic set) or of the start,
/// on the same scenarios and replicas.
struct ConstraintLimit {
  enum class Basis { none, value, reference, start };
  Basis basis = Basis::none;  ///< none = no constraint
  double value = 0;           ///< the limit (value) or the factor (reference, start)
  bool set() const { return basis != Basis::none; }
};

/// Tuning section (docs/configuration.md). Parsed and validated with the rest of the config.
struct TuningSpec {
  TuningProfile profile = TuningProfile::study;  ///< where the defaults came from (not written back)
  bool limits_from_profile = false;    ///< a constraint limit is the profile's (for messages only)
  bool replicas_from_profile = false;  ///< the replica count is the profile's (for messages only)
  bool free_centers_e = true, free_centers_de = true, free_outputs = true;
  bool odd = true;                 ///< symmetry "odd" (else "free")
  double max_center_e = 0;         ///< bound of the outermost e centre (0 = 4x the start's)
  double max_center_de = 0;        ///< bound of the outermost e' centre (0 = 4x the start's)
  double max_output = 0;           ///< |D| bound (0 = 4x the start's largest |D|)
  double min_gap_fraction = 0.002; ///< minimum gap between neighbouring centres, fraction of the bound
  bool order_constraints = false;  ///< explicit ordering constraints for COBYLA/ISRES
  double w_chattering = 0;         ///< objective weight on chattering (m^2 per V/s)
  double w_effort = 0;             ///< objective weight on effort (m^2 per V^2)
  double divergence_penalty = 1.0; ///< objective of a diverged simulation, m^2 (plus the unrun fraction)
  /// Inequality constraints on the tuned point (mean over the training scenarios, aggregated
  /// over the replicas like the objective): chattering (V/s), effort (V^2), max |e| (m).
  ConstraintLimit chattering_max, effort_max, max_abs_e_max;
  int replicas = 1;                ///< K: the nominal loop plus K-1 copies with kv perturbed by ~1e-9
  int continuation = 0;            ///< N >= 2: reach chattering_max through N-1 warm-started levels from the uncompensated loop
  ReplicaAggregate replica_aggregate = ReplicaAggregate::median;
  /// Horizon continuation of the Ceres methods (`tuning.ceres_continuation`): solve on
  /// first_horizon_s, then on horizons `factor` times longer, up to the simulation horizon, each
  /// stage warm-started from the last (see ceres_continuation()). first_horizon_s = 0: off.
  double ceres_first_horizon_s = kCeresFirstHorizonS;
  double ceres_horizon_factor = kCeresHorizonFactor;
  static constexpr double kCeresFirstHorizonS = 2.0, kCeresHorizonFactor = 2.0;
  bool has_constraints() const { return chattering_max.set() || effort_max.set() || max_abs_e_max.set(); }
};

}  // namespace ehs
