#include <algorithm>
#include <cmath>
#include <span>

#include "plot.hpp"

namespace ehs::report {

namespace {

/// The piecewise-linear MFs of one input, exactly at their vertices (via ehs::membership); with
/// `sub` > 1 every segment is also sampled at sub-1 inner points (for a nonlinear axis, where a
/// straight segment of the data is a curve on the page).
std::vector<Series> mf_series(const std::vector<double>& c, double lo, double hi, double scale, int sub = 1) {
  std::vector<Series> out;
  const int n = static_cast<int>(c.size());
  std::vector<double> xs{lo};
  xs.insert(xs.end(), c.begin(), c.end());
  xs.push_back(hi);
  std::vector<double> xx;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (int k = 0; k < sub; ++k) xx.push_back(xs[i] + (xs[i + 1] - xs[i]) * k / sub);
  xx.push_back(xs.back());
  for (int j = 0; j < n; ++j) {
    Series s{"MF " + std::to_string(j + 1), kColor[j % 10], {}, 1.8, 1};
    for (double x : xx) s.pts.push_back({scale * x, membership<double>(std::span<const double>(c), j, x)});
    out.push_back(s);
  }
  return out;
}

/// Centres whose gaps differ by more than this factor are drawn on an asinh axis (linear near
/// 0, logarithmic far out), so the inner sets do not merge into one spike.
constexpr double kMfGapRatio = 4.0;

/// The asinh scale of an MF axis: the smallest gap between neighbouring centres (in plot units),
/// or 0 for a linear axis.
double mf_asinh_scale(const std::vector<double>& c, double scale) {
  double gmin = INFINITY, gmax = 0;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    gmin = std::min(gmin, c[i + 1] - c[i]);
    gmax = std::max(gmax, c[i + 1] - c[i]);
  }
  return gmin > 0 && gmax > kMfGapRatio * gmin ? scale * gmin : 0.0;
}

/// Tics of an asinh axis with scale s over [lo, hi]: 0 and ±{1, 2, 5}·10^k, the ones at least a
/// tenth of the axis apart on the page.
std::string asinh_tics(double s, double lo, double hi) {
  auto t = [s](double x) { return std::asinh(x / s); };
  const double span = t(hi) - t(lo);
  std::vector<double> cand{0.0};
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  for (double e = std::floor(std::log10(s)) - 1; std::pow(10.0, e) <= m; ++e)
    for (double k : {1.0, 2.0, 5.0}) {
      const double v = k * std::pow(10.0, e);
      if (v <= m) cand.push_back(v), cand.push_back(-v);
    }
  std::sort(cand.begin(), cand.end(), [](double a, double b) { return std::fabs(a) > std::fabs(b); });  // far out first
  std::vector<double> kept;
  for (double v : cand) {
    if (v < lo || v > hi) continue;
    bool ok = true;
    for (double k : kept) ok &= std::fabs(t(v) - t(k)) >= span / 10;
    if (ok) kept.push_back(v);
  }
  std::sort(kept.begin(), kept.end());
  std::string r = "set xtics (";
  for (std::size_t i = 0; i < kept.size(); ++i) r += (i ? ", " : "") + gq(format_g(kept[i], 3)) + " " + gp(kept[i]);
  return r + ")\n";
}

}  // namespace

Plot membership_plot(const Input& in) {
  Plot p;
  p.name = "membership_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  std::vector<std::pair<std::string, const FuzzySpec*>> sets;
  if (in.tuned) {
    for (const char* k : {"start", "heuristic", "tuned"})
      if (const Variant* v = in.find(k)) sets.push_back({v->title, &*v->cfg.fuzzy});
  } else {
    if (in.cfg.fuzzy) sets.push_back({in.name, &*in.cfg.fuzzy});
    if (in.cfg.reference) sets.push_back({"heuristic (reference)", &*in.cfg.reference});
  }
  p.height = 120 + 200 * static_cast<int>(sets.size());
  std::string body = std::string(kPrologue) + "set key off\nset yrange [0:1.2]\nset ytics 0,0.5,1\n";
  body += "set multiplot layout " + std::to_string(sets.size()) + ",2 title " +
          gq("Membership functions: " + in.name + " (" + in.label + ")") + "\n";
  bool any_asinh = false;
  for (const auto& [title, f] : sets) {
    for (int input = 0; input < 2; ++input) {
      const auto& c = input == 0 ? f->centers_e : f->centers_de;
      const double sc = mf_asinh_scale(c, kMm);
      // Linear: 12 % of the span beyond the outer centres; asinh: the same share of the page.
      double lo, hi;
      if (sc > 0) {
        auto t = [sc](double x) { return std::asinh(kMm * x / sc); };
        const double w = 0.12 * (t(c.back()) - t(c.front()));
        lo = sc * std::sinh(t(c.front()) - w) / kMm;
        hi = sc * std::sinh(t(c.back()) + w) / kMm;
      } else {
        const double span = c.back() - c.front();
        lo = c.front() - 0.12 * span;
        hi = c.back() + 0.12 * span;
      }
      any_asinh |= sc > 0;
      body += "set title " + gq(title + (input == 0 ? ": e" : ": e'") + (sc > 0 ? " (asinh axis)" : "")) + "\n";
      body += std::string("set xlabel ") + (input == 0 ? "'e (mm)'" : "\"e' (mm/s)\"") + "\n";
      body += "set ylabel 'membership'\n";
      if (sc > 0)
        body += "set nonlinear x via asinh(x/" + gp(sc) + ") inverse " + gp(sc) + "*sinh(x)\n" +
                "set xrange [" + gp(kMm * lo) + ":" + gp(kMm * hi) + "]\n" + asinh_tics(sc, kMm * lo, kMm * hi);
      else
        body += "unset nonlinear x\nset xrange [" + gp(kMm * lo) + ":" + gp(kMm * hi) + "]\n" +
                tics('x', kMm * lo, kMm * hi, 6);
      // Each set named at its peak (E1..EN, dE1..dEN as in the FLL/FIS exports).
      body += "unset label\n";
      for (std::size_t j = 0; j < c.size(); ++j)
        body += "set label " + std::to_string(j + 1) + " " + gq((input == 0 ? "E" : "dE") + std::to_string(j + 1)) +
                " at " + gp(kMm * c[j]) + ",1.08 center font ',8' tc rgb " + gq(kColor[j % 10]) + "\n";
      body += panel(d, dat, mf_series(c, lo, hi, kMm, sc > 0 ? 24 : 1));
    }
  }
  body += "unset label\nunset nonlinear x\n";
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Membership functions of e (mm) and e' (mm/s): triangles, with shoulders at 1 beyond the outermost "
              "centres, each set named at its peak (E1..EN, dE1..dEN as in the exports); " +
              std::string(any_asinh ? "panels marked asinh have an axis linear near 0 and logarithmic far out "
                                      "(x' = asinh(x/g), g the smallest gap between centres), so the inner sets stay "
                                      "apart; "
                                    : "") +
              in.name + ": " +
              (in.tuned ? "the start set, the heuristic reference when present, and the tuned set"
                        : "the config's set (and its heuristic reference when present)") +
              "; each panel has its own scale.";
  return p;
}

}  // namespace ehs::report
