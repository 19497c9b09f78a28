#pragma once
/// \file
/// The JSON configuration: every key, its unit and its default are listed in
/// docs/reference/config.md (generated from the field lists of src/config/*_fields.hpp).
/// Loading validates everything before any work starts; a problem is a
/// ConfigError whose message is one line `FILE: /json/path: what is wrong (expected ...)`.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/enum_names.hpp"
#include "ehs/config/fuzzy_spec.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/config/json_text.hpp"
#include "ehs/config/presets.hpp"
#include "ehs/config/scenarios.hpp"
#include "ehs/config/tuning_spec.hpp"
#include "ehs/sim/simulator.hpp"

namespace ehs {

/// A scenario resolved to a simulation spec.
struct NamedSpec {
  std::string name;
  SimSpec spec;
};

struct Config {
  std::string file;                   ///< where it was read from (for messages)
  std::string root;                   ///< JSON path of the config in that file ("/config" in a tuned result)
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

/// The resolved config that scenarios vary: to_json(c) without its "scenarios" section.
nlohmann::json scenario_base(const Config& c);
/// The simulation spec of `resolved_base` with `overrides` merged in, validated like a whole
/// config; errors read "FILE: PATH/json/path: ..." (PATH locates the scenario).
SimSpec scenario_spec(const nlohmann::json& resolved_base, const nlohmann::json& overrides, const std::string& file,
                      const std::string& path);

/// The complete resolved config (every default filled in); parse_config(to_json(c)) == c.
nlohmann::json to_json(const Config& c);

}  // namespace ehs
