#pragma once
/// \file
/// The config's fuzzy section as data: rule base, t-norm, MF centres and rule outputs, read and
/// written as JSON (defaults: the study's equal sets, config/presets.hpp).

#include <nlohmann/json.hpp>
#include <vector>

#include "ehs/config/json_reader.hpp"
#include "ehs/control/controller.hpp"
#include "ehs/fuzzy/precision.hpp"
#include "ehs/fuzzy/tsk.hpp"

namespace ehs {

/// The fuzzy section as data (double). `outputs` holds N values (paired, or grid with the
/// diagonal expansion) or, when `table` is true, N_e*N_de values row-major (grid only).
struct FuzzySpec {
  RuleBase rules = RuleBase::paired;
  TNorm tnorm = TNorm::product;
  std::vector<double> centers_e, centers_de, outputs;
  bool table = false;
  /// How the simulator evaluates the compensator (`precision`, fuzzy/precision.hpp): double
  /// (the default, written to JSON only when not double), or as a float/q31/q15 controller does.
  Precision precision = Precision::f64;

  /// The outputs in the form the compensator uses (grid 1-D vectors expanded diagonally).
  std::vector<double> rule_outputs() const;
  TskCompensator<double> make() const;
  /// make() in `precision` (std::invalid_argument when the sets do not fit it; parse_fuzzy checks).
  CompensatorVariant make_variant() const;
};

/// Reads a fuzzy section (exposed for the tuner and tests). `ctrl` picks default sets.
FuzzySpec parse_fuzzy(JsonReader r, ControllerType ctrl);
nlohmann::json to_json(const FuzzySpec& f);

/// a == b to `rel` of the largest |value| of b, element by element (sizes must agree).
bool close_vec(const std::vector<double>& a, const std::vector<double>& b, double rel = 1e-9);
/// The same rule base, t-norm and table form, and close_vec centres and outputs.
bool same_set(const FuzzySpec& a, const FuzzySpec& b, double rel = 1e-9);

}  // namespace ehs
