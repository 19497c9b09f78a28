#include "plot.hpp"

namespace ehs::report {

Plot error_plot(const Input& in) {
  Plot p;
  p.name = "error_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = horizon(in);
  auto get_e = [](const TraceRow& r) { return kMm * r.e; };
  auto vs = in.tuned ? pick(in, {"uncompensated", "start", "heuristic", "tuned"}) : pick(in, {"config"});
  const std::vector<Series> all = variant_series(vs, "", get_e, 0, T, kBuckets, 1.3);
  std::string body = std::string(kPrologue) + time_axis(T) + "set ylabel 'error e = x - x_d (mm)'\n";
  const Variant* t = in.find("tuned");
  if (in.tuned && t) {
    p.height = 680;
    body += "set multiplot layout 2,1 title " + gq("Tracking error: " + in.name + " (" + in.label + ")") + "\n";
    body += "set title 'all compensators'\nunset xlabel\nset key below horizontal\n" + axis('y', all, 6, 0.03) +
            panel(d, dat, all);
    const std::vector<Series> alone{{t->title, color_of("tuned"), envelope(t->trace, get_e, 0, T, kBuckets), 1.3, 1}};
    body += "set title 'tuned compensator alone (own scale)'\nset key off\nset xlabel 'time t (s)'\n" +
            axis('y', alone, 6, 0.03) +
            panel(d, dat, alone);
    body += "unset multiplot\n";
  } else {
    body += title_line(in, "Tracking error") + "set key off\n" + axis('y', all, 6, 0.03) + panel(d, dat, all);
  }
  p.body = body;
  p.data = d.text();
  p.caption = "Tracking error e(t) in mm, " + in.name + (in.tuned && t ? "; below, the tuned compensator on its own scale" : "") +
              "." + diverged_note(vs);
  return p;
}

}  // namespace ehs::report
