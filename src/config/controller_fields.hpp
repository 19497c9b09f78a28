#pragma once
/// \file
/// Private to the config: the field list of `controller`, which controller_section.cpp parses
/// (its number keys read through these rows).

#include <vector>

#include "ehs/config/enum_names.hpp"
#include "field_list.hpp"

namespace ehs::fields::controller {

inline constexpr NumberField lambda{"lambda", "1/s", 6.0, NumberRange::positive(),
                                    "FL: the error dynamics (p + lambda)^3; SM: s = e'' + 2 lambda e' + lambda^2 e "
                                    "(lambda^3 must stay finite)"};
inline constexpr NumberField K{"K", "m/s^3", 1000.0, NumberRange::non_negative(), "SM: the sliding gain"};
inline constexpr NumberField phi{"phi", "m/s^2", 8.0, NumberRange::positive(), "SM: the boundary layer of sat(s/phi)"};
inline constexpr NumberRange kGain = NumberRange::positive();

inline std::vector<ConfigField> rows() {
  const std::string c = "/controller";
  return {
      row(c + "/type", "string", "", "required", names_text(kControllerTypeNames),
          "feedback linearization (fl) or sliding mode (sm)", "", "\"fl\""),
      number_row(c, lambda),
      row(c + "/switching", "string", "", "\"sat\"", names_text(kSwitchingNames),
          "SM: sign(s), or the boundary layer sat(s/phi)", "\"sat\""),
      number_row(c, K),
      number_row(c, phi),
      row(c + "/gains", "object", "", "from lambda: k0 = lambda^3, k1 = 3 lambda^2, k2 = 3 lambda", "an object {k0, k1, k2}",
          "FL: explicit gains of p^3 + k2 p^2 + k1 p + k0 (Hurwitz: k2 k1 > k0)", "", "{}"),
      row(c + "/gains/k0", "number", "1/s^3", "required in gains", range_text(kGain), "FL gain on e", "", "216"),
      row(c + "/gains/k1", "number", "1/s^2", "required in gains", range_text(kGain), "FL gain on e'", "", "108"),
      row(c + "/gains/k2", "number", "1/s", "required in gains", range_text(kGain), "FL gain on e''", "", "18"),
  };
}

}  // namespace ehs::fields::controller
