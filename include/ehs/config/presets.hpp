#pragma once
/// \file
/// The study's MF sets (docs/MODEL.md §6), in one place: the equal sets (the default fuzzy
/// section of a config), the heuristic sets as printed (typos fixed; the report recognises them)
/// and the rule outputs of both (paper presets).

#include <vector>

#include "ehs/control/controller.hpp"

namespace ehs {

/// Centres of e (m) and e' (m/s) and the rule outputs D of a paired rule base.
struct MfSets {
  std::vector<double> centers_e, centers_de, outputs;
};

namespace paper {
std::vector<double> fl_equal_e();
std::vector<double> fl_equal_de();
std::vector<double> sm_equal_e();
std::vector<double> sm_equal_de();
std::vector<double> fl_heuristic_e();
std::vector<double> fl_heuristic_de();
std::vector<double> sm_heuristic_e();
std::vector<double> sm_heuristic_de();
std::vector<double> fl_outputs();
std::vector<double> sm_outputs();

/// The equal sets of controller `c` with its outputs (a config's default fuzzy section).
MfSets equal_sets(ControllerType c);
/// The study's hand-made ("heuristic") sets of controller `c` with its outputs.
MfSets heuristic_sets(ControllerType c);
}  // namespace paper

}  // namespace ehs
