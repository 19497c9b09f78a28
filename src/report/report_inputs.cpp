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
    return in.result->start_fuzzy(in.file, &how);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

const PointResult* stored_point(const TuneResult& r, const std::string& key, bool validation) {
  if (validation && !r.validation) return nullptr;
  const PointResult& start = validation ? r.validation->start : r.start;
  const PointResult& tuned = validation ? r.validation->tuned : r.tuned;
  const PointResult& unc = validation ? r.validation->uncompensated : r.uncompensated;
  const std::optional<PointResult>& ref = validation ? r.validation->reference : r.reference;
  if (key == "start") return &start;
  if (key == "tuned") return &tuned;
  if (key == "uncompensated") return &unc;
  if (key == "reference") return ref ? &*ref : nullptr;
  return nullptr;
}

double stored_mse(const TuneResult& r, const std::string& key) {
  const PointResult* p = stored_point(r, key);
  return p ? p->metrics.mse : NAN;
}

namespace {

/// The traces of an identification document, checked: one-line ConfigError naming the member.
std::vector<IdentTrace> ident_traces(const json& id, const std::string& file) {
  auto bad = [&](const std::string& where, const std::string& what) {
    return ConfigError(file + ": identification." + where + ": " + what);
  };
  std::vector<IdentTrace> out;
  if (!id.contains("traces")) return out;
  if (!id["traces"].is_array()) throw bad("traces", "is not an array (expected the traces ehstune identify writes)");
  for (std::size_t k = 0; k < id["traces"].size(); ++k) {
    const json& t = id["traces"][k];
    const std::string at = "traces[" + std::to_string(k) + "]";
    if (!t.is_object()) throw bad(at, "is not an object (expected {file, part, t, x, x_model})");
    IdentTrace tr;
    tr.file = t.value("file", std::string("?"));
    tr.part = t.value("part", std::string("fit"));
    auto numbers = [&](const char* key, std::vector<double>& v, bool required) {
      if (!t.contains(key)) {
        if (required) throw bad(at + "." + key, "is missing (expected an array of numbers)");
        return;
      }
      if (!t[key].is_array()) throw bad(at + "." + key, "is not an array (expected an array of numbers)");
      for (std::size_t i = 0; i < t[key].size(); ++i) {
        if (!t[key][i].is_number())
          throw bad(at + "." + key + "[" + std::to_string(i) + "]", "is not a number (expected a finite number)");
        v.push_back(t[key][i].get<double>());
      }
    };
    numbers("t", tr.t, true);
    numbers("x", tr.x, true);
    numbers("x_model", tr.x_model, true);
    numbers("v", tr.v, false);
    numbers("v_model", tr.v_model, !tr.v.empty());
    numbers("PL", tr.PL, false);
    numbers("PL_model", tr.PL_model, !tr.PL.empty());
    if (tr.t.size() < 2) throw bad(at + ".t", "has " + std::to_string(tr.t.size()) + " values (expected at least 2)");
    for (std::size_t i = 1; i < tr.t.size(); ++i)
      if (!(tr.t[i] > tr.t[i - 1]))
        throw bad(at + ".t[" + std::to_string(i) + "]", "is " + fmtg(tr.t[i], 6) + " after " + fmtg(tr.t[i - 1], 6) +
                                                            " (expected strictly increasing times)");
    const std::pair<const char*, const std::vector<double>*> same[] = {
        {"x", &tr.x}, {"x_model", &tr.x_model}, {"v", &tr.v}, {"v_model", &tr.v_model}, {"PL", &tr.PL}, {"PL_model", &tr.PL_model}};
    for (const auto& [key, v] : same)
      if (!v->empty() && v->size() != tr.t.size())
        throw bad(at + "." + key, "has " + std::to_string(v->size()) + " values (expected " +
                                      std::to_string(tr.t.size()) + ", as many as t)");
    out.push_back(std::move(tr));
  }
  return out;
}

}  // namespace

Input load_input(const std::string& file) {
  Input in;
  in.file = file;
  const json j = read_json_file(file);
  in.tuned = is_tuned_result(j);
  if (j.is_object() && j.contains("identification") && j.contains("config")) {
    in.identified = true;
    in.ident = j["identification"];
    if (!in.ident.is_object())
      throw ConfigError(file + ": identification: is not an object (expected the document ehstune identify writes)");
    in.ident_traces = ident_traces(in.ident, file);
  }
  if (in.tuned) {
    const json doc = load_result(file);
    in.result = tune_result_from_json(doc, file);
    in.cfg = parse_config(doc, file);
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
  const std::string method = in.result->method;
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
  if (c.reference && in.result->reference)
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
    const double s = stored_mse(*in.result, v.doc_key);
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
