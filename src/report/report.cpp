#include "ehs/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/report/document.hpp"
#include "ehs/report/gnuplot.hpp"
#include "ehs/sim/run.hpp"
#include "ehs/tune/parameterization.hpp"
#include "ehs/tune/summary.hpp"

namespace ehs {

const std::vector<StudyRow>& study_table1() {
  static const std::vector<StudyRow> rows = {
      {"FL", "0.0971", "–", "0.3065"},
      {"FL + fuzzy, equal", "0.0730", "24.82 %", "0.3413"},
      {"FL + fuzzy, heuristic", "0.0022", "97.73 %", "0.3539"},
      {"SM", "0.0029", "–", "0.3535"},
      {"SM + fuzzy, equal", "0.0018", "38 %", "0.3541"},
  };
  return rows;
}

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using report::Document;

// ---------------------------------------------------------------- formatting

std::string fmtg(double v, int prec) { return std::isfinite(v) ? format_g(v, prec) : "–"; }
std::string fmt_mse(double v) { return fmtg(v, kMsePrecision); }
std::string fmt_val(double v) { return fmtg(v, kValuePrecision); }
std::string fmt_pct(double v) {
  if (!std::isfinite(v)) return "–";
  std::string s = fmtg(100.0 * v, kValuePrecision);
  for (int p = kValuePrecision + 1; s == "100" && v < 1.0 && p <= 12; ++p) s = fmtg(100.0 * v, p);  // 99.9963, not 100
  return s + " %";
}
std::string fmt_list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + fmtg(x, 4);
  return s;
}

/// A double for a gnuplot script (round-trips).
std::string gp(double v) { return format_g(v, 17); }
/// A double for a plot data file (7 significant digits resolve far below a pixel).
std::string gd(double v) { return format_g(v, 7); }

/// A gnuplot double-quoted string.
std::string gq(const std::string& s) {
  std::string r = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') r += '\\';
    r += ch;
  }
  return r + "\"";
}

std::string sanitize(const std::string& s) {
  std::string r;
  for (char ch : s) r += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_') ? ch : '_';
  return r.empty() ? "input" : r;
}

// ---------------------------------------------------------------- classification

enum class Family { fl, sm_sat, sm_sign };
enum class SetKind { none, equal, heuristic, other };

Family family_of(const Config& c) {
  if (c.spec.controller.type == ControllerType::fl) return Family::fl;
  return c.spec.controller.switching == Switching::sign ? Family::sm_sign : Family::sm_sat;
}
const char* family_name(Family f) {
  switch (f) {
    case Family::fl: return "FL";
    case Family::sm_sat: return "SM (sat)";
    case Family::sm_sign: return "SM (sign)";
  }
  return "";
}

bool close_vec(const std::vector<double>& a, const std::vector<double>& b, double rel = 1e-9) {
  if (a.size() != b.size()) return false;
  double scale = 0;
  for (double x : b) scale = std::max(scale, std::fabs(x));
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i] - b[i]) > rel * std::max(scale, 1e-300)) return false;
  return true;
}

bool same_set(const FuzzySpec& a, const FuzzySpec& b, double rel = 1e-9) {
  return a.rules == b.rules && a.tnorm == b.tnorm && a.table == b.table && close_vec(a.centers_e, b.centers_e, rel) &&
         close_vec(a.centers_de, b.centers_de, rel) && close_vec(a.outputs, b.outputs, rel);
}

/// The study's sets (docs/MODEL.md §6): equal from ehs::paper, heuristic as printed (typos fixed).
SetKind classify(const Config& c, const FuzzySpec* f) {
  if (!f) return SetKind::none;
  const bool fl = c.spec.controller.type == ControllerType::fl;
  const std::vector<double> out = fl ? paper::fl_outputs() : paper::sm_outputs();
  if (!close_vec(f->outputs, out)) return SetKind::other;
  const std::vector<double> eq_e = fl ? paper::fl_equal_e() : paper::sm_equal_e();
  const std::vector<double> eq_de = fl ? paper::fl_equal_de() : paper::sm_equal_de();
  const std::vector<double> h_e = fl ? std::vector<double>{-0.12, -0.024, -0.0024, 0, 0.0024, 0.024, 0.12}
                                     : std::vector<double>{-0.005, -0.0025, -0.00025, 0, 0.00025, 0.0025, 0.005};
  const std::vector<double> h_de = fl ? std::vector<double>{-0.03, -0.015, -0.006, 0, 0.006, 0.015, 0.03}
                                      : std::vector<double>{-0.0086, -0.0057, -0.0021, 0, 0.0021, 0.0057, 0.0086};
  if (close_vec(f->centers_e, eq_e) && close_vec(f->centers_de, eq_de)) return SetKind::equal;
  if (close_vec(f->centers_e, h_e) && close_vec(f->centers_de, h_de)) return SetKind::heuristic;
  return SetKind::other;
}

// ---------------------------------------------------------------- inputs

struct Variant {
  std::string key;    ///< uncompensated, start, heuristic, tuned, config
  std::string title;  ///< legend text
  std::string doc_key;  ///< member of the tuned-result document ("" for a plain config)
  Config cfg;
  std::vector<TraceRow> trace;
  Metrics sim;
};

struct Input {
  std::string file, label, name;
  bool tuned = false;
  json doc;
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

// ---------------------------------------------------------------- Table 1

struct Numbers {
  double mse = NAN, impr = NAN, std_x = NAN, chat = NAN, effort = NAN, train = NAN, val = NAN;
};

double mval(const json& m, const char* k) {
  return m.contains(k) && m[k].is_number() ? m[k].get<double>() : NAN;
}

Numbers numbers_of(const Input& in, const Variant& v, const std::vector<Input>& all) {
  Numbers n;
  if (in.tuned) {
    const json& m = in.doc[v.doc_key]["metrics"];
    n.mse = mval(m, "mse");
    n.std_x = mval(m, "std_x");
    n.chat = mval(m, "chattering");
    n.effort = mval(m, "effort");
    const double base = stored_mse(in.doc, "uncompensated");
    if (v.key != "uncompensated" && base > 0) n.impr = 1.0 - n.mse / base;
    if (in.doc.contains("validation") && in.doc["validation"].contains(v.doc_key)) {
      n.train = n.mse;
      n.val = mval(in.doc["validation"][v.doc_key]["metrics"], "mse");
    }
    return n;
  }
  n.mse = v.sim.mse;
  n.std_x = v.sim.std_x;
  n.chat = v.sim.chattering;
  n.effort = v.sim.effort;
  if (in.cfg.fuzzy) {
    for (const auto& o : all)
      if (!o.tuned && !o.cfg.fuzzy && family_of(o.cfg) == family_of(in.cfg) && o.v.front().sim.mse > 0) {
        n.impr = 1.0 - n.mse / o.v.front().sim.mse;
        break;
      }
  }
  return n;
}

struct TableRow {
  int family = 0, kind = 0, order = 0;
  int study = -1;
  std::string row, sources;
  std::vector<std::string> cells;  // mse, improvement, std_x, chattering, effort, train/validation
};

std::vector<std::string> cells_of(const Numbers& n) {
  std::string tv = "–";
  if (std::isfinite(n.train) || std::isfinite(n.val)) tv = fmt_mse(n.train) + " / " + fmt_mse(n.val);
  return {fmt_mse(n.mse), fmt_pct(n.impr), fmt_val(n.std_x), fmt_val(n.chat), fmt_val(n.effort), tv};
}

std::string set_suffix(const FuzzySpec& f) {
  std::string s = " + fuzzy";
  if (f.rules == RuleBase::grid) s += " grid";
  if (f.tnorm == TNorm::min) s += " (min)";
  return s;
}

report::Block table1(const std::vector<Input>& inputs) {
  std::vector<TableRow> rows;
  int order = 0;
  for (const auto& in : inputs) {
    for (const auto& v : in.v) {
      TableRow r;
      const Family fam = family_of(v.cfg);
      r.family = static_cast<int>(fam);
      const FuzzySpec* f = v.cfg.fuzzy ? &*v.cfg.fuzzy : nullptr;
      const SetKind k = classify(v.cfg, f);
      const bool plain_set = f && f->rules == RuleBase::paired && f->tnorm == TNorm::product;
      const bool nominal = v.cfg.scenarios_json.is_null();
      r.row = family_name(fam);
      if (v.key == "tuned") {
        r.kind = 4;
        r.row += set_suffix(*f) + ", tuned (" + in.doc.value("method", "?") + ")";
      } else if (!f) {
        r.kind = 0;
        if (nominal && fam == Family::fl) r.study = 0;
        if (nominal && fam == Family::sm_sat) r.study = 3;
      } else if (k == SetKind::equal) {
        r.kind = 1;
        r.row += set_suffix(*f) + ", equal";
        if (nominal && plain_set && fam == Family::fl) r.study = 1;
        if (nominal && plain_set && fam == Family::sm_sat) r.study = 4;
      } else if (k == SetKind::heuristic) {
        r.kind = 2;
        r.row += set_suffix(*f) + ", heuristic";
        if (nominal && plain_set && fam == Family::fl) r.study = 2;
      } else {
        r.kind = 3;
        r.row += set_suffix(*f) + (v.key == "start" ? ", start" : ", other sets");
      }
      if (!nominal)
        r.row += " [" + std::to_string(v.cfg.train.size()) + " training scenario" + (v.cfg.train.size() == 1 ? "]" : "s]");
      r.sources = in.label + ": " + v.key;
      r.cells = cells_of(numbers_of(in, v, inputs));
      r.order = order++;
      // Identical rows (the same config in several results) are listed once.
      bool merged = false;
      for (auto& o : rows)
        if (o.row == r.row && o.cells == r.cells && o.study == r.study) {
          o.sources += ", " + r.sources;
          merged = true;
          break;
        }
      if (!merged) rows.push_back(r);
    }
  }
  // Study rows no input matched still show the study's numbers.
  const int study_family[] = {0, 0, 0, 1, 1}, study_kind[] = {0, 1, 2, 0, 1};
  const char* study_rows[] = {"FL", "FL + fuzzy, equal", "FL + fuzzy, heuristic", "SM (sat)", "SM (sat) + fuzzy, equal"};
  for (int s = 0; s < 5; ++s) {
    bool found = false;
    for (const auto& r : rows) found |= r.study == s;
    if (!found) {
      TableRow r;
      r.family = study_family[s];
      r.kind = study_kind[s];
      r.study = s;
      r.row = study_rows[s];
      r.sources = "–";
      r.cells = {"–", "–", "–", "–", "–", "–"};
      r.order = -1;
      rows.push_back(r);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const TableRow& a, const TableRow& b) {
    if (a.family != b.family) return a.family < b.family;
    if (a.kind != b.kind) return a.kind < b.kind;
    if ((a.study < 0) != (b.study < 0)) return a.study >= 0;
    return a.order < b.order;
  });
  report::Block b{report::Block::Kind::table, 0, {}, {}, {}, {}, {}};
  b.header = {"row", "ehstune source", "MSE study (m²)", "MSE ehstune (m²)", "improvement study",
              "improvement ehstune", "std of x study (m)", "std of x ehstune (m)", "chattering (V/s)",
              "effort (V²)", "MSE train / validation (m²)"};
  for (const auto& r : rows) {
    const StudyRow* s = r.study >= 0 ? &study_table1()[r.study] : nullptr;
    b.rows.push_back({r.row, r.sources, s ? s->mse : "–", r.cells[0], s ? s->improvement : "–", r.cells[1],
                      s ? s->std_x : "–", r.cells[2], r.cells[3], r.cells[4], r.cells[5]});
  }
  return b;
}

// ---------------------------------------------------------------- plots

struct Pt {
  double x, y;
};

/// Min/max envelope of y over time buckets inside [t0, t1]: keeps every extreme (chattering
/// stays visible) with at most 2*buckets points.
template <class Get>
std::vector<Pt> envelope(const std::vector<TraceRow>& tr, Get get, double t0, double t1, std::size_t buckets) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (tr[i].t >= t0 - 1e-12 && tr[i].t <= t1 + 1e-12) idx.push_back(i);
  std::vector<Pt> out;
  if (idx.size() <= 2 * buckets) {
    for (std::size_t i : idx) out.push_back({tr[i].t, get(tr[i])});
    return out;
  }
  const std::size_t k = (idx.size() + buckets - 1) / buckets;
  for (std::size_t b = 0; b < idx.size(); b += k) {
    const std::size_t e = std::min(idx.size(), b + k);
    std::size_t lo = idx[b], hi = idx[b];
    for (std::size_t q = b; q < e; ++q) {
      if (get(tr[idx[q]]) < get(tr[lo])) lo = idx[q];
      if (get(tr[idx[q]]) > get(tr[hi])) hi = idx[q];
    }
    const std::size_t a1 = std::min(lo, hi), a2 = std::max(lo, hi);
    out.push_back({tr[a1].t, get(tr[a1])});
    if (a2 != a1) out.push_back({tr[a2].t, get(tr[a2])});
  }
  return out;
}

struct Series {
  std::string title, color;
  std::vector<Pt> pts;
  double lw = 1.5;
  int dt = 1;  ///< gnuplot dash type
  std::string with = "lines";
};

/// One data file per plot: a block per series (gnuplot `index`).
class PlotData {
 public:
  int add(const Series& s) {
    std::string& d = data_;
    d += "# " + s.title + "\n";
    // A non-finite point is a break in the line (a blank line for gnuplot).
    for (const auto& p : s.pts) d += std::isfinite(p.x) && std::isfinite(p.y) ? gd(p.x) + " " + gd(p.y) + "\n" : "\n";
    if (s.pts.empty()) d += "nan nan\n";
    d += "\n\n";
    return blocks_++;
  }
  const std::string& text() const { return data_; }

 private:
  std::string data_;
  int blocks_ = 0;
};

struct Plot {
  std::string name;  ///< file stem
  int width = 900, height = 500;
  std::string body;  ///< gnuplot commands after the terminal is set
  std::string data;  ///< contents of <name>.dat
  std::string caption;
};

const char* kColor[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
                        "#7f7f7f", "#bcbd22"};

std::string color_of(const std::string& key) {
  if (key == "uncompensated") return "#d62728";
  if (key == "start") return "#1f77b4";
  if (key == "heuristic") return "#2ca02c";
  if (key == "tuned") return "#ff7f0e";
  return "#9467bd";
}

const char* kPrologue =
    "reset\n"
    "set grid lc rgb '#cccccc' lw 1 dt 3\n"
    "set border lw 1\n"
    "set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1\n"
    "set tics out nomirror\n"
    "set format y '%g'\n"
    "set format x '%g'\n"
    "set lmargin 11\n"
    "set rmargin 4\n";

std::string plot_cmd(const std::string& dat, const std::vector<std::pair<int, const Series*>>& ss) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < ss.size(); ++i) {
    const Series& x = *ss[i].second;
    // Index -1: a legend entry only (gnuplot's keyentry).
    s += (i ? ", \\\n     " : "") +
         (ss[i].first < 0 ? std::string("keyentry") : gq(dat) + " index " + std::to_string(ss[i].first) + " using 1:2") +
         " with " + x.with + " lw " + gp(x.lw) + " dt " + std::to_string(x.dt) + " lc rgb " + gq(x.color) +
         " title " + gq(x.title);
  }
  return s + "\n";
}

/// A panel: series into `data`, a plot command into the body.
std::string panel(PlotData& data, const std::string& dat, const std::vector<Series>& series) {
  std::vector<std::pair<int, const Series*>> ss;
  for (const auto& s : series) ss.push_back({data.add(s), &s});
  return plot_cmd(dat, ss);
}

/// 1, 2 or 5 times a power of ten, about range/target.
double nice_step(double range, int target) {
  if (!(range > 0) || !std::isfinite(range)) return 1.0;
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag;
  return (n < 1.5 ? 1.0 : n < 3.5 ? 2.0 : n < 7.5 ? 5.0 : 10.0) * mag;
}

/// Range (outward to whole steps) and tics of axis `ax` ('x' or 'y') over the series' points.
std::string axis(char ax, const std::vector<Series>& ss, int target, double pad = 0.0) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : ss)
    for (const auto& p : s.pts) {
      const double v = ax == 'x' ? p.x : p.y;
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) return "";
  if (!(hi > lo)) {
    const double w = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= w;
    hi += w;
  }
  const double w = hi - lo;
  lo -= pad * w;
  hi += pad * w;
  const double step = nice_step(hi - lo, target);
  const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
  return std::string("set ") + ax + "range [" + gp(a) + ":" + gp(b) + "]\nset " + ax + "tics " + gp(step) + "\n";
}

std::string tics(char ax, double lo, double hi, int target) {
  return std::string("set ") + ax + "tics " + gp(nice_step(hi - lo, target)) + "\n";
}

/// Time buckets of the envelope of a whole run: about one per pixel column of a 900 px figure
/// (the min and max of each bucket are kept, so every extreme is still drawn).
constexpr std::size_t kBuckets = 800;
/// Cells per axis of a phase-plane panel's data range (a panel is at most ~440 px wide and 400 px
/// high inside a 900 px figure, so a cell is under a pixel).
constexpr int kPathCells = 320;
constexpr double kMm = 1e3;  // errors are plotted in mm (and mm/s)

double horizon(const Input& in) {
  double t = 0;
  for (const auto& v : in.v)
    if (!v.trace.empty()) t = std::max(t, v.trace.back().t);
  return t;
}

std::string time_axis(double T) { return "set xlabel 'time t (s)'\nset xrange [0:" + gp(T) + "]\n"; }

/// A window of width w in the middle of the horizon (at most a tenth of it), for chattering.
std::pair<double, double> zoom_window(double T, double w) {
  w = std::min(w, T / 10.0);
  const double a = std::max(0.0, T / 2.0 - w / 2.0);
  return {a, a + w};
}

std::string title_line(const Input& in, const std::string& what) {
  return "set title " + gq(what + ": " + in.name + " (" + in.label + ")") + "\n";
}

std::vector<const Variant*> pick(const Input& in, std::initializer_list<const char*> keys) {
  std::vector<const Variant*> r;
  for (const char* k : keys)
    if (const Variant* v = in.find(k)) r.push_back(v);
  return r;
}

std::string diverged_note(const std::vector<const Variant*>& vs) {
  std::string s;
  for (const auto* v : vs)
    if (v->sim.diverged) s += " The " + v->title + " run diverged at t = " + fmtg(v->sim.diverged_at_s, 4) + " s.";
  return s;
}

/// One series per variant: its envelope of get(row) over [t0, t1], titled prefix + its title.
template <class Get>
std::vector<Series> variant_series(const std::vector<const Variant*>& vs, const std::string& prefix, Get get, double t0,
                                   double t1, std::size_t buckets, double lw) {
  std::vector<Series> ss;
  for (const auto* v : vs) ss.push_back({prefix + v->title, color_of(v->key), envelope(v->trace, get, t0, t1, buckets), lw, 1});
  return ss;
}

Plot tracking_plot(const Input& in) {
  Plot p;
  p.name = "tracking_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  auto vs = in.tuned ? pick(in, {"uncompensated", "start", "tuned"}) : pick(in, {"config"});
  const double T = horizon(in);
  std::vector<Series> ss = variant_series(vs, "x, ", [](const TraceRow& r) { return r.x; }, 0, T, kBuckets, 1.6);
  ss.push_back({"reference x_d", "#000000",
                envelope(vs.front()->trace, [](const TraceRow& r) { return r.x_d; }, 0, T, kBuckets), 1.6, 2});
  p.body = std::string(kPrologue) + title_line(in, "Tracking") + time_axis(T) + "set ylabel 'position x (m)'\n" +
           axis('y', ss, 6, 0.04) + "set key bottom left\n" + panel(d, dat, ss);
  p.data = d.text();
  p.caption = "Tracking: piston position x against the reference x_d (study Fig. 4/9/11), " + in.name + "." +
              diverged_note(vs);
  return p;
}

Plot error_plot(const Input& in) {
  Plot p;
  p.name = "error_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = horizon(in);
  auto get_e = [](const TraceRow& r) { return kMm * r.e; };
  auto vs = in.tuned ? pick(in, {"uncompensated", "start", "heuristic", "tuned"}) : pick(in, {"config"});
  const std::vector<Series> all = variant_series(vs, "", get_e, 0, T, kBuckets, 1.3);
  std::string body = std::string(kPrologue) + time_axis(T) + "set ylabel 'error e = x - x_d (mm)'\n";
  const Variant* t = in.find("tuned");
  if (in.tuned && t) {
    p.height = 680;
    body += "set multiplot layout 2,1 title " + gq("Tracking error: " + in.name + " (" + in.label + ")") + "\n";
    body += "set title 'all compensators'\nunset xlabel\nset key below horizontal\n" + axis('y', all, 6, 0.03) +
            panel(d, dat, all);
    const std::vector<Series> alone{{t->title, color_of("tuned"), envelope(t->trace, get_e, 0, T, kBuckets), 1.3, 1}};
    body += "set title 'tuned compensator alone (own scale)'\nset key off\nset xlabel 'time t (s)'\n" +
            axis('y', alone, 6, 0.03) +
            panel(d, dat, alone);
    body += "unset multiplot\n";
  } else {
    body += title_line(in, "Tracking error") + "set key off\n" + axis('y', all, 6, 0.03) + panel(d, dat, all);
  }
  p.body = body;
  p.data = d.text();
  p.caption = "Tracking error e(t) in mm, " + in.name + (in.tuned && t ? "; below, the tuned compensator on its own scale" : "") +
              "." + diverged_note(vs);
  return p;
}

double usat(const TraceRow& r, double umax) { return std::clamp(r.u, -umax, umax); }

Plot control_plot(const Input& in) {
  Plot p;
  p.name = "control_" + in.label;
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = horizon(in);
  const auto [z0, z1] = zoom_window(T, 1.0);
  const double umax = in.cfg.spec.plant.u_max;
  auto get_u = [umax](const TraceRow& r) { return usat(r, umax); };
  // The busiest signal first, so the calmer one stays visible on top.
  auto vs = in.tuned ? pick(in, {"tuned", "start"}) : pick(in, {"config"});
  if (vs.empty()) vs = pick(in, {"uncompensated"});
  const std::vector<Series> full = variant_series(vs, "u, ", get_u, 0, T, kBuckets, 1.0);
  const std::vector<Series> zoom = variant_series(vs, "u, ", get_u, z0, z1, 100000, 1.4);
  const std::string yr = "set yrange [" + gp(-1.15 * umax) + ":" + gp(1.15 * umax) + "]\n" + tics('y', -umax, umax, 6);
  std::string body = std::string(kPrologue) + "set ylabel 'control sat(u) (V)'\n" + yr;
  body += "set multiplot layout 2,1 title " + gq("Control signal: " + in.name + " (" + in.label + ")") + "\n";
  body += "set title 'whole run'\nset key below horizontal\n" + time_axis(T) + "unset xlabel\n" + panel(d, dat, full);
  body += "set title " + gq("zoom: " + fmtg(z0, 4) + " s to " + fmtg(z1, 4) + " s (every sample)") + "\n" +
          "set key off\nset xlabel 'time t (s)'\nset xrange [" + gp(z0) + ":" + gp(z1) + "]\n" + tics('x', z0, z1, 6) +
          panel(d, dat, zoom);
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  std::string peaks;
  for (const auto* v : vs)
    peaks += (peaks.empty() ? "" : ", ") + v->title + " " + fmtg(v->sim.max_abs_u, 4) + " V";
  p.caption = "Control signal sat(u) that reaches the valve (the ±" + fmtg(umax, 3) + " V limit)" +
              std::string(in.tuned ? " of the start and tuned compensators" : "") + ", " + in.name +
              "; below, a zoom where switching and chattering are visible. Largest commanded |u| before the limit: " +
              peaks + "." + diverged_note(vs);
  return p;
}

double lo_of(const std::vector<Pt>& pts, char ax) {
  double lo = INFINITY;
  for (const auto& p : pts) lo = std::min(lo, ax == 'x' ? p.x : p.y);
  return lo;
}

double range_of(const std::vector<Pt>& pts, char ax) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : pts) {
    const double v = ax == 'x' ? p.x : p.y;
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return hi > lo ? hi - lo : 0.0;
}

/// A path as a figure of g × g cells over [x0, x1] × [y0, y1] resolves it: every sample snapped to
/// the centre of its cell, runs of samples in one cell merged, and each segment between two cells
/// drawn once (a path that retraces itself, as a chattering loop does, is drawn once). Pieces are
/// separated by NaN points (breaks in the line). With cells smaller than a pixel the picture is
/// the same as the full path's.
std::vector<Pt> resolve_path(const std::vector<Pt>& in, double x0, double x1, double y0, double y1, int g) {
  if (in.size() <= 2 || !(x1 > x0) || !(y1 > y0)) return in;
  const double wx = (x1 - x0) / g, wy = (y1 - y0) / g;
  auto cell = [&](const Pt& p) {
    const long i = std::clamp(static_cast<long>(std::floor((p.x - x0) / wx)), 0L, static_cast<long>(g) - 1);
    const long j = std::clamp(static_cast<long>(std::floor((p.y - y0) / wy)), 0L, static_cast<long>(g) - 1);
    return i * g + j;
  };
  auto centre = [&](long c) { return Pt{x0 + (static_cast<double>(c / g) + 0.5) * wx, y0 + (static_cast<double>(c % g) + 0.5) * wy}; };
  std::set<std::pair<long, long>> drawn;
  std::vector<Pt> out;
  long prev = -1, last_out = -1;
  for (const auto& p : in) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const long c = cell(p);
    if (c == prev) continue;
    if (prev >= 0) {
      const auto seg = std::minmax(prev, c);
      if (drawn.insert(seg).second) {
        if (last_out != prev) {
          if (!out.empty()) out.push_back({NAN, NAN});
          out.push_back(centre(prev));
        }
        out.push_back(centre(c));
        last_out = c;
      }
    }
    prev = c;
  }
  if (out.empty() && prev >= 0) out.push_back(centre(prev));
  return out;
}

Plot phase_plot(const Input& in) {
  Plot p;
  p.name = "phase_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  auto vs = in.tuned ? pick(in, {"start", "tuned"}) : pick(in, {"config"});
  if (vs.empty()) vs = pick(in, {"uncompensated"});
  std::string body = std::string(kPrologue) + "set xlabel 'error e (mm)'\nset ylabel \"error rate e' (mm/s)\"\n";
  if (vs.size() > 1)
    body += "set multiplot layout 1," + std::to_string(vs.size()) + " title " +
            gq("Error phase plane: " + in.name + " (" + in.label + ")") + "\n";
  for (const auto* v : vs) {
    // Every sample (a stride would alias the sampling-rate chattering of sign switching), then
    // thinned to what the panel resolves.
    Series s{v->title, color_of(v->key), {}, 1.0, 1};
    for (const auto& r : v->trace) s.pts.push_back({kMm * r.e, kMm * r.de});
    // The axes hold the whole path and the MF box (so the box is never clipped).
    Series frame = s;
    if (v->cfg.fuzzy) {
      const auto& f = *v->cfg.fuzzy;
      frame.pts.push_back({kMm * f.centers_e.front(), kMm * f.centers_de.front()});
      frame.pts.push_back({kMm * f.centers_e.back(), kMm * f.centers_de.back()});
    }
    s.pts = resolve_path(s.pts, lo_of(frame.pts, 'x'), lo_of(frame.pts, 'x') + range_of(frame.pts, 'x'),
                         lo_of(frame.pts, 'y'), lo_of(frame.pts, 'y') + range_of(frame.pts, 'y'), kPathCells);
    body += vs.size() > 1 ? "set title " + gq(v->title) + "\n" : title_line(in, "Error phase plane");
    body += "unset object 1\nset key off\n" + axis('x', {frame}, 5, 0.03) + axis('y', {frame}, 6, 0.03);
    if (v->cfg.fuzzy) {
      const auto& f = *v->cfg.fuzzy;
      body += "set object 1 rect from " + gp(kMm * f.centers_e.front()) + "," + gp(kMm * f.centers_de.front()) +
              " to " + gp(kMm * f.centers_e.back()) + "," + gp(kMm * f.centers_de.back()) +
              " front fs empty border lc rgb '#000000' dt 2 lw 1.5\n";
    }
    body += panel(d, dat, {s});
  }
  if (vs.size() > 1) body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Error phase plane e against e' in mm and mm/s (study Fig. 13/14), " + in.name +
              (vs.size() > 1 ? ", each panel on its own scale" : "") +
              "; the dashed box spans the outermost MF centres (beyond it only the shoulders fire)." +
              diverged_note(vs);
  return p;
}

/// The piecewise-linear MFs of one input, exactly at their vertices (via ehs::membership); with
/// `sub` > 1 every segment is also sampled at sub-1 inner points (for a nonlinear axis, where a
/// straight segment of the data is a curve on the page).
std::vector<Series> mf_series(const std::vector<double>& c, double lo, double hi, double scale, int sub = 1) {
  std::vector<Series> out;
  const int n = static_cast<int>(c.size());
  std::vector<double> xs{lo};
  xs.insert(xs.end(), c.begin(), c.end());
  xs.push_back(hi);
  std::vector<double> xx;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (int k = 0; k < sub; ++k) xx.push_back(xs[i] + (xs[i + 1] - xs[i]) * k / sub);
  xx.push_back(xs.back());
  for (int j = 0; j < n; ++j) {
    Series s{"MF " + std::to_string(j + 1), kColor[j % 10], {}, 1.8, 1};
    for (double x : xx) s.pts.push_back({scale * x, membership<double>(std::span<const double>(c), j, x)});
    out.push_back(s);
  }
  return out;
}

/// Centres whose gaps differ by more than this factor are drawn on an asinh axis (linear near
/// 0, logarithmic far out), so the inner sets do not merge into one spike.
constexpr double kMfGapRatio = 4.0;

/// The asinh scale of an MF axis: the smallest gap between neighbouring centres (in plot units),
/// or 0 for a linear axis.
double mf_asinh_scale(const std::vector<double>& c, double scale) {
  double gmin = INFINITY, gmax = 0;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    gmin = std::min(gmin, c[i + 1] - c[i]);
    gmax = std::max(gmax, c[i + 1] - c[i]);
  }
  return gmin > 0 && gmax > kMfGapRatio * gmin ? scale * gmin : 0.0;
}

/// Tics of an asinh axis with scale s over [lo, hi]: 0 and ±{1, 2, 5}·10^k, the ones at least a
/// tenth of the axis apart on the page.
std::string asinh_tics(double s, double lo, double hi) {
  auto t = [s](double x) { return std::asinh(x / s); };
  const double span = t(hi) - t(lo);
  std::vector<double> cand{0.0};
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  for (double e = std::floor(std::log10(s)) - 1; std::pow(10.0, e) <= m; ++e)
    for (double k : {1.0, 2.0, 5.0}) {
      const double v = k * std::pow(10.0, e);
      if (v <= m) cand.push_back(v), cand.push_back(-v);
    }
  std::sort(cand.begin(), cand.end(), [](double a, double b) { return std::fabs(a) > std::fabs(b); });  // far out first
  std::vector<double> kept;
  for (double v : cand) {
    if (v < lo || v > hi) continue;
    bool ok = true;
    for (double k : kept) ok &= std::fabs(t(v) - t(k)) >= span / 10;
    if (ok) kept.push_back(v);
  }
  std::sort(kept.begin(), kept.end());
  std::string r = "set xtics (";
  for (std::size_t i = 0; i < kept.size(); ++i) r += (i ? ", " : "") + gq(format_g(kept[i], 3)) + " " + gp(kept[i]);
  return r + ")\n";
}

Plot membership_plot(const Input& in) {
  Plot p;
  p.name = "membership_" + in.label;
  PlotData d;
  const std::string dat = p.name + ".dat";
  std::vector<std::pair<std::string, const FuzzySpec*>> sets;
  if (in.tuned) {
    for (const char* k : {"start", "heuristic", "tuned"})
      if (const Variant* v = in.find(k)) sets.push_back({v->title, &*v->cfg.fuzzy});
  } else {
    if (in.cfg.fuzzy) sets.push_back({in.name, &*in.cfg.fuzzy});
    if (in.cfg.reference) sets.push_back({"heuristic (reference)", &*in.cfg.reference});
  }
  p.height = 120 + 200 * static_cast<int>(sets.size());
  std::string body = std::string(kPrologue) + "set key off\nset yrange [0:1.2]\nset ytics 0,0.5,1\n";
  body += "set multiplot layout " + std::to_string(sets.size()) + ",2 title " +
          gq("Membership functions: " + in.name + " (" + in.label + ")") + "\n";
  bool any_asinh = false;
  for (const auto& [title, f] : sets) {
    for (int input = 0; input < 2; ++input) {
      const auto& c = input == 0 ? f->centers_e : f->centers_de;
      const double sc = mf_asinh_scale(c, kMm);
      // Linear: 12 % of the span beyond the outer centres; asinh: the same share of the page.
      double lo, hi;
      if (sc > 0) {
        auto t = [sc](double x) { return std::asinh(kMm * x / sc); };
        const double w = 0.12 * (t(c.back()) - t(c.front()));
        lo = sc * std::sinh(t(c.front()) - w) / kMm;
        hi = sc * std::sinh(t(c.back()) + w) / kMm;
      } else {
        const double span = c.back() - c.front();
        lo = c.front() - 0.12 * span;
        hi = c.back() + 0.12 * span;
      }
      any_asinh |= sc > 0;
      body += "set title " + gq(title + (input == 0 ? ": e" : ": e'") + (sc > 0 ? " (asinh axis)" : "")) + "\n";
      body += std::string("set xlabel ") + (input == 0 ? "'e (mm)'" : "\"e' (mm/s)\"") + "\n";
      body += "set ylabel 'membership'\n";
      if (sc > 0)
        body += "set nonlinear x via asinh(x/" + gp(sc) + ") inverse " + gp(sc) + "*sinh(x)\n" +
                "set xrange [" + gp(kMm * lo) + ":" + gp(kMm * hi) + "]\n" + asinh_tics(sc, kMm * lo, kMm * hi);
      else
        body += "unset nonlinear x\nset xrange [" + gp(kMm * lo) + ":" + gp(kMm * hi) + "]\n" +
                tics('x', kMm * lo, kMm * hi, 6);
      // Each set named at its peak (E1..EN, dE1..dEN as in the FLL/FIS exports).
      body += "unset label\n";
      for (std::size_t j = 0; j < c.size(); ++j)
        body += "set label " + std::to_string(j + 1) + " " + gq((input == 0 ? "E" : "dE") + std::to_string(j + 1)) +
                " at " + gp(kMm * c[j]) + ",1.08 center font ',8' tc rgb " + gq(kColor[j % 10]) + "\n";
      body += panel(d, dat, mf_series(c, lo, hi, kMm, sc > 0 ? 24 : 1));
    }
  }
  body += "unset label\nunset nonlinear x\n";
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Membership functions of e (mm) and e' (mm/s): triangles, with shoulders at 1 beyond the outermost "
              "centres, each set named at its peak (E1..EN, dE1..dEN as in the exports); " +
              std::string(any_asinh ? "panels marked asinh have an axis linear near 0 and logarithmic far out "
                                      "(x' = asinh(x/g), g the smallest gap between centres), so the inner sets stay "
                                      "apart; "
                                    : "") +
              in.name + ": " +
              (in.tuned ? "the start set, the heuristic reference when present, and the tuned set"
                        : "the config's set (and its heuristic reference when present)") +
              "; each panel has its own scale.";
  return p;
}

Plot convergence_plot(const std::vector<Input>& inputs) {
  Plot p;
  p.name = "convergence";
  PlotData d;
  const std::string dat = p.name + ".dat";
  std::vector<Series> ss;
  int k = 0;
  for (const auto& in : inputs) {
    if (!in.tuned || !in.doc.contains("history") || !in.doc["history"].is_array()) continue;
    const std::string method = in.doc.value("method", "?");
    Series s{in.label.find(method) == std::string::npos ? in.label + " (" + method + ")" : in.label, kColor[k % 10], {},
             1.8, 1 + (k / 10) % 5, "steps"};
    ++k;
    for (const auto& h : in.doc["history"])
      if (h.is_array() && h.size() == 2 && h[0].is_number() && h[1].is_number() && h[1].get<double>() > 0)
        s.pts.push_back({h[0].get<double>(), h[1].get<double>()});
    if (s.pts.empty()) continue;
    const double evals = in.doc.value("evaluations", 0.0);
    if (in.doc.value("starts", 1) == 1 && evals > s.pts.back().x) s.pts.push_back({evals, s.pts.back().y});
    ss.push_back(s);
  }
  if (ss.empty()) return p;
  double xmax = 1;
  for (const auto& s : ss) xmax = std::max(xmax, s.pts.back().x);
  // Few lines: the key inside; many: below the plot in three columns.
  const int rows = static_cast<int>((ss.size() + 2) / 3);
  std::string key = "set key top right\nset xlabel 'objective evaluations (log scale)'\n";
  if (ss.size() > 6) {
    // gnuplot puts a key below over the x label: the axis is named in the title instead.
    key = "set key below horizontal maxcols 3 samplen 2 font ',10'\nunset xlabel\n";
    p.height = 500 + 19 * rows;
  }
  p.body = std::string(kPrologue) +
           "set title 'Convergence: best objective so far against objective evaluations (log scales)'\n"
           "set ylabel 'best objective (m², log scale)'\nset logscale xy\nset format y '%.0e'\n"
           "set xrange [1:" + gp(xmax) + "]\n" + key +
           panel(d, dat, ss);
  p.data = d.text();
  p.caption = "Convergence of the optimizers: best objective against evaluations (winning start), one line per result.";
  return p;
}

/// The headline: every compensator of the inputs in the MSE-chattering plane (log-log), by kind
/// (uncompensated, the study's equal and heuristic sets, tuned, others) and controller, with the
/// non-dominated tuned results of each controller joined (the front, where there are two).
Plot tradeoff_plot(const std::vector<Input>& inputs) {
  Plot p;
  p.name = "mse_chattering";
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const char* kinds[] = {"uncompensated", "equal sets (study)", "heuristic sets (study)", "tuned", "other sets"};
  const char* kind_color[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd"};
  const int fam_pt[] = {7, 5, 9};  // FL circle, SM (sat) square, SM (sign) triangle
  struct Point {
    int kind, fam;
    double mse, chat;
    std::string label;
  };
  std::vector<Point> pts;
  for (const auto& in : inputs)
    for (const auto& v : in.v) {
      const Numbers n = numbers_of(in, v, inputs);
      if (!(n.mse > 0) || !(n.chat > 0)) continue;  // log axes
      const FuzzySpec* f = v.cfg.fuzzy ? &*v.cfg.fuzzy : nullptr;
      const SetKind k = classify(v.cfg, f);
      const int kind = v.key == "tuned" ? 3 : !f ? 0 : k == SetKind::equal ? 1 : k == SetKind::heuristic ? 2 : 4;
      const int fam = static_cast<int>(family_of(v.cfg));
      bool dup = false;
      for (const auto& q : pts) dup |= q.kind == kind && q.fam == fam && q.mse == n.mse && q.chat == n.chat;
      // Labels: a tuned result or a plain config by its input, an uncompensated controller by its name.
      const std::string label = v.key == "tuned" || v.key == "config" ? in.label
                                : !f ? std::string(family_name(family_of(v.cfg))) + ", no fuzzy"
                                     : std::string();
      if (!dup) pts.push_back({kind, fam, n.mse, n.chat, label});
    }
  if (pts.empty()) return p;
  std::vector<Series> ss;
  for (int fam = 0; fam < 3; ++fam) {
    // The front: tuned points of this controller that no other tuned point beats in both.
    std::vector<Pt> front;
    for (const auto& a : pts) {
      if (a.kind != 3 || a.fam != fam) continue;
      bool dominated = false;
      for (const auto& b : pts)
        dominated |= b.kind == 3 && b.fam == fam && b.mse <= a.mse && b.chat <= a.chat && (b.mse < a.mse || b.chat < a.chat);
      if (!dominated) front.push_back({a.mse, a.chat});
    }
    std::sort(front.begin(), front.end(), [](const Pt& a, const Pt& b) { return a.x < b.x; });
    if (front.size() >= 2)
      ss.push_back({std::string("front of the tuned ") + family_name(static_cast<Family>(fam)) + " results", "#888888",
                    front, 1.2, 2});
  }
  for (int kind = 0; kind < 5; ++kind)
    for (int fam = 0; fam < 3; ++fam) {
      Series s{std::string(kinds[kind]) + ", " + family_name(static_cast<Family>(fam)), kind_color[kind], {}, 1.0, 1,
               "points pt " + std::to_string(fam_pt[fam]) + " ps 1.6"};
      for (const auto& q : pts)
        if (q.kind == kind && q.fam == fam) s.pts.push_back({q.mse, q.chat});
      if (!s.pts.empty()) ss.push_back(s);
    }
  // Labels above and below their points by turns (in MSE order), so neighbours do not overlap.
  std::vector<const Point*> lab;
  for (const auto& q : pts)
    if (!q.label.empty()) lab.push_back(&q);
  std::sort(lab.begin(), lab.end(), [](const Point* a, const Point* b) { return a->mse < b->mse; });
  std::string labels;
  for (std::size_t i = 0; i < lab.size(); ++i)
    labels += "set label " + std::to_string(i + 1) + " " + gq(lab[i]->label) + " at " + gp(lab[i]->mse) + "," +
              gp(lab[i]->chat) + (i % 2 ? " offset 1,-0.9" : " offset 1,0.8") + " font ',8' tc rgb '#444444'\n";
  p.body = std::string(kPrologue) +
           // gnuplot puts a key below over the x label: the x axis is named in the title instead.
           "set title 'Tracking MSE (x axis, m²) against chattering, log scales: every compensator here'\n"
           "unset xlabel\nset ylabel 'chattering (V/s, log scale; lower is "
           "calmer)'\nset logscale xy\nset format x '%.0e'\nset format y '%g'\nset offsets graph 0.05, graph 0.12, "
           "graph 0.1, graph 0.1\nset key below horizontal maxcols 3 font ',9' samplen 2\nset rmargin 4\n" +
           labels + panel(d, dat, ss) + "unset label\n";
  p.data = d.text();
  p.caption = "Headline: the tracking MSE (m²) and the chattering (mean |Δsat(u)| per second, V/s) of every "
              "compensator in this report, both on log scales: colour = which compensator (uncompensated controller, "
              "the study's equal and heuristic sets, the tuned result, other sets), marker = controller (circle FL, "
              "square SM (sat), triangle SM (sign)); tuned and uncompensated points are labelled with their input. "
              "Down and left is better on both; the dashed grey line joins the tuned results of one controller that "
              "no other tuned result beats on both (the front), where there are two or more.";
  return p;
}

Plot switching_plot(const Variant& sign, const std::string& sign_src, const Variant& sat, const std::string& sat_src) {
  Plot p;
  p.name = "switching_sign_vs_sat";
  p.height = 680;
  PlotData d;
  const std::string dat = p.name + ".dat";
  const double T = std::min(sign.trace.empty() ? 0.0 : sign.trace.back().t, sat.trace.empty() ? 0.0 : sat.trace.back().t);
  const auto [z0, z1] = zoom_window(T, 0.25);
  const double umax = sat.cfg.spec.plant.u_max;
  auto get_u = [umax](const TraceRow& r) { return usat(r, umax); };
  const std::string ts = "sign(s): " + sign_src,
                    ta = "sat(s/φ), φ = " + fmtg(sat.cfg.spec.controller.phi, 3) + ": " + sat_src;
  const std::string yr = "set yrange [" + gp(-1.15 * umax) + ":" + gp(1.15 * umax) + "]\n" + tics('y', -umax, umax, 6);
  std::string body = std::string(kPrologue) + "set ylabel 'control sat(u) (V)'\n" + yr;
  body += "set multiplot layout 2,1 title 'Sliding-mode switching: sign against sat'\n";
  body += "set title 'whole run'\nset key below horizontal\n" + time_axis(T) + "unset xlabel\n" +
          panel(d, dat, {{ts, "#d62728", envelope(sign.trace, get_u, 0, T, kBuckets), 1.0, 1},
                         {ta, "#1f77b4", envelope(sat.trace, get_u, 0, T, kBuckets), 1.6, 1}});
  body += "set title " + gq("zoom: " + fmtg(z0, 4) + " s to " + fmtg(z1, 4) + " s (every sample)") +
          "\nset key off\nset xlabel 'time t (s)'\nset xrange [" + gp(z0) + ":" + gp(z1) + "]\n" + tics('x', z0, z1, 6) +
          panel(d, dat, {{ts, "#d62728", envelope(sign.trace, get_u, z0, z1, 100000), 1.2, 1},
                         {ta, "#1f77b4", envelope(sat.trace, get_u, z0, z1, 100000), 1.8, 1}});
  body += "unset multiplot\n";
  p.body = body;
  p.data = d.text();
  p.caption = "Sliding-mode control signal sat(u) with sign(s) against the boundary layer sat(s/φ) (" + sign_src +
              " against " + sat_src + "): chattering " + fmtg(sign.sim.chattering, 4) + " V/s against " +
              fmtg(sat.sim.chattering, 4) + " V/s.";
  return p;
}

std::string terminal(const Plot& p, bool png) {
  const std::string size = std::to_string(p.width) + "," + std::to_string(p.height);
  if (png)
    return "set terminal pngcairo size " + size + " noenhanced font 'DejaVu Sans,11' linewidth 1 background '#ffffff'\n";
  return "set terminal svg size " + size + " fixed noenhanced font 'DejaVu Sans,11' linewidth 1 background '#ffffff'\n";
}

// ---------------------------------------------------------------- document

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

constexpr const char* kSensitivityText =
    "kv sensitivity (spread): the tuned compensator re-simulated with the valve gain kv changed by 8 relative "
    "amounts between -1e-9 and +1e-9 (far below any real tolerance); spread = (largest - smallest of those 8 MSEs) "
    "/ the MSE at the nominal kv. A smooth closed loop moves by about 1e-9 (shown as ~0 %); a spread of several % "
    "means the tuned point sits in a chaotic region of the loop (docs/MODEL.md section 8): its exact MSE is not "
    "reproducible on a real plant, though its level may be.";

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
    std::string agg = c.scenarios.aggregate;
    if (agg == "cvar") agg += " (mean of the worst " + fmtg(c.scenarios.cvar_alpha, 3) + " fraction)";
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

}  // namespace

void write_report(const std::vector<std::string>& files, const std::string& out_dir, const ReportOptions& opt) {
  if (files.empty()) throw ConfigError("report: no inputs (expected tuned-result or config JSON files)");
  if (report::find_program("gnuplot").empty())
    throw std::runtime_error("gnuplot: not found in PATH (expected gnuplot to render the report's plots; "
                             "install the Debian package gnuplot-nox)");
  std::vector<Input> inputs;
  std::set<std::string> labels;
  for (const auto& f : files) {
    Input in = load_input(f);
    std::string base = sanitize(fs::path(f).stem().string()), label = base;
    for (int k = 2; labels.count(label); ++k) label = base + "-" + std::to_string(k);
    labels.insert(label);
    in.label = label;
    build_variants(in);
    inputs.push_back(std::move(in));
  }
  for (auto& in : inputs) simulate_all(in);

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    throw OutputError(out_dir + ": cannot create the report folder" + (ec ? ": " + ec.message() : std::string()));

  // Plots.
  std::vector<Plot> plots;
  std::map<std::string, std::vector<std::size_t>> per_input;
  for (const auto& in : inputs) {
    auto add = [&](Plot p) {
      per_input[in.label].push_back(plots.size());
      plots.push_back(std::move(p));
    };
    add(tracking_plot(in));
    add(error_plot(in));
    add(control_plot(in));
    add(phase_plot(in));
    if (in.cfg.fuzzy || in.cfg.reference) add(membership_plot(in));
  }
  std::optional<std::size_t> convergence, switching, tradeoff;
  if (Plot t = tradeoff_plot(inputs); !t.body.empty()) {
    tradeoff = plots.size();
    plots.push_back(std::move(t));
  }
  if (Plot c = convergence_plot(inputs); !c.body.empty()) {
    convergence = plots.size();
    plots.push_back(std::move(c));
  }
  {
    const Variant *sign = nullptr, *sat = nullptr;
    std::string sign_src, sat_src;
    for (const auto& in : inputs)
      for (const auto& v : in.v) {
        const Family f = family_of(v.cfg);
        // Prefer the plain controllers (no compensation) of each switching law, plain configs first.
        auto rank = [](const Variant* x) { return !x ? 9 : (x->cfg.fuzzy ? 2 : 0) + (x->key == "config" ? 0 : 1); };
        auto better = [&](const Variant* cur) { return rank(&v) < rank(cur); };
        const std::string src = v.key == "config" ? in.label : in.label + ": " + v.key;
        if (f == Family::sm_sign && better(sign)) sign = &v, sign_src = src;
        if (f == Family::sm_sat && better(sat)) sat = &v, sat_src = src;
      }
    if (sign && sat) {
      switching = plots.size();
      plots.push_back(switching_plot(*sign, sign_src, *sat, sat_src));
    }
  }
  std::string script = "# Rendered by ehstune report; re-run with `gnuplot report.gp` in this folder.\n";
  std::vector<bool> kinds{true};  // PNG, then SVG on request
  if (opt.svg) kinds.push_back(false);
  for (const auto& p : plots) {
    write_file_atomic((fs::path(out_dir) / (p.name + ".dat")).string(), p.data);
    for (bool png : kinds) {
      script += "\n" + terminal(p, png) + "set output " + gq(p.name + (png ? ".png" : ".svg")) + "\n" + p.body +
                "unset output\n";
    }
  }
  write_file_atomic((fs::path(out_dir) / "report.gp").string(), script);
  for (const auto& p : plots)
    for (const char* ext : {".png", ".svg"}) fs::remove(fs::path(out_dir) / (p.name + ext), ec);
  report::run_gnuplot(out_dir, "report.gp");
  if (!opt.gnuplot) {  // the sources were only needed to render
    for (const auto& p : plots) fs::remove(fs::path(out_dir) / (p.name + ".dat"), ec);
    fs::remove(fs::path(out_dir) / "report.gp", ec);
  }
  const std::string svg_ext = opt.svg ? ".svg" : ".png";
  for (const auto& p : plots)
    for (const std::string& ext : {std::string(".png"), svg_ext}) {
      const fs::path f = fs::path(out_dir) / (p.name + ext);
      if (!fs::is_regular_file(f) || fs::file_size(f) == 0)
        throw std::runtime_error("gnuplot: did not render " + f.string());
    }

  // Document.
  Document doc;
  doc.heading(1, "ehstune report");
  doc.paragraph("Tuned results and configs of the electro-hydraulic servo loop compared with the study \"Analysis of "
                "fuzzy compensation applied on the control of electro-hydraulic servo systems\" (docs/MODEL.md). "
                "Tables come from the result files; plots from re-simulating each config (ehstune " EHS_VERSION ").");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& in : inputs) {
      std::string method = "–", evals = "–", wall = "–", complete = "–";
      if (in.tuned) {
        method = in.doc.value("method", "?");
        evals = std::to_string(in.doc.value("evaluations", 0L));
        wall = fmtg(in.doc.value("wall_time_s", NAN), 3);
        complete = in.doc.value("complete", true) ? "yes" : "no (interrupted)";
      }
      rows.push_back({in.label, "`" + in.file + "`", in.name, inputs_kind(in), method, evals, wall, complete});
    }
    doc.table({"label", "file", "name", "kind", "method", "evaluations", "wall time (s)", "complete"}, rows);
  }

  if (tradeoff) {
    doc.heading(2, "MSE against chattering");
    const Plot& p = plots[*tradeoff];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }

  doc.heading(2, "Table 1: the study and ehstune");
  doc.paragraph("The study's columns are its own numbers as printed (docs/MODEL.md §6); its SM rows are compared with "
                "ehstune's boundary-layer SM (sat). ehstune's columns are read from the result files: for a tuned "
                "result its uncompensated controller, its start (the equal sets), its reference (the heuristic "
                "sets) and its tuned compensator; a plain config is simulated. Improvement is 1 - MSE/MSE of the "
                "uncompensated controller of the same result (for configs: of the uncompensated config of the same "
                "controller among the inputs). MSE in m², std of x in m (population), chattering = mean |Δsat(u)| "
                "per second (V/s), effort = mean sat(u)² (V²). Results with scenarios show means over their "
                "training scenarios and, where held-out scenarios exist, train / validation MSE.");
  {
    report::Block t = table1(inputs);
    doc.table(t.header, t.rows);
  }

  std::vector<ResultRow> rr;
  for (const auto& in : inputs)
    if (in.tuned) rr.push_back({in.label, in.doc});
  if (!rr.empty()) {
    doc.heading(2, "Tuned results");
    doc.paragraph("One row per tuned result (what each one optimised is stated in its own section below). "
                  "tuned/heuristic = MSE tuned / MSE of the study's heuristic sets; better than start = 1 - MSE "
                  "tuned / MSE start. " + std::string(kSensitivityText));
    doc.markdown_table(results_table(rr));
  }
  if (convergence) {
    doc.heading(2, "Convergence");
    const Plot& p = plots[*convergence];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }
  if (switching) {
    doc.heading(2, "Sliding mode: sign against sat");
    const Plot& p = plots[*switching];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }
  for (const auto& in : inputs) {
    doc.heading(2, in.label + ": " + in.name);
    std::string intro = "`" + in.file + "`: " + inputs_kind(in) + ".";
    if (in.tuned) {
      std::string stop = in.doc.value("stop_reason", "?");
      while (!stop.empty() && (stop.back() == '.' || stop.back() == ' ')) stop.pop_back();
      intro += " Method " + in.doc.value("method", "?") + ", seed " + std::to_string(in.doc.value("seed", 0ULL)) + ", " +
               std::to_string(in.doc.value("starts", 1)) + " start(s), " +
               std::to_string(in.doc.value("evaluations", 0L)) + " evaluations, stop reason: " + stop + ".";
      if (!in.start_source.empty()) intro += " Start set: " + in.start_source + ".";
    }
    doc.paragraph(intro);
    if (in.tuned) optimisation_section(doc, in);
    sets_table(doc, in);
    for (const auto& n : in.notes) doc.paragraph(n);
    for (std::size_t i : per_input[in.label]) {
      const Plot& p = plots[i];
      doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
    }
  }
  doc.heading(2, "Files");
  doc.paragraph(std::string("Every plot is a PNG rendered by gnuplot") +
                (opt.svg ? ", with an SVG of it next to it" : "") +
                (opt.gnuplot ? ", from `report.gp` and the `.dat` files in this folder (`gnuplot report.gp` "
                               "re-renders them)"
                             : "") +
                ". Plot data are reduced to what the figures resolve: time series as the minimum and maximum of each "
                "of 800 time buckets (about one per pixel column), phase-plane paths snapped to a 320 × 320 grid "
                "per panel (under a pixel). report.md and report.html hold the same content; the HTML page has the "
                "images inline." +
                (opt.svg && opt.gnuplot ? ""
                                        : " `ehstune report --svg` adds SVG plots, `--gnuplot` keeps the gnuplot "
                                          "script and data."));

  write_file_atomic((fs::path(out_dir) / "report.md").string(), doc.markdown());
  write_file_atomic((fs::path(out_dir) / "report.html").string(), doc.html("ehstune report", out_dir));
}

}  // namespace ehs
