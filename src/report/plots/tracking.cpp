#include "plot.hpp"

namespace ehs::report {

Plot tracking_plot(const Input& in) {
  Plot p;
  p.name = "tracking_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  auto vs = in.tuned ? pick(in, {"uncompensated", "start", "tuned"}) : pick(in, {"config"});
  const double T = horizon(in);
  std::vector<Series> ss = variant_series(vs, "x, ", [](const TraceRow& r) { return r.x; }, 0, T, kBuckets, 1.6);
  ss.push_back({"reference x_d", "#000000",
                envelope(vs.front()->trace, [](const TraceRow& r) { return r.x_d; }, 0, T, kBuckets), 1.6, 2});
  p.body = std::string(kPrologue) + title_line(in, "Tracking") + time_axis(T) + "set ylabel 'position x (m)'\n" +
           axis('y', ss, 6, 0.04) + "set key bottom left\n" + panel(d, dat, ss);
  p.data = d.text();
  p.caption = "Tracking: piston position x against the reference x_d (study Fig. 4/9/11), " + in.name + "." +
              diverged_note(vs);
  return p;
}

}  // namespace ehs::report
