#include <cmath>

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

bool close_vec(const std::vector<double>& a, const std::vector<double>& b, double rel) {
  if (a.size() != b.size()) return false;
  double scale = 0;
  for (double x : b) scale = std::max(scale, std::fabs(x));
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i] - b[i]) > rel * std::max(scale, 1e-300)) return false;
  return true;
}

bool same_set(const FuzzySpec& a, const FuzzySpec& b, double rel) {
  return a.rules == b.rules && a.tnorm == b.tnorm && a.table == b.table && close_vec(a.centers_e, b.centers_e, rel) &&
         close_vec(a.centers_de, b.centers_de, rel) && close_vec(a.outputs, b.outputs, rel);
}

/// The study's sets (docs/MODEL.md §6): equal from ehs::paper, heuristic as printed (typos fixed).
SetKind classify(const Config& c, const FuzzySpec* f) {
  if (!f) return SetKind::none;
  const bool fl = c.spec.controller.type == ControllerType::fl;
  const std::vector<double> out = fl ? paper::fl_outputs() : paper::sm_outputs();
  if (!close_vec(f->outputs, out)) return SetKind::other;
  const std::vector<double> eq_e = fl ? paper::fl_equal_e() : paper::sm_equal_e();
  const std::vector<double> eq_de = fl ? paper::fl_equal_de() : paper::sm_equal_de();
  const std::vector<double> h_e = fl ? std::vector<double>{-0.12, -0.024, -0.0024, 0, 0.0024, 0.024, 0.12}
                                     : std::vector<double>{-0.005, -0.0025, -0.00025, 0, 0.00025, 0.0025, 0.005};
  const std::vector<double> h_de = fl ? std::vector<double>{-0.03, -0.015, -0.006, 0, 0.006, 0.015, 0.03}
                                      : std::vector<double>{-0.0086, -0.0057, -0.0021, 0, 0.0021, 0.0057, 0.0086};
  if (close_vec(f->centers_e, eq_e) && close_vec(f->centers_de, eq_de)) return SetKind::equal;
  if (close_vec(f->centers_e, h_e) && close_vec(f->centers_de, h_de)) return SetKind::heuristic;
  return SetKind::other;
}

}  // namespace ehs::report
