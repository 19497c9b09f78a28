#include <algorithm>

#include "plot.hpp"

namespace ehs::report {

Plot switching_plot(const Variant& sign, const std::string& sign_src, const Variant& sat, const std::string& sat_src) {
  Plot p;
  p.name = "switching_sign_vs_sat";
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = std::min(sign.trace.empty() ? 0.0 : sign.trace.back().t, sat.trace.empty() ? 0.0 : sat.trace.back().t);
  const auto [z0, z1] = zoom_window(T, 0.25);
  const double umax = sat.cfg.spec.plant.u_max;
  auto get_u = [umax](const TraceRow& r) { return usat(r, umax); };
  const std::string ts = "sign(s): " + sign_src,
                    ta = "sat(s/φ), φ = " + fmtg(sat.cfg.spec.controller.phi, 3) + ": " + sat_src;
  const std::string yr = "set yrange [" + gp(-1.15 * umax) + ":" + gp(1.15 * umax) + "]\n" + tics('y', -umax, umax, 6);
  std::string body = std::string(kPrologue) + "set ylabel 'control sat(u) (V)'\n" + yr;
  body += "set multiplot layout 2,1 title 'Sliding-mode switching: sign against sat'\n";
  body += "set title 'whole run'\nset key below horizontal\n" + time_axis(T) + "unset xlabel\n" +
          panel(d, dat, {{ts, "#d62728", envelope(sign.trace, get_u, 0, T, kBuckets), 1.0, 1},
                         {ta, "#1f77b4", envelope(sat.trace, get_u, 0, T, kBuckets), 1.6, 1}});
  body += "set title " + gq("zoom: " + fmtg(z0, 4) + " s to " + fmtg(z1, 4) + " s (every sample)") +
          "\nset key off\nset xlabel 'time t (s)'\nset xrange [" + gp(z0) + ":" + gp(z1) + "]\n" + tics('x', z0, z1, 6) +
          panel(d, dat, {{ts, "#d62728", envelope(sign.trace, get_u, z0, z1, 100000), 1.2, 1},
                         {ta, "#1f77b4", envelope(sat.trace, get_u, z0, z1, 100000), 1.8, 1}});
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Sliding-mode control signal sat(u) with sign(s) against the boundary layer sat(s/φ) (" + sign_src +
              " against " + sat_src + "): chattering " + fmtg(sign.sim.chattering, 4) + " V/s against " +
              fmtg(sat.sim.chattering, 4) + " V/s.";
  return p;
}

}  // namespace ehs::report
