#include <algorithm>

#include "plot.hpp"

namespace ehs::report {

/// The headline: every compensator of the inputs in the MSE-chattering plane (log-log), by kind
/// (uncompensated, the study's equal and heuristic sets, tuned, others) and controller, with the
/// non-dominated tuned results of each controller joined (the front, where there are two).
Plot tradeoff_plot(const std::vector<Input>& inputs) {
  Plot p;
  p.name = "mse_chattering";
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const char* kinds[] = {"uncompensated", "equal sets (study)", "heuristic sets (study)", "tuned", "other sets"};
  const char* kind_color[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd"};
  const int fam_pt[] = {7, 5, 9};  // FL circle, SM (sat) square, SM (sign) triangle
  struct Point {
    int kind, fam;
    double mse, chat;
    std::string label;
  };
  std::vector<Point> pts;
  for (const auto& in : inputs)
    for (const auto& v : in.v) {
      const Numbers n = numbers_of(in, v, inputs);
      if (!(n.mse > 0) || !(n.chat > 0)) continue;  // log axes
      const FuzzySpec* f = v.cfg.fuzzy ? &*v.cfg.fuzzy : nullptr;
      const SetKind k = classify(v.cfg, f);
      const int kind = v.key == "tuned" ? 3 : !f ? 0 : k == SetKind::equal ? 1 : k == SetKind::heuristic ? 2 : 4;
      const int fam = static_cast<int>(family_of(v.cfg));
      bool dup = false;
      for (const auto& q : pts) dup |= q.kind == kind && q.fam == fam && q.mse == n.mse && q.chat == n.chat;
      // Labels: a tuned result or a plain config by its input, an uncompensated controller by its name.
      const std::string label = v.key == "tuned" || v.key == "config" ? in.label
                                : !f ? std::string(family_name(family_of(v.cfg))) + ", no fuzzy"
                                     : std::string();
      if (!dup) pts.push_back({kind, fam, n.mse, n.chat, label});
    }
  if (pts.empty()) return p;
  std::vector<Series> ss;
  for (int fam = 0; fam < 3; ++fam) {
    // The front: tuned points of this controller that no other tuned point beats in both.
    std::vector<Pt> front;
    for (const auto& a : pts) {
      if (a.kind != 3 || a.fam != fam) continue;
      bool dominated = false;
      for (const auto& b : pts)
        dominated |= b.kind == 3 && b.fam == fam && b.mse <= a.mse && b.chat <= a.chat && (b.mse < a.mse || b.chat < a.chat);
      if (!dominated) front.push_back({a.mse, a.chat});
    }
    std::sort(front.begin(), front.end(), [](const Pt& a, const Pt& b) { return a.x < b.x; });
    if (front.size() >= 2)
      ss.push_back({std::string("front of the tuned ") + family_name(static_cast<Family>(fam)) + " results", "#888888",
                    front, 1.2, 2});
  }
  for (int kind = 0; kind < 5; ++kind)
    for (int fam = 0; fam < 3; ++fam) {
      Series s{std::string(kinds[kind]) + ", " + family_name(static_cast<Family>(fam)), kind_color[kind], {}, 1.0, 1,
               "points pt " + std::to_string(fam_pt[fam]) + " ps 1.6"};
      for (const auto& q : pts)
        if (q.kind == kind && q.fam == fam) s.pts.push_back({q.mse, q.chat});
      if (!s.pts.empty()) ss.push_back(s);
    }
  // Labels above and below their points by turns (in MSE order), so neighbours do not overlap.
  std::vector<const Point*> lab;
  for (const auto& q : pts)
    if (!q.label.empty()) lab.push_back(&q);
  std::sort(lab.begin(), lab.end(), [](const Point* a, const Point* b) { return a->mse < b->mse; });
  std::string labels;
  for (std::size_t i = 0; i < lab.size(); ++i)
    labels += "set label " + std::to_string(i + 1) + " " + gq(lab[i]->label) + " at " + gp(lab[i]->mse) + "," +
              gp(lab[i]->chat) + (i % 2 ? " offset 1,-0.9" : " offset 1,0.8") + " font ',8' tc rgb '#444444'\n";
  p.body = std::string(kPrologue) +
           // gnuplot puts a key below over the x label: the x axis is named in the title instead.
           "set title 'Tracking MSE (x axis, m²) against chattering, log scales: every compensator here'\n"
           "unset xlabel\nset ylabel 'chattering (V/s, log scale; lower is "
           "calmer)'\nset logscale xy\nset format x '%.0e'\nset format y '%g'\nset offsets graph 0.05, graph 0.12, "
           "graph 0.1, graph 0.1\nset key below horizontal maxcols 3 font ',9' samplen 2\nset rmargin 4\n" +
           labels + panel(d, dat, ss) + "unset label\n";
  p.data = d.text();
  p.caption = "Headline: the tracking MSE (m²) and the chattering (mean |Δsat(u)| per second, V/s) of every "
              "compensator in this report, both on log scales: colour = which compensator (uncompensated controller, "
              "the study's equal and heuristic sets, the tuned result, other sets), marker = controller (circle FL, "
              "square SM (sat), triangle SM (sign)); tuned and uncompensated points are labelled with their input. "
              "Down and left is better on both; the dashed grey line joins the tuned results of one controller that "
              "no other tuned result beats on both (the front), where there are two or more.";
  return p;
}

}  // namespace ehs::report
