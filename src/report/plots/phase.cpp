#include <algorithm>
#include <cmath>
#include <set>

#include "plot.hpp"

namespace ehs::report {

namespace {

double lo_of(const std::vector<Pt>& pts, char ax) {
  double lo = INFINITY;
  for (const auto& p : pts) lo = std::min(lo, ax == 'x' ? p.x : p.y);
  return lo;
}

double range_of(const std::vector<Pt>& pts, char ax) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : pts) {
    const double v = ax == 'x' ? p.x : p.y;
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return hi > lo ? hi - lo : 0.0;
}

/// A path as a figure of g × g cells over [x0, x1] × [y0, y1] resolves it: every sample snapped to
/// the centre of its cell, runs of samples in one cell merged, and each segment between two cells
/// drawn once (a path that retraces itself, as a chattering loop does, is drawn once). Pieces are
/// separated by NaN points (breaks in the line). With cells smaller than a pixel the picture is
/// the same as the full path's.
std::vector<Pt> resolve_path(const std::vector<Pt>& in, double x0, double x1, double y0, double y1, int g) {
  if (in.size() <= 2 || !(x1 > x0) || !(y1 > y0)) return in;
  const double wx = (x1 - x0) / g, wy = (y1 - y0) / g;
  auto cell = [&](const Pt& p) {
    const long i = std::clamp(static_cast<long>(std::floor((p.x - x0) / wx)), 0L, static_cast<long>(g) - 1);
    const long j = std::clamp(static_cast<long>(std::floor((p.y - y0) / wy)), 0L, static_cast<long>(g) - 1);
    return i * g + j;
  };
  auto centre = [&](long c) { return Pt{x0 + (static_cast<double>(c / g) + 0.5) * wx, y0 + (static_cast<double>(c % g) + 0.5) * wy}; };
  std::set<std::pair<long, long>> drawn;
  std::vector<Pt> out;
  long prev = -1, last_out = -1;
  for (const auto& p : in) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const long c = cell(p);
    if (c == prev) continue;
    if (prev >= 0) {
      const auto seg = std::minmax(prev, c);
      if (drawn.insert(seg).second) {
        if (last_out != prev) {
          if (!out.empty()) out.push_back({NAN, NAN});
          out.push_back(centre(prev));
        }
        out.push_back(centre(c));
        last_out = c;
      }
    }
    prev = c;
  }
  if (out.empty() && prev >= 0) out.push_back(centre(prev));
  return out;
}

}  // namespace

Plot phase_plot(const Input& in) {
  Plot p;
  p.name = "phase_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  auto vs = in.tuned ? pick(in, {"start", "tuned"}) : pick(in, {"config"});
  if (vs.empty()) vs = pick(in, {"uncompensated"});
  std::string body = std::string(kPrologue) + "set xlabel 'error e (mm)'\nset ylabel \"error rate e' (mm/s)\"\n";
  if (vs.size() > 1)
    body += "set multiplot layout 1," + std::to_string(vs.size()) + " title " +
            gq("Error phase plane: " + in.name + " (" + in.label + ")") + "\n";
  for (const auto* v : vs) {
    // Every sample (a stride would alias the sampling-rate chattering of sign switching), then
    // thinned to what the panel resolves.
    Series s{v->title, color_of(v->key), {}, 1.0, 1};
    for (const auto& r : v->trace) s.pts.push_back({kMm * r.e, kMm * r.de});
    // The axes hold the whole path and the MF box (so the box is never clipped).
    Series frame = s;
    if (v->cfg.fuzzy) {
      const auto& f = *v->cfg.fuzzy;
      frame.pts.push_back({kMm * f.centers_e.front(), kMm * f.centers_de.front()});
      frame.pts.push_back({kMm * f.centers_e.back(), kMm * f.centers_de.back()});
    }
    s.pts = resolve_path(s.pts, lo_of(frame.pts, 'x'), lo_of(frame.pts, 'x') + range_of(frame.pts, 'x'),
                         lo_of(frame.pts, 'y'), lo_of(frame.pts, 'y') + range_of(frame.pts, 'y'), kPathCells);
    body += vs.size() > 1 ? "set title " + gq(v->title) + "\n" : title_line(in, "Error phase plane");
    body += "unset object 1\nset key off\n" + axis('x', {frame}, 5, 0.03) + axis('y', {frame}, 6, 0.03);
    if (v->cfg.fuzzy) {
      const auto& f = *v->cfg.fuzzy;
      body += "set object 1 rect from " + gp(kMm * f.centers_e.front()) + "," + gp(kMm * f.centers_de.front()) +
              " to " + gp(kMm * f.centers_e.back()) + "," + gp(kMm * f.centers_de.back()) +
              " front fs empty border lc rgb '#000000' dt 2 lw 1.5\n";
    }
    body += panel(d, dat, {s});
  }
  if (vs.size() > 1) body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Error phase plane e against e' in mm and mm/s (study Fig. 13/14), " + in.name +
              (vs.size() > 1 ? ", each panel on its own scale" : "") +
              "; the dashed box spans the outermost MF centres (beyond it only the shoulders fire)." +
              diverged_note(vs);
  return p;
}


}  // namespace ehs::report
