#include <cmath>

#include "ehs/config/presets.hpp"
#include "report_inputs.hpp"

namespace ehs::report {

Family family_of(const Config& c) {
  if (c.spec.controller.type == ControllerType::fl) return Family::fl;
  return c.spec.controller.switching == Switching::sign ? Family::sm_sign : Family::sm_sat;
}
const char* family_name(Family f) {
  switch (f) {
    case Family::fl: return "FL";
    case Family::sm_sat: return "SM (sat)";
    case Family::sm_sign: return "SM (sign)";
  }
  return "";
}

SetKind classify(const Config& c, const FuzzySpec* f) {
  if (!f) return SetKind::none;
  const MfSets eq = paper::equal_sets(c.spec.controller.type), h = paper::heuristic_sets(c.spec.controller.type);
  if (!close_vec(f->outputs, eq.outputs)) return SetKind::other;
  if (close_vec(f->centers_e, eq.centers_e) && close_vec(f->centers_de, eq.centers_de)) return SetKind::equal;
  if (close_vec(f->centers_e, h.centers_e) && close_vec(f->centers_de, h.centers_de)) return SetKind::heuristic;
  return SetKind::other;
}

}  // namespace ehs::report
