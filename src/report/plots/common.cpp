#include <algorithm>

#include "plot.hpp"

namespace ehs::report {

double horizon(const Input& in) {
  double t = 0;
  for (const auto& v : in.v)
    if (!v.trace.empty()) t = std::max(t, v.trace.back().t);
  return t;
}

std::string time_axis(double T) { return "set xlabel 'time t (s)'\nset xrange [0:" + gp(T) + "]\n"; }

/// A window of width w in the middle of the horizon (at most a tenth of it), for chattering.
std::pair<double, double> zoom_window(double T, double w) {
  w = std::min(w, T / 10.0);
  const double a = std::max(0.0, T / 2.0 - w / 2.0);
  return {a, a + w};
}

std::string title_line(const Input& in, const std::string& what) {
  return "set title " + gq(what + ": " + in.name + " (" + in.label + ")") + "\n";
}

std::vector<const Variant*> pick(const Input& in, std::initializer_list<const char*> keys) {
  std::vector<const Variant*> r;
  for (const char* k : keys)
    if (const Variant* v = in.find(k)) r.push_back(v);
  return r;
}

std::string diverged_note(const std::vector<const Variant*>& vs) {
  std::string s;
  for (const auto* v : vs)
    if (v->sim.diverged) s += " The " + v->title + " run diverged at t = " + fmtg(v->sim.diverged_at_s, 4) + " s.";
  return s;
}


double usat(const TraceRow& r, double umax) { return std::clamp(r.u, -umax, umax); }

}  // namespace ehs::report
