#pragma once
/// \file
/// Private to the config: the field list of `scenarios`, which scenarios.cpp parses. A scenario
/// group (`train`, `validation`) has the same keys in both.

#include <vector>

#include "ehs/config/enum_names.hpp"
#include "field_list.hpp"

namespace ehs::fields::scenarios {

inline constexpr NumberField cvar_alpha{"cvar_alpha", "", 0.25, {0.0, 1.0, true, false},
                                        "aggregate cvar: the mean of the worst alpha fraction of the training costs"};
/// sample.count: each scenario is a fully validated config, so 1000 load in about a second (and a
/// robust objective over more closed loops than that is no longer a tuning run).
inline constexpr NumberRange kCount{1.0, 1000.0};
inline constexpr UnsignedField seed{"seed", 0, "an integer in [0, 2^64-1]", "seed of the Latin hypercube"};

inline std::vector<ConfigField> group_rows(const std::string& g, const std::string& what) {
  ConfigField list = row(g + "/list", "array of objects", "", "none",
                         "objects of plant, trajectory or simulation overrides, each with an optional \"name\"",
                         "scenarios given one by one; each key is checked against the resolved config (a misspelt key is "
                         "an error at its own path)",
                         "", "[{\"name\": \"low Ps\", \"plant\": {\"Ps\": 6.2e6}}]");
  list.opaque = true;
  ConfigField ranges = row(g + "/sample/ranges", "object", "", "required in sample",
                           "{\"KEY\": [lo, hi] or \"±P%\"} over numeric plant, trajectory or simulation keys (dotted "
                           "\"plant.kv\" or pointer \"/plant/kv\")",
                           "the ranges of the hypercube; ±P% is of the config's own value", "",
                           "{\"plant.kv\": \"±2%\", \"plant.supply_fluctuation.phase\": [0, 6.283]}");
  ranges.opaque = true;
  return {
      row(g, "array or object", "", "none", "an array of scenarios (as list), or an object {list, sample}", what, "null",
          "{}"),
      list,
      row(g + "/sample", "object", "", "none", "an object {count, seed, ranges}", "seeded Latin-hypercube scenarios", "",
          "{}"),
      row(g + "/sample/count", "number", "", "required in sample", "a whole number in [1, 1000]", "how many scenarios", "",
          "3"),
      unsigned_row(g + "/sample", seed),
      ranges,
  };
}

inline std::vector<ConfigField> rows() {
  const std::string s = "/scenarios";
  std::vector<ConfigField> out = group_rows(s + "/train", "the scenarios the tuning objective aggregates");
  for (ConfigField& f : repeat_under(out, s + "/train", s + "/validation")) {
    if (f.path == s + "/validation") f.doc = "held-out scenarios: reported, never tuned on";
    out.push_back(f);
  }
  out.push_back(row(s + "/include_nominal", "boolean", "", "true", "true or false",
                    "the nominal config is a training scenario too", "true", "true"));
  out.push_back(row(s + "/aggregate", "string", "", "\"mean\"", names_text(kAggregateNames),
                    "how the training scenarios' costs become the objective (max: worst case)", "\"mean\"", "\"cvar\""));
  out.push_back(number_row(s, cvar_alpha));
  return out;
}

}  // namespace ehs::fields::scenarios
