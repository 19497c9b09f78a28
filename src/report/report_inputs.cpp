#include <cmath>
#include <filesystem>

#include "ehs/config/run_config.hpp"
#include "ehs/tune/result.hpp"
#include "ehs/tune/summary.hpp"
#include "report_inputs.hpp"

namespace ehs::report {

namespace fs = std::filesystem;

Config with_fuzzy(const Config& c, const std::optional<FuzzySpec>& f) {
  Config r = c;
  r.fuzzy = f;
  return r;
}

/// The start set of a tuned result (see report.hpp): the stored one, else rebuilt
/// (TuneResult::start_fuzzy).
std::optional<FuzzySpec> start_set(const Input& in, std::string& how) {
  try {
    return tune_result_from_json(in.doc, in.file).start_fuzzy(in.file, &how);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

double stored_mse(const json& doc, const std::string& key) {
  if (!doc.contains(key) || !doc[key].contains("metrics") || !doc[key]["metrics"].contains("mse") ||
      !doc[key]["metrics"]["mse"].is_number())
    return NAN;
  return doc[key]["metrics"]["mse"].get<double>();
}

Input load_input(const std::string& file) {
  Input in;
  in.file = file;
  const json j = read_json_file(file);
  in.tuned = is_tuned_result(j);
  if (in.tuned) {
    in.doc = load_result(file);
    in.cfg = parse_config(in.doc, file);
  } else {
    in.cfg = parse_config(j, file);
  }
  in.name = in.cfg.name.empty() ? fs::path(file).stem().string() : in.cfg.name;
  return in;
}

void build_variants(Input& in) {
  const Config& c = in.cfg;
  if (!in.tuned) {
    in.v.push_back({"config", in.name, "", c, {}, {}});
    return;
  }
  const std::string method = in.doc.value("method", "?");
  in.v.push_back({"uncompensated", "uncompensated", "uncompensated", with_fuzzy(c, std::nullopt), {}, {}});
  std::string how;
  if (const auto s = start_set(in, how)) {
    const SetKind k = classify(c, &*s);
    in.v.push_back({"start", k == SetKind::equal ? "start (equal sets)" : "start", "start", with_fuzzy(c, s), {}, {}});
    in.start_source = how;
  } else {
    in.notes.push_back("The start set could not be recovered (no `start.fuzzy`, no matching config file, no "
                       "recorded parameters): it is left out of the plots.");
  }
  if (c.reference && in.doc.contains("reference"))
    in.v.push_back({"heuristic", "heuristic (reference)", "reference", with_fuzzy(c, c.reference), {}, {}});
  in.v.push_back({"tuned", "tuned (" + method + ")", "tuned", c, {}, {}});
}

void simulate_all(Input& in) {
  for (auto& v : in.v) v.sim = run_config(v.cfg, v.trace);
  if (!in.tuned) return;
  if (!in.cfg.scenarios_json.is_null()) {
    const std::size_t n = in.cfg.train.size();
    in.notes.push_back(n == 1 ? std::string("The result's metrics are those of its training scenario; the plots show "
                                            "the nominal config.")
                              : "The result's metrics are means over its " + std::to_string(n) +
                                    " training scenarios; the plots show the nominal config only.");
    return;
  }
  std::vector<std::string> same, differ;
  for (const auto& v : in.v) {
    const double s = stored_mse(in.doc, v.doc_key);
    if (!std::isfinite(s)) continue;
    if (v.sim.mse == s) same.push_back(v.key);
    else
      differ.push_back(v.key + " " + fmtg(v.sim.mse, 6) + " m² (stored " + fmtg(s, 6) + " m²)");
  }
  std::string n = "Re-simulated for the plots: ";
  if (!same.empty()) {
    n += "the MSE of ";
    for (std::size_t i = 0; i < same.size(); ++i) n += (i ? ", " : "") + same[i];
    n += " equals the stored value bit for bit";
  }
  if (!differ.empty()) {
    n += std::string(same.empty() ? "" : "; ") + "differs: ";
    for (std::size_t i = 0; i < differ.size(); ++i) n += (i ? ", " : "") + differ[i];
    n += " (the tables show the stored values; some closed loops are chaotic, docs/MODEL.md section 8, so a "
         "start set rebuilt to the last bit can move the MSE)";
  }
  in.notes.push_back(n + ".");
}

}  // namespace ehs::report
