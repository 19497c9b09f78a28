#pragma once
/// \file
/// Private to the report: its inputs (a tuned result or a plain config, with the compensators it
/// compares, re-simulated with a trace), their classification against the study's sets, and the
/// numbers of Table 1, shared by the table, the plots and the document sections.

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/report/document.hpp"
#include "ehs/report/report.hpp"
#include "ehs/tune/result.hpp"

namespace ehs::report {

using json = nlohmann::json;

// ---------------------------------------------------------------- numbers as printed

/// A number of a table or caption: `precision` significant digits, "–" when not finite.
inline std::string fmtg(double v, int prec) { return format_g(v, prec, NonFinite::dash); }
inline std::string fmt_mse(double v) { return fmtg(v, kMsePrecision); }
inline std::string fmt_val(double v) { return fmtg(v, kValuePrecision); }
/// A fraction as a percentage; a value below 1 never rounds to "100 %" (99.9963 %).
inline std::string fmt_pct(double v) {
  if (!std::isfinite(v)) return "–";
  std::string s = fmtg(100.0 * v, kValuePrecision);
  for (int p = kValuePrecision + 1; s == "100" && v < 1.0 && p <= 12; ++p) s = fmtg(100.0 * v, p);  // 99.9963, not 100
  return s + " %";
}
inline std::string fmt_list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + fmtg(x, 4);
  return s;
}

// ---------------------------------------------------------------- classification (classify.cpp)

enum class Family { fl, sm_sat, sm_sign };
enum class SetKind { none, equal, heuristic, other };

Family family_of(const Config& c);
const char* family_name(Family f);
/// The study's sets (docs/MODEL.md §6): equal or heuristic (config/presets.hpp), or another set.
SetKind classify(const Config& c, const FuzzySpec* f);

// ---------------------------------------------------------------- inputs (report_inputs.cpp)

/// One compensator of an input, re-simulated for the plots.
struct Variant {
  std::string key;    ///< uncompensated, start, heuristic, tuned, config
  std::string title;  ///< legend text
  std::string doc_key;  ///< member of the tuned-result document ("" for a plain config)
  Config cfg;
  std::vector<TraceRow> trace;
  Metrics sim;
};

/// One record part of an identification result (`identification.traces[i]`), checked on load.
struct IdentTrace {
  std::string file, part;
  std::vector<double> t, x, x_model, v, v_model, PL, PL_model;
};

struct Input {
  std::string file, label, name;
  bool tuned = false;
  bool identified = false;        ///< an `ehstune identify` result document
  json ident;                     ///< its "identification" member
  std::vector<IdentTrace> ident_traces;
  std::optional<TuneResult> result;  ///< a tuned result, read once (tuned)
  Config cfg;
  std::vector<Variant> v;
  std::vector<std::string> notes;
  std::string start_source;

  const Variant* find(const std::string& key) const {
    for (const auto& x : v)
      if (x.key == key) return &x;
    return nullptr;
  }
};

/// The stored point `key` ("start", "tuned", "uncompensated", "reference") of a tuned result,
/// on the training scenarios or, with `validation`, the held-out ones; null when it has none.
const PointResult* stored_point(const TuneResult& r, const std::string& key, bool validation = false);
/// Its MSE (NaN when absent).
double stored_mse(const TuneResult& r, const std::string& key);
Input load_input(const std::string& file);
/// The compensators the report compares (a tuned result: uncompensated, start, heuristic, tuned).
void build_variants(Input& in);
/// Re-simulates every variant with a trace and notes whether the MSEs match the stored ones.
void simulate_all(Input& in);

// ---------------------------------------------------------------- Table 1 (table1.cpp)

struct Numbers {
  double mse = NAN, impr = NAN, std_x = NAN, chat = NAN, effort = NAN, train = NAN, val = NAN;
};

/// The numbers of a variant: from the result file (tuned), else from its simulation.
Numbers numbers_of(const Input& in, const Variant& v, const std::vector<Input>& all);
/// " + fuzzy", " grid", " (min)" of a row name.
std::string set_suffix(const FuzzySpec& f);
Block table1(const std::vector<Input>& inputs);

// ---------------------------------------------------------------- document sections (sections.cpp)

/// An identification result: estimates, fit and validation residuals, correlation matrix.
void identification_section(Document& doc, const Input& in);
/// The MF sets of an input.
void sets_table(Document& doc, const Input& in);
/// What a tuned result optimised.
void optimisation_section(Document& doc, const Input& in);
/// "tuned result, FL + fuzzy" and the like.
std::string inputs_kind(const Input& in);

}  // namespace ehs::report
