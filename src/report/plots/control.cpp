#include "plot.hpp"

namespace ehs::report {

Plot control_plot(const Input& in) {
  Plot p;
  p.name = "control_" + in.label;
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = horizon(in);
  const auto [z0, z1] = zoom_window(T, 1.0);
  const double umax = in.cfg.spec.plant.u_max;
  auto get_u = [umax](const TraceRow& r) { return usat(r, umax); };
  // The busiest signal first, so the calmer one stays visible on top.
  auto vs = in.tuned ? pick(in, {"tuned", "start"}) : pick(in, {"config"});
  if (vs.empty()) vs = pick(in, {"uncompensated"});
  const std::vector<Series> full = variant_series(vs, "u, ", get_u, 0, T, kBuckets, 1.0);
  const std::vector<Series> zoom = variant_series(vs, "u, ", get_u, z0, z1, 100000, 1.4);
  const std::string yr = "set yrange [" + gp(-1.15 * umax) + ":" + gp(1.15 * umax) + "]\n" + tics('y', -umax, umax, 6);
  std::string body = std::string(kPrologue) + "set ylabel 'control sat(u) (V)'\n" + yr;
  body += "set multiplot layout 2,1 title " + gq("Control signal: " + in.name + " (" + in.label + ")") + "\n";
  body += "set title 'whole run'\nset key below horizontal\n" + time_axis(T) + "unset xlabel\n" + panel(d, dat, full);
  body += "set title " + gq("zoom: " + fmtg(z0, 4) + " s to " + fmtg(z1, 4) + " s (every sample)") + "\n" +
          "set key off\nset xlabel 'time t (s)'\nset xrange [" + gp(z0) + ":" + gp(z1) + "]\n" + tics('x', z0, z1, 6) +
          panel(d, dat, zoom);
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  std::string peaks;
  for (const auto* v : vs)
    peaks += (peaks.empty() ? "" : ", ") + v->title + " " + fmtg(v->sim.max_abs_u, 4) + " V";
  p.caption = "Control signal sat(u) that reaches the valve (the ±" + fmtg(umax, 3) + " V limit)" +
              std::string(in.tuned ? " of the start and tuned compensators" : "") + ", " + in.name +
              "; below, a zoom where switching and chattering are visible. Largest commanded |u| before the limit: " +
              peaks + "." + diverged_note(vs);
  return p;
}

}  // namespace ehs::report
