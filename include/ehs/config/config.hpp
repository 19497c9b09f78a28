#pragma once
/// \file
/// The JSON configuration: every key, its unit and its default are listed in README.md
/// ("Config format"). Loading validates everything before any work starts; a problem is a
/// ConfigError whose message is one line `FILE: /json/path: what is wrong (expected ...)`.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/json_reader.hpp"
#include "ehs/config/presets.hpp"
#include "ehs/config/scenarios.hpp"
#include "ehs/fuzzy/tsk.hpp"
#include "ehs/sim/simulator.hpp"

namespace ehs {

/// The fuzzy section as data (double). `outputs` holds N values (paired, or grid with the
/// diagonal expansion) or, when `table` is true, N_e*N_de values row-major (grid only).
struct FuzzySpec {
  RuleBase rules = RuleBase::paired;
  TNorm tnorm = TNorm::product;
  std::vector<double> centers_e, centers_de, outputs;
  bool table = false;

  /// The outputs in the form the compensator uses (grid 1-D vectors expanded diagonally).
  std::vector<double> rule_outputs() const;
  TskCompensator<double> make() const;
};

/// A limit of a tuning constraint (`tuning.constraints`): a value in the metric's unit, or a
/// factor times the same measure of the reference (the study's heuristic set) or of the start,
/// on the same scenarios and replicas.
struct ConstraintLimit {
  enum class Basis { none, value, reference, start };
  Basis basis = Basis::none;  ///< none = no constraint
  double value = 0;           ///< the limit (value) or the factor (reference, start)
  bool set() const { return basis != Basis::none; }
};

/// How the K replicas of a candidate become one value (`tuning.replica_aggregate`).
enum class ReplicaAggregate { median, mean, max };

/// Tuning section (see README "tuning"). Parsed and validated with the rest of the config.
struct TuningSpec {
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
  bool has_constraints() const { return chattering_max.set() || effort_max.set() || max_abs_e_max.set(); }
};

/// A scenario resolved to a simulation spec.
struct NamedSpec {
  std::string name;
  SimSpec spec;
};

struct Config {
  std::string file;                   ///< where it was read from (for messages)
  std::string name;                   ///< optional display name
  SimSpec spec;                       ///< plant, model, controller, trajectory, simulation
  std::optional<FuzzySpec> fuzzy;     ///< absent = no compensation
  std::optional<FuzzySpec> reference; ///< the study's hand-made ("heuristic") set, for reports
  TuningSpec tuning;
  nlohmann::json scenarios_json;      ///< the "scenarios" section as written (null = none)
  ScenarioSet scenarios;              ///< parsed scenarios
  std::vector<NamedSpec> train;       ///< training scenarios (the nominal config alone by default)
  std::vector<NamedSpec> validation;  ///< held-out scenarios (may be empty)
};

/// Parses and validates a config (or a tuned-result JSON, whose "config" member is used).
Config parse_config(const nlohmann::json& j, const std::string& file);
/// Reads FILE; unreadable files and JSON syntax errors are ConfigErrors too.
Config load_config(const std::string& file);
/// Reads and parses FILE as JSON (ConfigError on failure).
nlohmann::json read_json_file(const std::string& file);
/// Parses `text` (the contents of FILE) as JSON; a syntax error or a number overflow (1e999) is
/// a ConfigError naming the JSON pointer where it occurred.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

/// The resolved config that scenarios vary: to_json(c) without its "scenarios" section.
nlohmann::json scenario_base(const Config& c);
/// The simulation spec of `resolved_base` with `overrides` merged in, validated like a whole
/// config; errors read "FILE: PATH/json/path: ..." (PATH locates the scenario).
SimSpec scenario_spec(const nlohmann::json& resolved_base, const nlohmann::json& overrides, const std::string& file,
                      const std::string& path);

/// The complete resolved config (every default filled in); parse_config(to_json(c)) == c.
nlohmann::json to_json(const Config& c);
nlohmann::json to_json(const FuzzySpec& f);
/// Reads a fuzzy section (exposed for the tuner and tests). `ctrl` picks default sets.
FuzzySpec parse_fuzzy(JsonReader r, ControllerType ctrl);

const char* name_of(ControllerType t);
const char* name_of(Switching s);
const char* name_of(RuleBase r);
const char* name_of(TNorm t);
const char* name_of(FluctuationProfile p);
const char* name_of(ReplicaAggregate a);

}  // namespace ehs
