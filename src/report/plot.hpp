#pragma once
/// \file
/// Private to the report: a plot as gnuplot text plus its data file (gnuplot_script.cpp), the
/// data reductions that keep a figure small (envelope here, phase paths in plots/phase.cpp), and
/// the plot builders, one file each under plots/.

#include <algorithm>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "report_inputs.hpp"

namespace ehs::report {

// ---------------------------------------------------------------- gnuplot text (gnuplot_script.cpp)

/// A double for a gnuplot script (round-trips).
inline std::string gp(double v) { return format_g(v, 17); }
/// A double for a plot data file (7 significant digits resolve far below a pixel).
inline std::string gd(double v) { return format_g(v, 7); }

/// A gnuplot double-quoted string.
inline std::string gq(const std::string& s) {
  std::string r = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') r += '\\';
    r += ch;
  }
  return r + "\"";
}

struct Pt {
  double x, y;
};

struct Series {
  std::string title, color;
  std::vector<Pt> pts;
  double lw = 1.5;
  int dt = 1;  ///< gnuplot dash type
  std::string with = "lines";
};

/// One data file per plot: a block per series (gnuplot `index`).
class PlotData {
 public:
  int add(const Series& s);
  const std::string& text() const { return data_; }

 private:
  std::string data_;
  int blocks_ = 0;
};

struct Plot {
  std::string name;  ///< file stem
  int width = 900, height = 500;
  std::string body;  ///< gnuplot commands after the terminal is set
  std::string data;  ///< contents of <name>.dat
  std::string caption;
};

inline constexpr const char* kColor[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

/// The colour of a variant by its key (uncompensated red, start blue, heuristic green, tuned orange).
std::string color_of(const std::string& key);

/// Settings every plot starts from.
extern const char* const kPrologue;

/// A plot command over blocks of `dat` (index -1: a legend entry only).
std::string plot_cmd(const std::string& dat, const std::vector<std::pair<int, const Series*>>& ss);
/// A panel: series into `data`, a plot command into the body.
std::string panel(PlotData& data, const std::string& dat, const std::vector<Series>& series);
/// 1, 2 or 5 times a power of ten, about range/target.
double nice_step(double range, int target);
/// Range (outward to whole steps) and tics of axis `ax` ('x' or 'y') over the series' points.
std::string axis(char ax, const std::vector<Series>& ss, int target, double pad = 0.0);
std::string tics(char ax, double lo, double hi, int target);
/// The terminal line of a plot (PNG or SVG).
std::string terminal(const Plot& p, bool png);
/// report.gp: every plot rendered to PNG and, with `svg`, to SVG.
std::string gnuplot_script(const std::vector<Plot>& plots, bool svg);

// ---------------------------------------------------------------- shared by the plot builders (plots/common.cpp)

/// Time buckets of the envelope of a whole run: about one per pixel column of a 900 px figure
/// (the min and max of each bucket are kept, so every extreme is still drawn).
constexpr std::size_t kBuckets = 800;
/// Cells per axis of a phase-plane panel's data range (a panel is at most ~440 px wide and 400 px
/// high inside a 900 px figure, so a cell is under a pixel).
constexpr int kPathCells = 320;
constexpr double kMm = 1e3;  // errors are plotted in mm (and mm/s)

/// Min/max envelope of y over time buckets inside [t0, t1]: keeps every extreme (chattering
/// stays visible) with at most 2*buckets points.
template <class Get>
std::vector<Pt> envelope(const std::vector<TraceRow>& tr, Get get, double t0, double t1, std::size_t buckets) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (tr[i].t >= t0 - 1e-12 && tr[i].t <= t1 + 1e-12) idx.push_back(i);
  std::vector<Pt> out;
  if (idx.size() <= 2 * buckets) {
    for (std::size_t i : idx) out.push_back({tr[i].t, get(tr[i])});
    return out;
  }
  const std::size_t k = (idx.size() + buckets - 1) / buckets;
  for (std::size_t b = 0; b < idx.size(); b += k) {
    const std::size_t e = std::min(idx.size(), b + k);
    std::size_t lo = idx[b], hi = idx[b];
    for (std::size_t q = b; q < e; ++q) {
      if (get(tr[idx[q]]) < get(tr[lo])) lo = idx[q];
      if (get(tr[idx[q]]) > get(tr[hi])) hi = idx[q];
    }
    const std::size_t a1 = std::min(lo, hi), a2 = std::max(lo, hi);
    out.push_back({tr[a1].t, get(tr[a1])});
    if (a2 != a1) out.push_back({tr[a2].t, get(tr[a2])});
  }
  return out;
}

/// One series per variant: its envelope of get(row) over [t0, t1], titled prefix + its title.
template <class Get>
std::vector<Series> variant_series(const std::vector<const Variant*>& vs, const std::string& prefix, Get get, double t0,
                                   double t1, std::size_t buckets, double lw) {
  std::vector<Series> ss;
  for (const auto* v : vs) ss.push_back({prefix + v->title, color_of(v->key), envelope(v->trace, get, t0, t1, buckets), lw, 1});
  return ss;
}

/// The longest trace of an input, s.
double horizon(const Input& in);
std::string time_axis(double T);
/// A window of width w in the middle of the horizon (at most a tenth of it), for chattering.
std::pair<double, double> zoom_window(double T, double w);
std::string title_line(const Input& in, const std::string& what);
/// The variants of `in` with these keys, in this order (absent ones left out).
std::vector<const Variant*> pick(const Input& in, std::initializer_list<const char*> keys);
/// " The ... run diverged at t = ... s." for each variant that diverged.
std::string diverged_note(const std::vector<const Variant*>& vs);
/// The command that reaches the valve, sat(u).
double usat(const TraceRow& r, double umax);

// ---------------------------------------------------------------- the plots (plots/<name>.cpp)

/// Identification results: measured against fitted, and the residual, one figure per record part
/// (at most kMaxIdentFigures; the section says when more were left out).
constexpr std::size_t kMaxIdentFigures = 4;
std::vector<Plot> identification_plots(const Input& in);
Plot tracking_plot(const Input& in);
Plot error_plot(const Input& in);
Plot control_plot(const Input& in);
Plot phase_plot(const Input& in);
Plot membership_plot(const Input& in);
Plot convergence_plot(const std::vector<Input>& inputs);
/// The headline: every compensator of the inputs in the MSE-chattering plane.
Plot tradeoff_plot(const std::vector<Input>& inputs);
/// Sliding-mode sign(s) against sat(s/phi).
Plot switching_plot(const Variant& sign, const std::string& sign_src, const Variant& sat, const std::string& sat_src);

}  // namespace ehs::report
