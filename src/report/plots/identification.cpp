#include <cmath>

#include "plot.hpp"

namespace ehs::report {

namespace {

/// Min/max of y over about `buckets` equal runs of points (every extreme kept; a short series as is).
std::vector<Pt> decimate(const std::vector<Pt>& pts, std::size_t buckets) {
  if (pts.size() <= 2 * buckets) return pts;
  std::vector<Pt> out;
  const std::size_t k = (pts.size() + buckets - 1) / buckets;
  for (std::size_t b = 0; b < pts.size(); b += k) {
    const std::size_t e = std::min(pts.size(), b + k);
    std::size_t lo = b, hi = b;
    for (std::size_t q = b; q < e; ++q) {
      if (pts[q].y < pts[lo].y) lo = q;
      if (pts[q].y > pts[hi].y) hi = q;
    }
    out.push_back(pts[std::min(lo, hi)]);
    if (lo != hi) out.push_back(pts[std::max(lo, hi)]);
  }
  return out;
}

std::vector<Pt> series_of(const IdentTrace& tr, const std::vector<double>& y, double scale) {
  std::vector<Pt> p;
  for (std::size_t i = 0; i < tr.t.size() && i < y.size(); ++i) p.push_back({tr.t[i], scale * y[i]});
  return decimate(p, kBuckets);
}

}  // namespace

std::vector<Plot> identification_plots(const Input& in) {
  std::vector<Plot> plots;
  for (std::size_t k = 0; k < in.ident_traces.size() && k < kMaxIdentFigures; ++k) {
    const IdentTrace& tr = in.ident_traces[k];
    Plot p;
    p.name = "identification_" + in.label + "_" + std::to_string(k + 1);
    PlotData d;
    const std::string dat = p.name + ".dat";
    std::vector<double> res(tr.x.size());
    for (std::size_t i = 0; i < tr.x.size(); ++i) res[i] = tr.x[i] - tr.x_model[i];
    const int panels = 2 + (tr.v.empty() ? 0 : 1) + (tr.PL.empty() ? 0 : 1);
    p.height = 300 + 240 * panels;
    const double t0 = tr.t.front(), t1 = tr.t.back();
    std::string body = std::string(kPrologue) + "set xrange [" + gp(t0) + ":" + gp(t1) + "]\n" +
                       "set multiplot layout " + std::to_string(panels) + ",1 title " +
                       gq("Identification (" + tr.part + "): " + tr.file + " (" + in.label + ")") + "\n" +
                       "unset xlabel\nset key below horizontal\n";
    auto measured_vs_model = [&](const std::string& what, const std::string& unit, const std::vector<double>& y,
                                 const std::vector<double>& ym, double scale) {
      const std::vector<Series> ss{{what + " measured", "#7f7f7f", series_of(tr, y, scale), 2.2, 1},
                                   {what + " fitted model", "#ff7f0e", series_of(tr, ym, scale), 1.2, 1}};
      body += "set title " + gq(what + ": measured and fitted") + "\nset ylabel " + gq(what + " (" + unit + ")") + "\n" +
              axis('y', ss, 5, 0.05) + panel(d, dat, ss);
    };
    measured_vs_model("position x", "m", tr.x, tr.x_model, 1.0);
    if (!tr.v.empty()) measured_vs_model("velocity v", "m/s", tr.v, tr.v_model, 1.0);
    if (!tr.PL.empty()) measured_vs_model("load pressure PL", "MPa", tr.PL, tr.PL_model, 1e-6);
    const std::vector<Series> rs{{"residual x - x_model", "#9467bd", series_of(tr, res, 1e6), 1.0, 1}};
    body += "set title 'position residual'\nset ylabel 'x - x_model (um)'\nset xlabel 'time t (s)'\nset key off\n" +
            axis('y', rs, 5, 0.05) + panel(d, dat, rs) + "unset multiplot\n";
    p.body = body;
    p.data = d.text();
    p.caption = "Identification, " + std::string(tr.part == "fit" ? "fitted part" : "held-out validation part") +
                " of `" + tr.file + "`: measured against the fitted model (each multiple-shooting segment from its "
                "own estimated state)" + (tr.v.empty() && tr.PL.empty() ? "" : ", with the measured velocity/pressure") +
                "; below, the position residual in µm. The samples stored by `ehstune identify` (about 2000 per record), "
                "plotted as the minimum and maximum of each of 800 buckets when there are more.";
    plots.push_back(std::move(p));
  }
  return plots;
}

}  // namespace ehs::report
