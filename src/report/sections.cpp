#include <algorithm>
#include <cmath>

#include "ehs/config/enum_names.hpp"
#include "report_inputs.hpp"

namespace ehs::report {

void sets_table(Document& doc, const Input& in) {
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const std::string& name, const FuzzySpec& f) {
    rows.push_back({name, std::string(name_of(f.rules)) + ", " + name_of(f.tnorm), fmt_list(f.centers_e),
                    fmt_list(f.centers_de), fmt_list(f.outputs)});
  };
  for (const auto& v : in.v)
    if (v.cfg.fuzzy) add(v.title, *v.cfg.fuzzy);
  if (!in.tuned && in.cfg.reference) add("heuristic (reference)", *in.cfg.reference);
  if (rows.empty()) return;
  doc.table({"set", "rules, t-norm", "centres of e (m)", "centres of e' (m/s)", "outputs D"}, rows);
}

/// What a tuned result optimised, read from its own document (config.tuning, parameters,
/// stop_criteria, method): the objective, the rule base, the free values with their symmetry,
/// bounds and constraints, the stop criteria; then one row per free value.
void optimisation_section(Document& doc, const Input& in) {
  const Config& c = in.cfg;
  const TuningSpec& t = c.tuning;
  const json& d = in.doc;
  const std::string method = d.value("method", "?");
  const bool ceres = method.rfind("ceres", 0) == 0;
  std::vector<std::vector<std::string>> rows;
  // Objective.
  std::string obj = ceres ? "least squares on the sampled tracking errors, residuals r_k = e_k/√(n·S) over n samples "
                            "and S scenarios, so the Ceres cost is MSE/2 (the chattering and effort weights do not "
                            "apply)"
                          : "MSE (m²)";
  if (!ceres) {
    if (t.w_chattering > 0) obj += " + " + fmtg(t.w_chattering, 4) + " m²/(V/s) × chattering (V/s)";
    if (t.w_effort > 0) obj += " + " + fmtg(t.w_effort, 4) + " m²/V² × effort (V²)";
    if (t.w_chattering == 0 && t.w_effort == 0) obj += " alone (weights w_chattering = w_effort = 0)";
  }
  rows.push_back({"objective (minimised)", obj});
  rows.push_back({"diverged run", "objective = " + fmtg(t.divergence_penalty, 4) +
                                      " m² × (2 - t_div/T), worse than any run that finishes"});
  if (!c.scenarios_json.is_null()) {
    std::string agg = name_of(c.scenarios.aggregate);
    if (c.scenarios.aggregate == Aggregate::cvar) agg += " (mean of the worst " + fmtg(c.scenarios.cvar_alpha, 3) + " fraction)";
    rows.push_back({"scenarios", std::to_string(c.train.size()) + " training scenario(s), objective aggregated by " +
                                     agg + (c.validation.empty() ? std::string()
                                                                 : "; " + std::to_string(c.validation.size()) +
                                                                       " held-out validation scenario(s), not optimised")});
  } else {
    rows.push_back({"scenarios", "the nominal plant only"});
  }
  if (c.fuzzy) {
    const FuzzySpec& f = *c.fuzzy;
    rows.push_back({"rule base", std::string(name_of(f.rules)) + ", t-norm " + name_of(f.tnorm) + ", " +
                                     std::to_string(f.centers_e.size()) + " sets of e × " +
                                     std::to_string(f.centers_de.size()) + " sets of e', " +
                                     std::to_string(f.rule_outputs().size()) + " rule outputs"});
  }
  std::string groups;
  if (t.free_centers_e) groups += "centres of e";
  if (t.free_centers_de) groups += std::string(groups.empty() ? "" : ", ") + "centres of e'";
  if (t.free_outputs) groups += std::string(groups.empty() ? "" : ", ") + "rule outputs D";
  const std::size_t nfree = d.contains("parameters") && d["parameters"].is_array() ? d["parameters"].size() : 0;
  rows.push_back({"free values", std::to_string(nfree) + " (" + (groups.empty() ? "none" : groups) +
                                     "); the other values stay as in the start set. Centres are tuned as positive "
                                     "increments c_k - c_(k-1), so they stay sorted"});
  rows.push_back({"symmetry", t.odd ? "odd: c_(-k) = -c_k and D_(-k) = -D_k, the middle centre fixed at 0 (only one "
                                      "half is free)"
                                    : "free: every centre and output on its own"});
  // Effective bounds (0 in the config = 4 × the start's outermost value).
  const Variant* st = in.find("start");
  const FuzzySpec* s0 = st && st->cfg.fuzzy ? &*st->cfg.fuzzy : nullptr;
  auto outer = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::fabs(x));
    return m;
  };
  auto bound = [&](double cfg, const std::vector<double>* start, const char* unit) {
    if (cfg > 0) return fmtg(cfg, 4) + " " + unit + " (set)";
    if (!start) return std::string("4 × the start's outermost value");
    return fmtg(4.0 * outer(*start), 4) + " " + unit + " (4 × the start's " + fmtg(outer(*start), 4) + ")";
  };
  std::string b;
  if (t.free_centers_e) b += "outermost centre of e within ±" + bound(t.max_center_e, s0 ? &s0->centers_e : nullptr, "m");
  if (t.free_centers_de)
    b += std::string(b.empty() ? "" : "; ") + "outermost centre of e' within ±" +
         bound(t.max_center_de, s0 ? &s0->centers_de : nullptr, "m/s");
  if (t.free_outputs)
    b += std::string(b.empty() ? "" : "; ") + "every output D within ±" +
         bound(t.max_output, s0 ? &s0->outputs : nullptr, c.spec.controller.type == ControllerType::fl ? "V" : "m/s³");
  if (t.free_centers_e || t.free_centers_de)
    b += "; neighbouring centres at least " + fmtg(t.min_gap_fraction, 3) + " × the bound apart";
  rows.push_back({"bounds", b.empty() ? "–" : b});
  rows.push_back({"constraints", t.order_constraints
                                     ? "the sum of the increments (the outermost centre) ≤ its bound, as an inequality "
                                       "constraint (order_constraints; COBYLA and ISRES honour it)"
                                     : "none beyond the bounds (order_constraints off: a single increment can reach the "
                                       "bound, and the sum may pass it)"});
  std::string stop;
  if (d.contains("stop_criteria") && d["stop_criteria"].is_object()) {
    const json& sc = d["stop_criteria"];
    stop = "at most " + std::to_string(sc.value("max_evals", 0L)) + " evaluations per start";
    if (sc.value("xtol_rel", 0.0) > 0) stop += ", xtol_rel " + fmtg(sc.value("xtol_rel", 0.0), 3);
    if (sc.value("ftol_rel", 0.0) > 0) stop += ", ftol_rel " + fmtg(sc.value("ftol_rel", 0.0), 3);
    if (sc.value("max_time_s", 0.0) > 0) stop += ", at most " + fmtg(sc.value("max_time_s", 0.0), 3) + " s";
  }
  rows.push_back({"method", method + ", seed " + std::to_string(d.value("seed", 0ULL)) + ", " +
                                std::to_string(d.value("starts", 1)) + " start(s)" + (stop.empty() ? "" : "; " + stop)});
  if (d.contains("sensitivity") && d["sensitivity"].is_object()) {
    const json& se = d["sensitivity"];
    rows.push_back({"kv sensitivity", "MSE " + fmt_mse(se.value("mse_min", NAN)) + " to " +
                                          fmt_mse(se.value("mse_max", NAN)) + " m² under kv × (1 ± 1e-9), spread " +
                                          fmt_pct(se.value("relative_spread", NAN)) + " of the nominal " +
                                          fmt_mse(se.value("mse_nominal", NAN)) + " m²"});
  }
  doc.paragraph("What was optimised (from the result's `config.tuning`, `parameters` and `stop_criteria`):");
  doc.table({"setting", "value"}, rows);
  if (nfree > 0) {
    std::vector<std::vector<std::string>> pr;
    for (const auto& p : d["parameters"])
      pr.push_back({"`" + p.value("name", "?") + "`", fmtg(p.value("lower", NAN), 4), fmtg(p.value("upper", NAN), 4),
                    fmtg(p.value("start", NAN), 6), fmtg(p.value("tuned", NAN), 6)});
    doc.table({"free value", "lower bound", "upper bound", "start", "tuned"}, pr);
  }
}

std::string inputs_kind(const Input& in) {
  std::string ctrl = family_name(family_of(in.cfg));
  if (!in.tuned) return "config, " + ctrl + (in.cfg.fuzzy ? set_suffix(*in.cfg.fuzzy) : "");
  return "tuned result, " + ctrl + set_suffix(*in.cfg.fuzzy);
}

}  // namespace ehs::report
