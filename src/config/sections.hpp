#pragma once
/// \file
/// Private to the config: the readers and writers of the plant, controller and tuning sections
/// (plant_section.cpp, controller_section.cpp, tuning_section.cpp), which config.cpp assembles.

#include <nlohmann/json.hpp>

#include "ehs/config/json_reader.hpp"
#include "ehs/config/tuning_spec.hpp"
#include "ehs/control/controller.hpp"
#include "ehs/plant/plant.hpp"

namespace ehs {

/// The plant section; the derived model coefficients must be finite.
PlantParams parse_plant(JsonReader r);
nlohmann::json plant_json(const PlantParams& p);

ControllerParams parse_controller(JsonReader r);
nlohmann::json controller_json(const ControllerParams& k);

/// What the tuning section's defaults depend on (`tuning.profile` "deploy").
struct TuningContext {
  bool has_reference = false;  ///< the config has a reference section (a constraint may be relative to it)
  bool paired = true;          ///< the fuzzy section's rules are paired (the chaotic loops)
  bool fl = true;              ///< the controller is feedback linearization
};
TuningSpec parse_tuning(JsonReader r, const TuningContext& cx);
nlohmann::json tuning_json(const TuningSpec& u);

}  // namespace ehs
