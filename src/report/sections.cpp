#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ehs/config/enum_names.hpp"
#include "plot.hpp"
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
  const TuneResult& d = *in.result;
  const std::string& method = d.method;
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
  const std::size_t nfree = d.parameters.size();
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
  const StopCriteria& sc = d.stop;
  std::string stop = "at most " + std::to_string(sc.max_evals) + " evaluations per start";
  if (sc.xtol_rel > 0) stop += ", xtol_rel " + fmtg(sc.xtol_rel, 3);
  if (sc.ftol_rel > 0) stop += ", ftol_rel " + fmtg(sc.ftol_rel, 3);
  if (sc.max_time_s > 0) stop += ", at most " + fmtg(sc.max_time_s, 3) + " s";
  rows.push_back({"method", method + ", seed " + std::to_string(d.seed) + ", " + std::to_string(d.starts) +
                                " start(s); " + stop});
  const KvSensitivity& se = d.sensitivity;
  rows.push_back({"kv sensitivity", "MSE " + fmt_mse(se.mse_min) + " to " + fmt_mse(se.mse_max) +
                                        " m² under kv × (1 ± 1e-9), spread " + fmt_pct(se.relative_spread) +
                                        " of the nominal " + fmt_mse(se.mse_nominal) + " m²"});
  doc.paragraph("What was optimised (from the result's `config.tuning`, `parameters` and `stop_criteria`):");
  doc.table({"setting", "value"}, rows);
  if (nfree > 0) {
    std::vector<std::vector<std::string>> pr;
    for (const ParameterResult& p : d.parameters)
      pr.push_back({"`" + p.name + "`", fmtg(p.lower, 4), fmtg(p.upper, 4), fmtg(p.start, 6), fmtg(p.tuned, 6)});
    doc.table({"free value", "lower bound", "upper bound", "start", "tuned"}, pr);
  }
}

std::string inputs_kind(const Input& in) {
  std::string ctrl = family_name(family_of(in.cfg));
  if (in.identified) return "identification result (fitted config), " + ctrl + (in.cfg.fuzzy ? set_suffix(*in.cfg.fuzzy) : "");
  if (!in.tuned) return "config, " + ctrl + (in.cfg.fuzzy ? set_suffix(*in.cfg.fuzzy) : "");
  return "tuned result, " + ctrl + set_suffix(*in.cfg.fuzzy);
}

namespace {
std::string fixed3(double v) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return std::string(b) == "-0.000" ? "0.000" : b;
}
}  // namespace

void identification_section(Document& doc, const Input& in) {
  const json& id = in.ident;
  auto num = [](const json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  };
  auto str = [](const json& j, const char* key, const std::string& dflt) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : dflt;
  };
  doc.heading(3, "Identification");
  std::string intro = "`ehstune identify` fitted the plant of this config to measured records";
  if (id.contains("segment_s") && id["segment_s"].is_number())
    intro += " (multiple shooting over " + fmtg(num(id, "segment_s"), 4) + " s segments";
  if (id.contains("segments") && id["segments"].is_number()) intro += ", " + fmtg(num(id, "segments"), 6) + " of them";
  intro += id.contains("segment_s") ? ")" : "";
  if (id.contains("starts") && id["starts"].is_number())
    intro += ", from " + fmtg(num(id, "starts"), 3) + " start(s), best start " + fmtg(num(id, "best_start"), 3);
  intro += ". Standard errors are Gauss-Newton (segment states marginalised, scaled by the residual variance); a "
           "parameter the data do not determine is flagged not identifiable and held at its start value.";
  doc.paragraph(intro);
  std::vector<std::vector<std::string>> rows;
  if (id.contains("parameters") && id["parameters"].is_array())
    for (const json& p : id["parameters"]) {
      if (!p.is_object()) continue;
      const bool ok = p.value("identifiable", false);
      const double est = num(p, "estimate"), se = num(p, "std_error");
      std::string flag = ok ? "yes" : "no: " + str(p, "note", "not identifiable");
      if (ok && p.value("at_bound", false)) flag += " (at a bound)";
      rows.push_back({str(p, "name", "?"), str(p, "unit", ""), fmtg(num(p, "start"), 6), fmtg(est, 6),
                      ok ? fmtg(se, 3) : "–", ok && est != 0 ? fmt_pct(se / std::fabs(est)) : "–", flag});
    }
  doc.table({"parameter", "unit", "start", "estimate", "std error", "relative", "identifiable"}, rows);

  auto fits = [&](const char* key) {
    std::vector<std::vector<std::string>> r;
    if (id.contains(key) && id[key].is_object())
      for (const auto& [ch, f] : id[key].items()) {
        if (!f.is_object()) continue;
        r.push_back({ch, fmtg(num(f, "rms"), 4) + " " + str(f, "unit", ""), fmtg(num(f, "percent_of_signal"), 3) + " %",
                     fmtg(num(f, "signal_rms"), 4) + " " + str(f, "unit", ""), fmtg(num(f, "samples"), 9)});
      }
    return r;
  };
  std::vector<std::vector<std::string>> fr;
  for (auto r : fits("fit")) fr.push_back({"fit", r[0], r[1], r[2], r[3], r[4]});
  std::string source;
  if (id.contains("validation_source") && id["validation_source"].is_array())
    for (const auto& s : id["validation_source"])
      if (s.is_string()) source += (source.empty() ? "" : "; ") + s.get<std::string>();
  for (auto r : fits("validation")) fr.push_back({"validation (held out)", r[0], r[1], r[2], r[3], r[4]});
  doc.paragraph("Residuals (model - measured) per channel: on the fitted data and on held-out data" +
                (source.empty() ? std::string(" (none)") : " (" + source + "), with the fitted plant held and only the "
                                                           "segment states estimated") +
                ". A fit at the noise floor has a residual RMS equal to the measurement noise, and the same on the "
                "held-out part.");
  doc.table({"data", "channel", "residual RMS", "% of signal", "signal RMS", "samples"}, fr);

  if (id.contains("correlation") && id["correlation"].is_object()) {
    const json& c = id["correlation"];
    std::vector<std::string> names;
    if (c.contains("names") && c["names"].is_array())
      for (const auto& n : c["names"]) names.push_back(n.is_string() ? n.get<std::string>() : "?");
    if (!names.empty() && c.contains("matrix") && c["matrix"].is_array()) {
      std::vector<std::string> head{"correlation"};
      for (std::size_t i = 0; i < names.size(); ++i) head.push_back(std::to_string(i + 1));
      std::vector<std::vector<std::string>> cr;
      for (std::size_t i = 0; i < names.size() && i < c["matrix"].size(); ++i) {
        std::vector<std::string> row{std::to_string(i + 1) + " " + names[i]};
        const json& mr = c["matrix"][i];
        for (std::size_t k = 0; k < names.size(); ++k)
          row.push_back(mr.is_array() && k < mr.size() && mr[k].is_number() ? fixed3(mr[k].get<double>()) : "–");
        cr.push_back(row);
      }
      doc.paragraph("Correlation matrix of the identifiable parameters' estimates (columns numbered as the rows); "
                    "|r| near 1 means the data determine mainly a combination of the two.");
      doc.table(head, cr);
    }
  }
  if (in.ident_traces.size() > kMaxIdentFigures)
    doc.paragraph("The identification result holds " + std::to_string(in.ident_traces.size()) +
                  " record parts; the first " + std::to_string(kMaxIdentFigures) + " are plotted.");
}

}  // namespace ehs::report
