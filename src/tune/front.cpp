#include "ehs/tune/front.hpp"

#include <algorithm>
#include <cmath>

#include "ehs/core/format.hpp"
#include "ehs/eval/evaluator.hpp"

namespace ehs {

std::vector<double> front_levels(double lo, double hi, int k, double extra) {
  std::vector<double> v;
  for (int i = 0; i < k; ++i) v.push_back(k == 1 ? hi : lo + (hi - lo) * static_cast<double>(i) / (k - 1));
  if (k >= 2) v.back() = hi;
  if (extra > lo && extra < hi && std::find(v.begin(), v.end(), extra) == v.end()) v.push_back(extra);
  std::sort(v.begin(), v.end());
  return v;
}

namespace {

nlohmann::json num(const nlohmann::json& d, const char* ptr) {
  const nlohmann::json::json_pointer p(ptr);
  return d.contains(p) ? d.at(p) : nlohmann::json(nullptr);
}

double mean_chattering(const Evaluator& ev, const FuzzySpec* f) {
  const auto ms = ev.evaluate_spec(f);
  return mean_metrics(ms.data(), ms.size()).chattering;
}

nlohmann::json point_of(const nlohmann::json& d, double level) {
  return {{"level", level},
          {"mse", num(d, "/tuned/metrics/mse")},
          {"chattering", num(d, "/tuned/metrics/chattering")},
          {"effort", num(d, "/tuned/metrics/effort")},
          {"objective", num(d, "/tuned/objective")},
          {"feasible", d.value("feasible", true)},
          {"fresh_mse_median", num(d, "/fresh_perturbations/tuned/mse/median")},
          {"fresh_mse_min", num(d, "/fresh_perturbations/tuned/mse/min")},
          {"fresh_mse_max", num(d, "/fresh_perturbations/tuned/mse/max")},
          {"fresh_chattering_median", num(d, "/fresh_perturbations/tuned/chattering/median")},
          {"evaluations", num(d, "/evaluations")}};
}

}  // namespace

nlohmann::json epsilon_front(const Config& c0, const FrontOptions& o) {
  check_tunable(c0, o.tune.method);
  if (find_method(o.tune.method)->library == MethodLibrary::ceres)
    throw ConfigError("--method: \"" + o.tune.method + "\" cannot honour the chattering levels of an epsilon front "
                      "(expected an NLopt method, e.g. cobyla)");
  if (o.levels < 2) throw ConfigError("--levels: is " + std::to_string(o.levels) + " (expected an integer >= 2)");
  if (!c0.tuning.free_outputs)
    throw ConfigError(c0.file + ": /tuning/free: leaves the outputs fixed (expected \"outputs\" free for an epsilon "
                      "front, whose lowest level starts from the outputs at 0)");
  Config base = c0;
  base.tuning.chattering_max = {};
  base.tuning.continuation = 0;  // the levels are the continuation
  const Parameterization par(*base.fuzzy, base.tuning, base.file);
  // The levels start from other sets than the config's: keep the bounds the config's start gives.
  for (const auto& b : par.blocks()) {
    if (b.group == Parameterization::Group::centers_e) base.tuning.max_center_e = b.bound;
    if (b.group == Parameterization::Group::centers_de) base.tuning.max_center_de = b.bound;
    if (b.group == Parameterization::Group::outputs) base.tuning.max_output = b.bound;
  }
  const Evaluator ev(par, training_scenarios(base), objective_spec(base), o.tune.threads);
  const double ch_none = mean_chattering(ev, nullptr);
  const double ch_ref = base.reference ? mean_chattering(ev, &*base.reference) : NAN;

  // The unconstrained optimum sets the top level (and is its point).
  const nlohmann::json top = to_json(tune(base, o.tune));
  const double ch_top = top["tuned"]["metrics"]["chattering"].get<double>();
  const std::vector<double> levels = front_levels(ch_none, std::max(ch_top, ch_none), o.levels, ch_ref);

  // Level 0 starts from the uncompensated loop: the start set with every output 0.
  FuzzySpec from = *base.fuzzy;
  std::fill(from.outputs.begin(), from.outputs.end(), 0.0);
  nlohmann::json points = nlohmann::json::array();
  std::vector<nlohmann::json> docs;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    nlohmann::json d;
    if (i + 1 == levels.size() && levels[i] == ch_top) {
      d = top;
    } else {
      Config c = base;
      c.fuzzy = from;
      c.tuning.chattering_max = {ConstraintLimit::Basis::value, levels[i]};
      d = to_json(tune(c, o.tune));
      // The next level starts here (feasible for it); an infeasible level keeps the old start.
      if (d.value("feasible", false)) from = *parse_config(d, c.file).fuzzy;
    }
    if (o.on_level) o.on_level(i, d);
    points.push_back(point_of(d, levels[i]));
    if (!d.value("complete", true)) break;  // interrupted: the front so far
  }
  std::vector<std::pair<double, double>> pts;
  for (const auto& p : points) {
    const auto& m = p["fresh_mse_median"].is_number() ? p["fresh_mse_median"] : p["mse"];
    pts.push_back({m.is_number() ? m.get<double>() : NAN, p["chattering"].is_number() ? p["chattering"].get<double>() : NAN});
  }
  // Non-dominated in (fresh median MSE, chattering).
  for (std::size_t i = 0; i < pts.size(); ++i) {
    bool dominated = !(std::isfinite(pts[i].first) && std::isfinite(pts[i].second));
    for (std::size_t k = 0; k < pts.size() && !dominated; ++k)
      dominated = k != i && pts[k].first <= pts[i].first && pts[k].second <= pts[i].second &&
                  (pts[k].first < pts[i].first || pts[k].second < pts[i].second);
    points[i]["on_front"] = !dominated;
  }
  const bool complete = points.size() == levels.size();
  return {{"mode", "epsilon"},
          {"config", c0.file},
          {"method", o.tune.method},
          {"seed", o.tune.seed},
          {"starts", o.tune.starts},
          {"max_evals", o.tune.stop.max_evals},
          {"levels", levels},
          {"uncompensated_chattering", ch_none},
          {"reference_chattering", std::isfinite(ch_ref) ? nlohmann::json(ch_ref) : nlohmann::json(nullptr)},
          {"unconstrained", point_of(top, ch_top)},
          {"complete", complete},
          {"points", points}};
}

std::string front_markdown(const nlohmann::json& f) {
  auto cell = [](const nlohmann::json& v) { return v.is_number() ? format_g(v.get<double>(), 4) : std::string("–"); };
  std::string s = "# Epsilon-constraint front: " + f.value("config", std::string("?")) + ", " +
                  f.value("method", std::string("?")) + "\n\nMSE minimized under chattering <= level, " +
                  std::to_string(f["levels"].size()) + " levels from the uncompensated loop (" +
                  cell(f["uncompensated_chattering"]) + " V/s) to the unconstrained optimum (" +
                  cell(f["unconstrained"]["chattering"]) + " V/s), the reference set's " +
                  cell(f["reference_chattering"]) +
                  " V/s among them; each level warm-started from the one below. MSE on 16 fresh kv perturbations "
                  "(median, min-max). On front: not dominated in (fresh median MSE, chattering).\n\n"
                  "\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : f["points"])
    rows.push_back({cell(p["level"]), cell(p["chattering"]), cell(p["mse"]), cell(p["fresh_mse_median"]),
                    cell(p["fresh_mse_min"]) + "–" + cell(p["fresh_mse_max"]), cell(p["effort"]),
                    p["feasible"].get<bool>() ? "yes" : "no", p["on_front"].get<bool>() ? "yes" : ""});
  s += markdown_table({"level (V/s)", "chattering (V/s)", "MSE nominal (m²)", "MSE fresh median (m²)",
                       "fresh min–max (m²)", "effort (V²)", "feasible", "on front"},
                      rows);
  return s;
}

}  // namespace ehs
