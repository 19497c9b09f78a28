#pragma once
/// \file
/// Private to the config: the field list of `tuning`, which tuning_section.cpp parses (its number
/// keys with fixed defaults read through these rows; the defaults that the profile sets are
/// stated for the built-in profile "study", with "deploy"'s beside them).

#include <limits>
#include <vector>

#include "ehs/config/enum_names.hpp"
#include "ehs/config/tuning_spec.hpp"
#include "field_list.hpp"

namespace ehs::fields::tuning {

namespace bounds {
inline constexpr NumberField max_center_e{"max_center_e", "m", 0.0, NumberRange::non_negative(),
                                          "bound of the outermost centre of e (0 = 4x the start set's outermost)"};
inline constexpr NumberField max_center_de{"max_center_de", "m/s", 0.0, NumberRange::non_negative(),
                                           "bound of the outermost centre of e' (0 = 4x the start set's outermost)"};
inline constexpr NumberField max_output{"max_output", "as outputs", 0.0, NumberRange::non_negative(),
                                        "bound of |D| (0 = 4x the start set's largest)"};
inline constexpr NumberField min_gap_fraction{"min_gap_fraction", "", 0.002, {0.0, 0.5, true, true},
                                              "smallest gap between neighbouring centres, as a fraction of the bound"};
}  // namespace bounds

inline constexpr NumberField w_chattering{"w_chattering", "m^2 per V/s", 0.0, NumberRange::non_negative(),
                                          "objective weight on chattering (NLopt methods)"};
inline constexpr NumberField w_effort{"w_effort", "m^2 per V^2", 0.0, NumberRange::non_negative(),
                                      "objective weight on effort (NLopt methods)"};
inline constexpr NumberField divergence_penalty{"divergence_penalty", "m^2", 1.0, NumberRange::positive(),
                                                "objective of a diverged run: penalty (2 - t_div/T)"};

namespace ceres {
inline constexpr NumberField first_horizon_s{"first_horizon_s", "s", TuningSpec::kCeresFirstHorizonS, NumberRange::positive(),
                                             "the first stage's horizon"};
inline constexpr NumberField factor{"factor", "", TuningSpec::kCeresHorizonFactor,
                                    {1.0, std::numeric_limits<double>::infinity(), true, false},
                                    "each next stage's horizon is this many times longer, up to the full horizon"};
}  // namespace ceres

inline std::vector<ConfigField> rows() {
  const std::string t = "/tuning";
  const std::string limit_values =
      "a number > 0, \"reference\" (the reference set's value on the same scenarios and replicas), \"start\", "
      "{\"reference\": F} or {\"start\": F} (F > 0 times it), or false (no limit)";
  auto limit = [&](const std::string& key, const std::string& unit, const std::string& doc, const std::string& deploy,
                   const std::string& example) {
    ConfigField r = row(t + "/constraints/" + key, "number, string, object or false", unit, "none" + deploy, limit_values,
                        doc, "false", example);
    r.opaque = true;
    return r;
  };
  return {
      row(t + "/profile", "string", "", "\"study\"", names_text(kTuningProfileNames),
          "the defaults of the keys below that the section leaves out (study: as listed; deploy: the settings of "
          "results/deploy, given beside each key); expanded at parse time and not written back",
          "\"study\""),
      row(t + "/free", "array of strings", "", "all three", "a non-empty array of \"centers_e\", \"centers_de\", \"outputs\"",
          "the groups of the fuzzy section that are tuned", "[\"centers_e\", \"centers_de\", \"outputs\"]",
          "[\"centers_e\", \"outputs\"]"),
      row(t + "/symmetry", "string", "", "\"odd\"; deploy: \"free\"", "`\"odd\"`, `\"free\"`",
          "odd: c_-k = -c_k, D_-k = -D_k, the middle centre at 0; free: every value on its own", "\"odd\"", "\"free\""),
      row(t + "/bounds", "object", "", "4x the start set", "an object", "the search box", "{}"),
      number_row(t + "/bounds", bounds::max_center_e),
      number_row(t + "/bounds", bounds::max_center_de),
      number_row(t + "/bounds", bounds::max_output),
      number_row(t + "/bounds", bounds::min_gap_fraction),
      row(t + "/order_constraints", "boolean", "", "false", "true or false",
          "COBYLA/ISRES: hold the outermost centre below its bound as an inequality constraint", "false", "true"),
      number_row(t, w_chattering),
      number_row(t, w_effort),
      number_row(t, divergence_penalty),
      row(t + "/constraints", "object or false", "", "none; deploy: chattering_max and effort_max",
          "an object of the limits below, or false (none, also the profile's)",
          "inequality constraints on the tuned point (mean over the training scenarios, aggregated over the replicas)",
          "false", "{}"),
      limit("chattering_max", "V/s", "limit on the chattering", "; deploy: \"reference\" (\"start\" without a reference)",
            "{\"start\": 1.5}"),
      limit("effort_max", "V^2", "limit on the control effort", "; deploy: {\"reference\": 1.1} ({\"start\": 1.1} without one)",
            "\"start\""),
      limit("max_abs_e_max", "m", "limit on max |e|", "", "0.5"),
      row(t + "/replicas", "integer", "", "1; deploy: 8 with paired rules, 1 with grid rules", "an integer from 1 to 64",
          "K: each candidate runs the nominal loop and K-1 copies with kv scaled by 1 + d, |d| <= 1e-9 (seeded); the "
          "objective aggregates the K",
          "1", "8"),
      row(t + "/continuation", "integer", "", "0; deploy: 6 for FL with paired rules", "0 (off), or 2 to 100 levels (needs chattering_max)",
          "reach the chattering limit through N-1 warm-started constrained searches from the uncompensated loop", "0",
          "0"),
      row(t + "/replica_aggregate", "string", "", "\"median\"", names_text(kReplicaAggregateNames),
          "how the K replicas of a candidate become one value (objective and constrained values)", "\"median\"", "\"mean\""),
      row(t + "/ceres_continuation", "boolean or object", "", "true (2 s, x2)", "true, false, or an object {first_horizon_s, factor}",
          "Ceres methods: solve on s, s f, s f^2, ... seconds, then the full horizon, each stage from the last one's "
          "optimum, after a plain full-horizon solve; false: plain Ceres",
          "true", "{}"),
      number_row(t + "/ceres_continuation", ceres::first_horizon_s),
      number_row(t + "/ceres_continuation", ceres::factor),
  };
}

}  // namespace ehs::fields::tuning
