#include "ehs/tune/summary.hpp"


#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/tune/result.hpp"

namespace ehs {

namespace {

std::string g(double v, int prec = 4) { return format_g(v, prec); }

double num(const nlohmann::json& j, const char* a, const char* b) {
  if (!j.contains(a) || !j[a].contains(b) || !j[a][b].is_number()) return NAN;
  return j[a][b].get<double>();
}

std::string cell(double v, int prec = 4) { return format_g(v, prec, NonFinite::dash); }

/// The tuned point's MSE on the fresh kv perturbations: "median (min–max)".
std::string fresh(const nlohmann::json& j) {
  const nlohmann::json::json_pointer p("/fresh_perturbations/tuned/mse");
  if (!j.contains(p)) return "–";
  const auto& m = j.at(p);
  auto v = [&](const char* k) { return m.contains(k) && m[k].is_number() ? m[k].get<double>() : NAN; };
  return cell(v("median")) + " (" + cell(v("min")) + "–" + cell(v("max")) + ")";
}

}  // namespace

nlohmann::json load_result(const std::string& file) {
  nlohmann::json j = read_json_file(file);
  if (!is_tuned_result(j))
    throw ConfigError(file + ": /: is not an ehstune result (expected the JSON that `ehstune tune` writes)");
  return j;
}

std::string results_table(const std::vector<ResultRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows) {
    const auto& j = r.result;
    const double ms = num(j["start"], "metrics", "mse"), mt = num(j["tuned"], "metrics", "mse");
    const double mr = j.contains("reference") ? num(j["reference"], "metrics", "mse") : NAN;
    const double cs = num(j["start"], "metrics", "chattering"), ct = num(j["tuned"], "metrics", "chattering");
    const double et = num(j["tuned"], "metrics", "effort");
    const std::string ratio = std::isnan(mr) || mr <= 0 ? "–" : g(100.0 * mt / mr, 3) + " %";
    const std::string better = ms > 0 ? g(100.0 * (1.0 - mt / ms), 4) + " %" : "–";
    const std::string flag = j.value("complete", true) ? "" : " (incomplete)";
    const double spread = j.contains("sensitivity") ? j["sensitivity"].value("relative_spread", NAN) : NAN;
    cells.push_back({r.label + flag, j.value("method", "?"), std::to_string(j.value("seed", 0ULL)),
                     std::to_string(j.value("starts", 1)), cell(ms), cell(mr), cell(mt), ratio, better,
                     cell(cs) + " → " + cell(ct), cell(et), std::to_string(j.value("evaluations", 0L)),
                     cell(j.value("wall_time_s", NAN), 3), std::isnan(spread) ? "–" : g(100.0 * spread, 2) + " %",
                     fresh(j),
                     !j.contains("constraints") || j["constraints"]["items"].empty()
                         ? "–"
                         : (j.value("feasible", true) ? "feasible" : "INFEASIBLE")});
  }
  return markdown_table({"result", "method", "seed", "starts", "MSE start (m²)", "MSE heuristic (m²)", "MSE tuned (m²)",
                         "tuned/heuristic", "better than start", "chattering start → tuned (V/s)", "effort tuned (V²)",
                         "evaluations", "wall time (s)", "kv sensitivity (spread)", "MSE fresh median (min–max) (m²)",
                         "constraints"},
                        cells);
}

}  // namespace ehs
