#include "ehs/batch/pareto_batch.hpp"

#include <cmath>
#include <filesystem>

#include "batch_text.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/eval/parameterization.hpp"

namespace ehs {

namespace fs = std::filesystem;
using namespace batch_text;

std::vector<double> pareto_weights(int k, double w_max) {
  std::vector<double> w{0.0};
  if (k < 2) return w;
  if (k == 2) {
    w.push_back(w_max);
    return w;
  }
  for (int i = 0; i < k - 1; ++i) w.push_back(w_max / 1000.0 * std::pow(1000.0, static_cast<double>(i) / (k - 2)));
  w.back() = w_max;
  return w;
}

namespace {

Metrics start_metrics(const Config& c, int threads) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: missing (expected a fuzzy section to start the tuning from)");
  const Evaluator ev(Parameterization::none(), training_scenarios(c), objective_spec(c), threads);
  const std::vector<Metrics> ms = ev.evaluate_spec(&*c.fuzzy);
  return mean_metrics(ms.data(), ms.size());
}

double w_max_of(const Config& c, const Metrics& m) {
  if (!(m.chattering > 0) || !std::isfinite(m.chattering) || !std::isfinite(m.mse))
    throw ConfigError(c.file + ": /fuzzy: the start point's chattering is " + g(m.chattering) +
                      " V/s, so no default weight follows from it (expected --w-max W)");
  return 10.0 * m.mse / m.chattering;
}

}  // namespace

double default_w_max(const Config& c, int threads) { return w_max_of(c, start_metrics(c, threads)); }

ParetoPlan plan_pareto(const std::string& config_file, const ParetoOptions& o) {
  if (!is_method(o.method)) throw ConfigError(unknown_method_message(o.method));
  if (o.weights < 2) throw ConfigError("--weights: is " + std::to_string(o.weights) + " (expected an integer >= 2)");
  if (!(o.w_max >= 0) || !std::isfinite(o.w_max))
    throw ConfigError("--w-max: is " + g(o.w_max) + " (expected a finite number > 0, or 0 for the default)");
  ParetoPlan p;
  p.config_file = config_file;
  p.options = o;
  const Config base = load_config(config_file);
  const Metrics m = start_metrics(base, o.threads);
  p.start_mse = m.mse;
  p.start_chattering = m.chattering;
  p.w_max_derived = !(o.w_max > 0);
  p.w_max = p.w_max_derived ? w_max_of(base, m) : o.w_max;
  p.weights = pareto_weights(o.weights, p.w_max);
  const std::string stem = fs::path(config_file).stem().string();
  p.batch.out_dir = o.out_dir.empty() ? (fs::path("results") / "pareto" / (stem + "." + o.method)).string() : o.out_dir;
  StopCriteria stop;
  stop.max_evals = o.max_evals;
  stop.xtol_rel = o.xtol_rel;
  stop.ftol_rel = o.ftol_rel;
  for (std::size_t i = 0; i < p.weights.size(); ++i) {
    const nlohmann::json ov = {{"tuning", {{"w_chattering", p.weights[i]}}}};
    p.batch.jobs.push_back(make_job(config_file, ov, o.method, o.seed, o.starts, stop,
                                    stem + "." + o.method + ".w" + std::to_string(i), ""));
  }
  return p;
}

std::vector<bool> non_dominated(const std::vector<std::pair<double, double>>& pts) {
  auto finite = [](const std::pair<double, double>& q) { return std::isfinite(q.first) && std::isfinite(q.second); };
  std::vector<bool> front(pts.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!finite(pts[i])) continue;
    bool dominated = false;
    for (std::size_t k = 0; k < pts.size() && !dominated; ++k) {
      if (k == i || !finite(pts[k])) continue;
      dominated = pts[k].first <= pts[i].first && pts[k].second <= pts[i].second &&
                  (pts[k].first < pts[i].first || pts[k].second < pts[i].second);
    }
    front[i] = !dominated;
  }
  return front;
}

nlohmann::json pareto_json(const ParetoPlan& p, const BatchReport& r) {
  const Batch& b = p.batch;
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const nlohmann::json& res = i < r.jobs.size() ? r.jobs[i].result : nlohmann::json();
    const auto mse = number_at(res, "/tuned/metrics/mse"), ch = number_at(res, "/tuned/metrics/chattering");
    pts.push_back({mse.is_number() ? mse.get<double>() : NAN, ch.is_number() ? ch.get<double>() : NAN});
  }
  const std::vector<bool> front = non_dominated(pts);
  nlohmann::json points = nlohmann::json::array();
  bool all_complete = true;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const nlohmann::json& res = i < r.jobs.size() ? r.jobs[i].result : nlohmann::json();
    const nlohmann::json* c = at(res, "/complete");
    const bool complete = c && c->is_boolean() && c->get<bool>();
    all_complete &= complete;
    points.push_back({{"job", b.jobs[i].name},
                      {"w", p.weights[i]},
                      {"mse", number_at(res, "/tuned/metrics/mse")},
                      {"chattering", number_at(res, "/tuned/metrics/chattering")},
                      {"effort", number_at(res, "/tuned/metrics/effort")},
                      {"objective", number_at(res, "/tuned/objective")},
                      {"complete", complete},
                      {"file", res.is_object() ? nlohmann::json(relative_to(r.jobs[i].file, b.out_dir))
                                               : nlohmann::json(nullptr)},
                      {"on_front", static_cast<bool>(front[i])}});
  }
  const ParetoOptions& o = p.options;
  return {{"config", p.config_file},
          {"method", o.method},
          {"seed", o.seed},
          {"starts", o.starts},
          {"max_evals", o.max_evals},
          {"w_max", p.w_max},
          {"w_max_source", p.w_max_derived ? "10 * MSE / chattering of the start point" : "--w-max"},
          {"start", {{"mse", p.start_mse}, {"chattering", p.start_chattering}}},
          {"complete", all_complete},
          {"points", points}};
}

std::string pareto_markdown(const nlohmann::json& pj) {
  std::string s = "# Pareto front: " + pj.value("config", std::string("?")) + ", " + pj.value("method", std::string("?")) +
                  "\n\nMSE against chattering for " + std::to_string(pj["points"].size()) +
                  " weights w of the chattering term (w_max " + cell(pj["w_max"]) + "; start point: MSE " +
                  cell(pj["start"]["mse"]) + " m², chattering " + cell(pj["start"]["chattering"]) +
                  " V/s). On the front: not dominated in (MSE, chattering).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& pt : pj["points"])
    rows.push_back({cell(pt["w"], 4), cell(pt["mse"]), cell(pt["chattering"]), cell(pt["effort"]), cell(pt["objective"]),
                    pt["on_front"].get<bool>() ? "yes" : "", pt["complete"].get<bool>() ? "yes" : "no", cell(pt["file"])});
  s += markdown_table({"w (m² per V/s)", "MSE (m²)", "chattering (V/s)", "effort (V²)", "objective", "on front",
                       "complete", "file"},
                      rows);
  return s;
}

std::pair<std::string, std::string> write_pareto(const ParetoPlan& p, const BatchReport& r) {
  const nlohmann::json pj = pareto_json(p, r);
  const std::string fj = (fs::path(p.batch.out_dir) / "pareto.json").string();
  const std::string fm = (fs::path(p.batch.out_dir) / "pareto.md").string();
  write_file_atomic(fj, pj.dump(2) + "\n");
  write_file_atomic(fm, pareto_markdown(pj));
  return {fj, fm};
}


}  // namespace ehs
