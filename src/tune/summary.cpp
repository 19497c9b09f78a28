#include "ehs/tune/summary.hpp"


#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/tune/result.hpp"

namespace ehs {

namespace {

std::string g(double v, int prec = 4) { return format_g(v, prec); }

std::string cell(double v, int prec = 4) { return format_g(v, prec, NonFinite::dash); }

/// The tuned point's MSE on the fresh kv perturbations: "median (min–max)".
std::string fresh(const TuneResult& r) {
  if (!r.fresh_perturbations) return "–";
  const Spread& m = r.fresh_perturbations->tuned.mse;
  return cell(m.median) + " (" + cell(m.min) + "–" + cell(m.max) + ")";
}

}  // namespace

nlohmann::json load_result(const std::string& file) {
  nlohmann::json j = read_json_file(file);
  if (!is_tuned_result(j))
    throw ConfigError(file + ": /: is not an ehstune result (expected the JSON that `ehstune tune` writes)");
  return j;
}

TuneResult read_result(const std::string& file) { return tune_result_from_json(load_result(file), file); }

std::string results_table(const std::vector<ResultRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& row : rows) {
    const TuneResult& r = row.result;
    const double ms = r.start.metrics.mse, mt = r.tuned.metrics.mse;
    const double mr = r.reference ? r.reference->metrics.mse : NAN;
    const double cs = r.start.metrics.chattering, ct = r.tuned.metrics.chattering;
    const std::string ratio = std::isnan(mr) || mr <= 0 ? "–" : g(100.0 * mt / mr, 3) + " %";
    const std::string better = ms > 0 ? g(100.0 * (1.0 - mt / ms), 4) + " %" : "–";
    const double spread = r.sensitivity.relative_spread;
    cells.push_back({row.label + (r.complete ? "" : " (incomplete)"), r.method, std::to_string(r.seed),
                     std::to_string(r.starts), cell(ms), cell(mr), cell(mt), ratio, better,
                     cell(cs) + " → " + cell(ct), cell(r.tuned.metrics.effort), std::to_string(r.evaluations),
                     cell(r.wall_time_s, 3), std::isnan(spread) ? "–" : g(100.0 * spread, 2) + " %", fresh(r),
                     !r.constraints || r.constraints->items.empty() ? "–" : (r.feasible() ? "feasible" : "INFEASIBLE")});
  }
  return markdown_table({"result", "method", "seed", "starts", "MSE start (m²)", "MSE heuristic (m²)", "MSE tuned (m²)",
                         "tuned/heuristic", "better than start", "chattering start → tuned (V/s)", "effort tuned (V²)",
                         "evaluations", "wall time (s)", "kv sensitivity (spread)", "MSE fresh median (min–max) (m²)",
                         "constraints"},
                        cells);
}

}  // namespace ehs
