#include "ehs/config/presets.hpp"

namespace ehs::paper {

std::vector<double> fl_equal_e() { return {-0.12, -0.08, -0.04, 0.0, 0.04, 0.08, 0.12}; }
std::vector<double> fl_equal_de() { return {-0.03, -0.02, -0.01, 0.0, 0.01, 0.02, 0.03}; }
std::vector<double> sm_equal_e() { return {-0.005, -0.0033, -0.0016, 0.0, 0.0016, 0.0033, 0.005}; }
std::vector<double> sm_equal_de() { return {-0.0086, -0.0056, -0.0028, 0.0, 0.0028, 0.0056, 0.0086}; }
std::vector<double> fl_heuristic_e() { return {-0.12, -0.024, -0.0024, 0, 0.0024, 0.024, 0.12}; }
std::vector<double> fl_heuristic_de() { return {-0.03, -0.015, -0.006, 0, 0.006, 0.015, 0.03}; }
std::vector<double> sm_heuristic_e() { return {-0.005, -0.0025, -0.00025, 0, 0.00025, 0.0025, 0.005}; }
std::vector<double> sm_heuristic_de() { return {-0.0086, -0.0057, -0.0021, 0, 0.0021, 0.0057, 0.0086}; }
std::vector<double> fl_outputs() { return {-15, -3, -0.75, 0, 0.75, 3, 15}; }
std::vector<double> sm_outputs() { return {-300, -150, -60, 0, 60, 150, 300}; }

MfSets equal_sets(ControllerType c) {
  if (c == ControllerType::fl) return {fl_equal_e(), fl_equal_de(), fl_outputs()};
  return {sm_equal_e(), sm_equal_de(), sm_outputs()};
}

MfSets heuristic_sets(ControllerType c) {
  if (c == ControllerType::fl) return {fl_heuristic_e(), fl_heuristic_de(), fl_outputs()};
  return {sm_heuristic_e(), sm_heuristic_de(), sm_outputs()};
}

}  // namespace ehs::paper
