#include <algorithm>

#include "plot.hpp"

namespace ehs::report {

Plot convergence_plot(const std::vector<Input>& inputs) {
  Plot p;
  p.name = "convergence";
  PlotData d;
  const std::string dat = p.name + ".dat";
  std::vector<Series> ss;
  int k = 0;
  for (const auto& in : inputs) {
    if (!in.tuned) continue;
    const TuneResult& r = *in.result;
    const std::string& method = r.method;
    Series s{in.label.find(method) == std::string::npos ? in.label + " (" + method + ")" : in.label, kColor[k % 10], {},
             1.8, 1 + (k / 10) % 5, "steps"};
    ++k;
    for (const HistoryPoint& h : r.history)
      if (h.best > 0) s.pts.push_back({static_cast<double>(h.evaluation), h.best});
    if (s.pts.empty()) continue;
    const double evals = static_cast<double>(r.evaluations);
    if (r.starts == 1 && evals > s.pts.back().x) s.pts.push_back({evals, s.pts.back().y});
    ss.push_back(s);
  }
  if (ss.empty()) return p;
  double xmax = 1;
  for (const auto& s : ss) xmax = std::max(xmax, s.pts.back().x);
  // Few lines: the key inside; many: below the plot in three columns.
  const int rows = static_cast<int>((ss.size() + 2) / 3);
  std::string key = "set key top right\nset xlabel 'objective evaluations (log scale)'\n";
  if (ss.size() > 6) {
    // gnuplot puts a key below over the x label: the axis is named in the title instead.
    key = "set key below horizontal maxcols 3 samplen 2 font ',10'\nunset xlabel\n";
    p.height = 500 + 19 * rows;
  }
  p.body = std::string(kPrologue) +
           "set title 'Convergence: best objective so far against objective evaluations (log scales)'\n"
           "set ylabel 'best objective (m², log scale)'\nset logscale xy\nset format y '%.0e'\n"
           "set xrange [1:" + gp(xmax) + "]\n" + key +
           panel(d, dat, ss);
  p.data = d.text();
  p.caption = "Convergence of the optimizers: best objective against evaluations (winning start), one line per result.";
  return p;
}

}  // namespace ehs::report
