#pragma once
/// \file
/// Private to the config: the field list of a fuzzy section (`fuzzy`, and `reference`, which has
/// the same keys), which fuzzy_section.cpp parses.

#include <nlohmann/json.hpp>
#include <vector>

#include "ehs/config/enum_names.hpp"
#include "ehs/config/presets.hpp"
#include "field_list.hpp"

namespace ehs::fields::fuzzy {

/// At most this many centres per input.
inline constexpr std::size_t kMaxCenters = 1000;

inline std::vector<ConfigField> rows(const std::string& f) {
  const MfSets fl = paper::equal_sets(ControllerType::fl);
  const std::string centres = "strictly increasing, 2 to " + std::to_string(kMaxCenters) + " finite numbers";
  return {
      row(f + "/rules", "string", "", "\"paired\"", names_text(kRuleBaseNames),
          "paired: rule r is (e is E_r and e' is dE_r), N rules; grid: every combination, N_e x N_de rules", "\"paired\"",
          "\"paired\""),
      row(f + "/tnorm", "string", "", "\"product\"", names_text(kTNormNames), "the AND of a rule's two memberships",
          "\"product\"", "\"min\""),
      row(f + "/centers_e", "array of numbers", "m", "the study's equal set of the controller", centres,
          "centres of the triangular membership functions of e", "", nlohmann::json(fl.centers_e).dump()),
      row(f + "/centers_de", "array of numbers", "m/s", "the study's equal set of the controller",
          centres + " (paired: as many as centers_e)", "centres of the membership functions of e'", "",
          nlohmann::json(fl.centers_de).dump()),
      row(f + "/outputs", "array (of numbers, or of rows)", "V (FL), m/s^3 (SM)", "the study's rule outputs D",
          "paired: N numbers; grid: an N_e x N_de table, or N numbers expanded D[i][j] = D[clamp(i + j - (N-1)/2)]",
          "the zero-order rule outputs D_r", "", nlohmann::json(fl.outputs).dump()),
      row(f + "/precision", "string", "", "\"double\"", names_text(kPrecisionNames),
          "evaluate the compensator as the exported C of that precision does (simulate, sweep, Dakota; tuning refuses "
          "a reduced precision)",
          "\"double\"", "\"float\""),
  };
}

}  // namespace ehs::fields::fuzzy
