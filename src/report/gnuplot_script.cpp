#include <cmath>

#include "plot.hpp"

namespace ehs::report {

int PlotData::add(const Series& s) {
  std::string& d = data_;
  d += "# " + s.title + "\n";
  // A non-finite point is a break in the line (a blank line for gnuplot).
  for (const auto& p : s.pts) d += std::isfinite(p.x) && std::isfinite(p.y) ? gd(p.x) + " " + gd(p.y) + "\n" : "\n";
  if (s.pts.empty()) d += "nan nan\n";
  d += "\n\n";
  return blocks_++;
}

std::string color_of(const std::string& key) {
  if (key == "uncompensated") return "#d62728";
  if (key == "start") return "#1f77b4";
  if (key == "heuristic") return "#2ca02c";
  if (key == "tuned") return "#ff7f0e";
  return "#9467bd";
}

const char* const kPrologue =
    "reset\n"
    "set grid lc rgb '#cccccc' lw 1 dt 3\n"
    "set border lw 1\n"
    "set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1\n"
    "set tics out nomirror\n"
    "set format y '%g'\n"
    "set format x '%g'\n"
    "set lmargin 11\n"
    "set rmargin 4\n";

std::string plot_cmd(const std::string& dat, const std::vector<std::pair<int, const Series*>>& ss) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < ss.size(); ++i) {
    const Series& x = *ss[i].second;
    // Index -1: a legend entry only (gnuplot's keyentry).
    s += (i ? ", \\\n     " : "") +
         (ss[i].first < 0 ? std::string("keyentry") : gq(dat) + " index " + std::to_string(ss[i].first) + " using 1:2") +
         " with " + x.with + " lw " + gp(x.lw) + " dt " + std::to_string(x.dt) + " lc rgb " + gq(x.color) +
         " title " + gq(x.title);
  }
  return s + "\n";
}

/// A panel: series into `data`, a plot command into the body.
std::string panel(PlotData& data, const std::string& dat, const std::vector<Series>& series) {
  std::vector<std::pair<int, const Series*>> ss;
  for (const auto& s : series) ss.push_back({data.add(s), &s});
  return plot_cmd(dat, ss);
}

/// 1, 2 or 5 times a power of ten, about range/target.
double nice_step(double range, int target) {
  if (!(range > 0) || !std::isfinite(range)) return 1.0;
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag;
  return (n < 1.5 ? 1.0 : n < 3.5 ? 2.0 : n < 7.5 ? 5.0 : 10.0) * mag;
}

/// Range (outward to whole steps) and tics of axis `ax` ('x' or 'y') over the series' points.
std::string axis(char ax, const std::vector<Series>& ss, int target, double pad) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : ss)
    for (const auto& p : s.pts) {
      const double v = ax == 'x' ? p.x : p.y;
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) return "";
  if (!(hi > lo)) {
    const double w = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= w;
    hi += w;
  }
  const double w = hi - lo;
  lo -= pad * w;
  hi += pad * w;
  const double step = nice_step(hi - lo, target);
  const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
  return std::string("set ") + ax + "range [" + gp(a) + ":" + gp(b) + "]\nset " + ax + "tics " + gp(step) + "\n";
}

std::string tics(char ax, double lo, double hi, int target) {
  return std::string("set ") + ax + "tics " + gp(nice_step(hi - lo, target)) + "\n";
}

/// Time buckets of the envelope of a whole run: about one per pixel column of a 900 px figure

std::string terminal(const Plot& p, bool png) {
  const std::string size = std::to_string(p.width) + "," + std::to_string(p.height);
  if (png)
    return "set terminal pngcairo size " + size + " noenhanced font 'DejaVu Sans,11' linewidth 1 background '#ffffff'\n";
  return "set terminal svg size " + size + " fixed noenhanced font 'DejaVu Sans,11' linewidth 1 background '#ffffff'\n";
}

std::string gnuplot_script(const std::vector<Plot>& plots, bool svg) {
  std::string script = "# Rendered by ehstune report; re-run with `gnuplot report.gp` in this folder.\n";
  std::vector<bool> kinds{true};  // PNG, then SVG on request
  if (svg) kinds.push_back(false);
  for (const auto& p : plots) {
    for (bool png : kinds) {
      script += "\n" + terminal(p, png) + "set output " + gq(p.name + (png ? ".png" : ".svg")) + "\n" + p.body +
                "unset output\n";
    }
  }
  return script;
}

}  // namespace ehs::report
