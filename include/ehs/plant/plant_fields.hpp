#pragma once
/// \file
/// The scalar plant parameters as one table: JSON key in the config's "plant" section, member of
/// PlantParams, unit, the physical range the config parser accepts, whether the term is one of
/// the optional terms of real rigs (written by to_json only when the plant uses one, so the
/// study's configs and their hashes stay as they were), and whether `ehstune identify --free`
/// may fit it. The parser and to_json iterate it: a new scalar plant term is one row here (plus
/// its formula in plant.hpp). The dead-zone and supply-fluctuation sub-objects are read apart.

#include <array>
#include <limits>

#include "ehs/core/number_range.hpp"
#include "ehs/plant/plant.hpp"

namespace ehs {

struct PlantField {
  const char* name;            ///< key in "plant"
  double PlantParams::*member;
  const char* unit;            ///< "" for a dimensionless parameter
  NumberRange range;           ///< what the config accepts
  bool optional_term;          ///< off by default; written only when the plant uses an optional term
  bool identifiable;           ///< `ehstune identify --free` may fit it
};

/// In the order the parser reads them (an error names the first bad one): the study's
/// parameters, then (after dead_zone and supply_fluctuation) the optional terms.
inline constexpr std::array<PlantField, 16> kPlantFields{{
    {"Mt", &PlantParams::Mt, "kg", NumberRange::positive(), false, true},
    {"Vt", &PlantParams::Vt, "m^3", NumberRange::positive(), false, true},
    {"Ap", &PlantParams::Ap, "m^2", NumberRange::positive(), false, true},
    {"Ks", &PlantParams::Ks, "N/m", NumberRange::non_negative(), false, true},
    {"Bt", &PlantParams::Bt, "N s/m", NumberRange::non_negative(), false, true},
    {"beta", &PlantParams::beta, "Pa", NumberRange::positive(), false, true},
    {"Ctp", &PlantParams::Ctp, "m^3/(s Pa)", NumberRange::non_negative(), false, true},
    {"Cd", &PlantParams::Cd, "", NumberRange::positive(), false, true},
    {"w", &PlantParams::w, "m", NumberRange::positive(), false, true},
    {"rho", &PlantParams::rho, "kg/m^3", NumberRange::positive(), false, false},
    {"Ps", &PlantParams::Ps, "Pa", NumberRange::positive(), false, false},
    {"kv", &PlantParams::kv, "m/V", NumberRange::positive(), false, true},
    {"u_max", &PlantParams::u_max, "V", NumberRange::positive(), false, false},
    {"valve_time_constant_s", &PlantParams::valve_time_constant_s, "s", {0.0, 10.0, false, false}, true, true},
    {"coulomb_friction_N", &PlantParams::coulomb_friction_N, "N", {0.0, 1e9, false, false}, true, true},
    {"coulomb_friction_width_mps", &PlantParams::coulomb_friction_width_mps, "m/s", {0.0, 1e3, true, false}, true, false},
}};

/// True when to_json writes the optional terms (a plant using one, or a non-default width).
inline bool writes_optional_terms(const PlantParams& p) {
  return !standard_plant(p) || p.coulomb_friction_width_mps != PlantParams{}.coulomb_friction_width_mps;
}

}  // namespace ehs
