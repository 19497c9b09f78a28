#include <cmath>
#include <filesystem>

#include "ehs/sim/run.hpp"
#include "ehs/tune/parameterization.hpp"
#include "ehs/tune/summary.hpp"
#include "report_inputs.hpp"

namespace ehs::report {

namespace fs = std::filesystem;

Config with_fuzzy(const Config& c, const std::optional<FuzzySpec>& f) {
  Config r = c;
  r.fuzzy = f;
  return r;
}

/// The start set of a tuned result (see report.hpp).
std::optional<FuzzySpec> start_set(const Input& in, std::string& how) {
  const json& doc = in.doc;
  if (doc.contains("start") && doc["start"].contains("fuzzy")) {
    json j = doc["config"];
    j["fuzzy"] = doc["start"]["fuzzy"];
    const Config s = parse_config(j, in.file);
    how = "the result's stored start set";
    return s.fuzzy;
  }
  if (!in.cfg.fuzzy) return std::nullopt;
  // Rebuild from the recorded start values of the free parameters.
  std::optional<FuzzySpec> rebuilt;
  try {
    TuningSpec t = in.cfg.tuning;
    t.min_gap_fraction = 0;  // bounds only matter to the search; keep every tuned value admissible
    t.max_center_e = t.max_center_de = 0;
    t.max_output = 0;
    double dmax = 0;
    for (double d : in.cfg.fuzzy->outputs) dmax = std::max(dmax, std::fabs(d));
    if (!(dmax > 0)) t.max_output = 1;
    const Parameterization par(*in.cfg.fuzzy, t, in.file);
    const auto names = par.names();
    if (doc.contains("parameters") && doc["parameters"].is_array() && doc["parameters"].size() == par.dim()) {
      std::vector<double> x;
      bool ok = true;
      for (std::size_t i = 0; i < par.dim(); ++i) {
        const json& p = doc["parameters"][i];
        ok &= p.value("name", "") == names[i] && p.contains("start") && p["start"].is_number();
        if (ok) x.push_back(p["start"].get<double>());
      }
      if (ok) rebuilt = par.to_spec(x);
    }
  } catch (const std::exception&) {
    rebuilt.reset();
  }
  // Prefer the config file the tuning started from, when it still holds that start.
  if (doc.contains("config_file") && doc["config_file"].is_string()) {
    const fs::path cf = doc["config_file"].get<std::string>();
    std::vector<fs::path> cands;
    if (cf.is_absolute()) {
      cands.push_back(cf);
    } else {
      cands.push_back(cf);
      for (fs::path d = fs::absolute(in.file).parent_path(); !d.empty(); d = d.parent_path()) {
        cands.push_back(d / cf);
        if (d == d.root_path()) break;
      }
    }
    for (const auto& p : cands) {
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) continue;
      try {
        const Config c = load_config(p.string());
        if (!c.fuzzy) continue;
        if (rebuilt && !same_set(*rebuilt, *c.fuzzy, 1e-9)) continue;
        if (!rebuilt && !(c.fuzzy->rules == in.cfg.fuzzy->rules &&
                          c.fuzzy->centers_e.size() == in.cfg.fuzzy->centers_e.size()))
          continue;
        how = "its config file `" + doc["config_file"].get<std::string>() + "`";
        return c.fuzzy;
      } catch (const std::exception&) {
        continue;
      }
    }
  }
  if (rebuilt) {
    how = "rebuilt from the recorded start parameters";
    return rebuilt;
  }
  return std::nullopt;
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
  in.tuned = j.is_object() && j.contains("tool") && j.contains("tuned");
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
