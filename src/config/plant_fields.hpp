#pragma once
/// \file
/// Private to the config: the field list of `plant`, which plant_section.cpp parses. The scalar
/// parameters are `BasicPlantParams::zip_fields` (plant/plant.hpp: name, unit, accepted range,
/// group; the default is the member's initializer); this file adds the one-line doc of each row,
/// and the rows of the supply fluctuation, which the parser reads apart.

#include <stdexcept>
#include <string>
#include <vector>

#include "ehs/config/enum_names.hpp"
#include "ehs/plant/plant.hpp"
#include "field_list.hpp"

namespace ehs::fields {

struct PlantDoc {
  const char* name;  ///< PlantField::name
  const char* doc;
};

/// One line per row of BasicPlantParams::zip_fields (the test holds the two lists equal).
inline constexpr PlantDoc kPlantDocs[] = {
    {"Mt", "total moving mass"},
    {"Vt", "total actuator volume"},
    {"Ap", "piston area"},
    {"Ks", "load spring"},
    {"Bt", "viscous friction"},
    {"beta", "effective bulk modulus"},
    {"Ctp", "total leakage coefficient"},
    {"Cd", "discharge coefficient"},
    {"w", "orifice area gradient"},
    {"rho", "oil density"},
    {"Ps", "nominal supply pressure Ps_hat (the controller's model uses it)"},
    {"kv", "valve gain"},
    {"u_max", "voltage limit of the valve command"},
    {"dead_zone.delta_l", "left break point of the valve dead zone (delta_l <= delta_r)"},
    {"dead_zone.delta_r", "right break point of the valve dead zone"},
    {"dead_zone.m_l", "left slope of the dead zone"},
    {"dead_zone.m_r", "right slope of the dead zone"},
    {"valve_time_constant_s",
     "first-order valve: the spool follows sat(u) with this time constant and the dead zone acts on the spool "
     "(0 = the study's ideal valve, else at least simulation.dt)"},
    {"coulomb_friction_N", "Coulomb friction Fc tanh(x'/wf) in the force balance (0 = none, the study's plant)"},
    {"coulomb_friction_width_mps",
     "smoothing width wf of the Coulomb term, of the order of a Stribeck velocity (keeps the model differentiable "
     "for identify)"},
};

namespace supply {
inline constexpr NumberField amplitude{"amplitude", "", 0.12, {-1.0, 1.0, true, true},
                                       "relative amplitude eps: Ps(t) = Ps (1 + eps(t)); negative only for the constant profile"};
inline constexpr NumberField frequency_hz{"frequency_hz", "Hz", 0.05, NumberRange::non_negative(),
                                          "frequency of the sine profile (2 pi f horizon_s must stay finite)"};
inline constexpr NumberField phase{"phase", "rad", 0.0, {}, "phase of the sine profile"};
inline constexpr NumberField hold_s{"hold_s", "s", 1.0, NumberRange::positive(),
                                    "random profile: hold time of each uniform draw (at most 1e15 draws per horizon)"};
inline constexpr UnsignedField seed{"seed", 0, "an integer in [0, 2^64-1]",
                                    "random profile: the seed (SplitMix64, docs/MODEL.md section 1)"};
}  // namespace supply

inline const char* plant_doc(const char* name) {
  for (const auto& d : kPlantDocs)
    if (std::string(d.name) == name) return d.doc;
  throw std::logic_error(std::string("src/config/plant_fields.hpp: no doc for the plant field ") + name);
}

inline std::vector<ConfigField> plant_rows() {
  std::vector<ConfigField> out;
  const PlantParams defaults;
  auto add_fields = [&](PlantField::Group group) {
    PlantParams::zip_fields(
        [&](const PlantField& f, const double& def) {
          if (f.group != group) return;
          std::string path = std::string("/plant/") + f.name;
          for (char& c : path)
            if (c == '.') c = '/';
          ConfigField r = row(path, "number", f.unit, number_text(def), range_text(f.range), plant_doc(f.name),
                              nlohmann::json(def).dump());
          if (f.group == PlantField::Group::optional_term) r.doc += "; written to a resolved config only when set";
          out.push_back(r);
        },
        defaults);
  };
  add_fields(PlantField::Group::study);
  out.push_back(row("/plant/dead_zone", "object", "", "the study's dead zone", "an object", "the valve's non-symmetric dead zone",
                    "{}"));
  add_fields(PlantField::Group::dead_zone);
  out.push_back(row("/plant/supply_fluctuation", "object", "", "12 % sine at 0.05 Hz", "an object",
                    "the supply pressure's fluctuation Ps(t) = Ps (1 + eps(t))", "{}"));
  out.push_back(row("/plant/supply_fluctuation/profile", "string", "", "\"sine\"", names_text(kFluctuationProfileNames),
                    "none; constant (eps = amplitude); sine; random (uniform draws held for hold_s)", "\"sine\"",
                    "\"random\""));
  const std::string sp = "/plant/supply_fluctuation";
  out.push_back(number_row(sp, supply::amplitude));
  out.push_back(number_row(sp, supply::frequency_hz));
  out.push_back(number_row(sp, supply::phase));
  out.push_back(number_row(sp, supply::hold_s));
  out.push_back(unsigned_row(sp, supply::seed));
  add_fields(PlantField::Group::optional_term);
  return out;
}

}  // namespace ehs::fields
