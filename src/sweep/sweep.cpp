#include "ehs/sweep/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "ehs/core/format.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs {

namespace {

constexpr const char* kPercentileDefinition =
    "R type 7: linear interpolation between closest ranks, h = (n-1)p, Q = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]) "
    "over the n sorted values of the samples that did not diverge";

/// The metrics the document describes: member, JSON name, label with unit.
struct MetricField {
  double Metrics::*member;
  const char* name;
  const char* label;
};
constexpr MetricField kFields[] = {{&Metrics::mse, "mse", "mse (m²)"},
                                   {&Metrics::max_abs_e, "max_abs_e", "max |e| (m)"},
                                   {&Metrics::chattering, "chattering", "chattering (V/s)"},
                                   {&Metrics::effort, "effort", "effort (V²)"}};

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// No NaN or infinity reaches a document: every non-finite number becomes null.
void null_non_finite(nlohmann::json& j) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) j = nullptr;
  } else if (j.is_structured()) {
    for (auto& v : j) null_non_finite(v);
  }
}

/// Runs body(i) for i in [lo, hi) on `threads` threads; rethrows the exception of the lowest
/// failing i (so the message does not depend on the thread count).
template <class Body>
void parallel_for_first_error(std::size_t lo, std::size_t hi, int threads, Body&& body) {
  // Indices above a known failure are skipped; the lowest failing one is never skipped.
  std::atomic<std::size_t> bad{hi};
  std::exception_ptr err;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16) if (hi - lo > 1)
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(lo); k < static_cast<std::ptrdiff_t>(hi); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (i > bad.load(std::memory_order_relaxed)) continue;
    try {
      body(i);
    } catch (...) {
#pragma omp critical(ehs_sweep_error)
      if (i < bad.load()) {
        bad.store(i);
        err = std::current_exception();
      }
    }
  }
  if (err) std::rethrow_exception(err);
}

std::string range_text(const SampleRange& r) {
  if (r.written.is_string()) return r.written.get<std::string>();
  return r.written.dump();
}

void add_config_ranges(SweepPlan& p, const nlohmann::json& ranges, const std::string& path) {
  for (auto it = ranges.begin(); it != ranges.end(); ++it) {
    const std::string where = p.config_file + ": " + path + "/" + pointer_escape(it.key());
    SampleRange r = parse_sample_range(it.key(), it.value(), p.base, where);
    for (const auto& q : p.ranges)
      if (q.pointer == r.pointer) throw ConfigError(where + ": repeats the key " + q.key + " (expected each key once)");
    p.ranges.push_back(std::move(r));
  }
}

}  // namespace

SimSpec SweepPlan::spec(std::size_t i) const {
  return scenario_spec(base, sample_overrides(ranges, point(i)), config_file + ": sweep sample " + std::to_string(i), "");
}

SweepPlan plan_sweep(const std::string& file, const SweepOptions& o) {
  if (o.samples < 1 || o.samples > SweepOptions::kMaxSamples)
    throw ConfigError("--samples: is " + std::to_string(o.samples) + " (expected a whole number from 1 to " +
                      std::to_string(SweepOptions::kMaxSamples) + ")");
  SweepPlan p;
  p.config_file = file;
  p.samples = static_cast<std::size_t>(o.samples);
  p.seed = o.seed;
  const nlohmann::json doc = read_json_file(file);
  p.config = parse_config(doc, file);
  const bool is_result = doc.is_object() && doc.contains("config") && doc.contains("tool");  // as parse_config
  const std::string root = is_result ? "/config" : "";
  p.config_hash = config_hash(p.config);
  p.base = scenario_base(p.config);
  p.objective = objective_spec(p.config);

  if (!o.ranges.empty()) {
    p.ranges_source = "--range";
    for (const std::string& arg : o.ranges) {
      const std::string where = "--range " + clip(arg);
      const auto eq = arg.find('=');
      if (eq == std::string::npos || eq == 0)
        throw ConfigError(where + ": is not KEY=RANGE (expected e.g. --range plant.kv=±5% or --range plant.Ps=[6.2e6,7.8e6])");
      const std::string key = arg.substr(0, eq), text = arg.substr(eq + 1);
      nlohmann::json range = text;
      if (!text.empty() && text.front() == '[') {
        try {
          range = parse_json_text(text, where);  // strict: depth-limited (a 60 000-deep array crashed a copy)
        } catch (const std::exception&) {
          throw ConfigError(where + ": is not [lo, hi] (expected two numbers, e.g. [6.2e6,7.8e6])");
        }
      }
      SampleRange r = parse_sample_range(key, range, p.base, where);
      for (const auto& q : p.ranges)
        if (q.pointer == r.pointer)
          throw ConfigError(where + ": repeats the key of --range " + q.key + "=" + range_text(q) + " (expected each key once)");
      p.ranges.push_back(std::move(r));
    }
  } else {
    const nlohmann::json& sc = p.config.scenarios_json;
    for (const char* group : {"validation", "train"}) {
      if (!sc.is_object() || !sc.contains(group) || !sc[group].is_object() || !sc[group].contains("sample")) continue;
      const std::string path = root + "/scenarios/" + group + "/sample/ranges";
      add_config_ranges(p, sc[group]["sample"]["ranges"], path);
      p.ranges_source = file + ": " + path;
      break;
    }
    if (p.ranges.empty())
      throw ConfigError("--range: none given, and " + file +
                        " has no scenarios sample ranges (expected --range KEY=RANGE, e.g. --range plant.kv=±5% "
                        "--range plant.Ps=[6.2e6,7.8e6], or a config with \"scenarios\": {\"validation\": {\"sample\": "
                        "{\"ranges\": {...}}}})");
  }

  const std::size_t dims = p.ranges.size();
  const auto pts = latin_hypercube(p.samples, dims, p.seed);
  p.points.resize(p.samples * dims);
  for (std::size_t i = 0; i < p.samples; ++i) std::copy(pts[i].begin(), pts[i].end(), p.points.begin() + i * dims);
  // Every sample is a validated config, so a bad draw (a mass range reaching below 0, a dt that
  // does not divide the controller period) fails here, before any simulation.
  parallel_for_first_error(0, p.samples, default_threads(), [&](std::size_t i) { (void)p.spec(i); });
  return p;
}

std::size_t evaluate_sweep(const SweepPlan& plan, std::size_t begin, std::size_t end, int threads, Metrics* out,
                           const SweepProgress& progress) {
  if (begin > end || end > plan.samples) throw std::out_of_range("evaluate_sweep: [begin, end) is outside the plan's samples");
  const int t = threads > 0 ? threads : default_threads();
  const FuzzySpec* f = plan.config.fuzzy ? &*plan.config.fuzzy : nullptr;
  // Tables (supply pressure and x_d at every step) are only worth building once for many runs:
  // samples that do not vary what they hold share the nominal's (bit-identical either way).
  SimSpec nominal = plan.config.spec;
  std::shared_ptr<const SimTables> tables;
  // Blocks bound the memory (one SimSpec per sample of the block) and set the progress rate.
  constexpr std::size_t kBlock = 512;
  std::size_t done = 0;
  for (std::size_t lo = begin; lo < end; lo += kBlock) {
    const std::size_t hi = std::min(end, lo + kBlock);
    std::vector<SimSpec> specs(hi - lo);
    parallel_for_first_error(lo, hi, t, [&](std::size_t i) { specs[i - lo] = plan.spec(i); });
    for (auto& s : specs)
      if (same_tables(s, nominal)) {
        if (!tables) tables = make_tables(nominal);
        s.tables = tables;
      }
    const Evaluator ev(Parameterization::none(), std::move(specs), plan.objective, t);
    const std::vector<Metrics> ms = ev.evaluate_spec(f);
    std::copy(ms.begin(), ms.end(), out + (lo - begin));
    done = hi - begin;
    if (progress && !progress(done)) break;
  }
  return done;
}

double percentile_sorted(std::span<const double> x, double p) {
  if (x.empty()) throw std::invalid_argument("percentile_sorted: no values");
  const double h = static_cast<double>(x.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto k = static_cast<std::size_t>(std::floor(h));
  if (k + 1 >= x.size()) return x.back();
  return x[k] + (h - static_cast<double>(k)) * (x[k + 1] - x[k]);
}

SampleStats describe(std::vector<double> v) {
  SampleStats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  s.p5 = percentile_sorted(v, 0.05);
  s.p25 = percentile_sorted(v, 0.25);
  s.p50 = percentile_sorted(v, 0.50);
  s.p75 = percentile_sorted(v, 0.75);
  s.p95 = percentile_sorted(v, 0.95);
  s.p99 = percentile_sorted(v, 0.99);
  return s;
}

nlohmann::json to_json(const SampleStats& s) {
  auto v = [&](double x) { return s.n ? finite_or_null(x) : nlohmann::json(nullptr); };
  return {{"n", s.n},         {"mean", v(s.mean)}, {"std", v(s.std)}, {"min", v(s.min)}, {"p5", v(s.p5)},
          {"p25", v(s.p25)},  {"p50", v(s.p50)},   {"p75", v(s.p75)}, {"p95", v(s.p95)}, {"p99", v(s.p99)},
          {"max", v(s.max)}};
}

nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<Metrics>& ms) {
  if (ms.size() != plan.samples) throw std::invalid_argument("sweep_json: expected one Metrics per sample");
  const std::size_t dims = plan.ranges.size();
  auto values = [&](std::size_t i) {
    nlohmann::json a = nlohmann::json::array();
    for (std::size_t d = 0; d < dims; ++d) a.push_back(plan.value(i, d));
    return a;
  };
  nlohmann::json doc;
  doc["tool"] = {{"name", "ehstune"}, {"version", EHS_VERSION}};
  doc["kind"] = "sweep";
  doc["config_file"] = plan.config_file;
  doc["config_hash"] = plan.config_hash;
  doc["name"] = plan.config.name.empty() ? std::filesystem::path(plan.config_file).stem().string() : plan.config.name;
  doc["compensator"] = plan.config.fuzzy ? std::string("fuzzy ") + name_of(plan.config.fuzzy->rules) : "none";
  doc["sampling"] = "latin-hypercube";
  doc["samples"] = plan.samples;
  doc["seed"] = plan.seed;
  doc["ranges_source"] = plan.ranges_source;
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : plan.ranges)
    rs.push_back({{"key", r.key}, {"range", r.written}, {"nominal", r.nominal}, {"lo", r.lo}, {"hi", r.hi}});
  doc["ranges"] = rs;
  doc["percentiles"] = kPercentileDefinition;
  doc["units"] = {{"mse", "m^2"}, {"max_abs_e", "m"}, {"chattering", "V/s"}, {"effort", "V^2"}};

  std::vector<std::size_t> diverged;
  std::size_t worst = ms.size();
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (ms[i].diverged) {
      diverged.push_back(i);
    } else if (std::isfinite(ms[i].mse) && (worst == ms.size() || ms[i].mse > ms[worst].mse)) {
      worst = i;
    }
  }
  nlohmann::json stats;
  for (const auto& f : kFields) {
    std::vector<double> v;
    v.reserve(ms.size());
    for (const auto& m : ms)
      if (!m.diverged && std::isfinite(m.*f.member)) v.push_back(m.*f.member);
    stats[f.name] = to_json(describe(std::move(v)));
  }
  doc["statistics"] = stats;
  if (worst < ms.size()) {
    nlohmann::json named;
    for (std::size_t d = 0; d < dims; ++d) named[plan.ranges[d].key] = plan.value(worst, d);
    doc["worst"] = {{"index", worst}, {"values", named}, {"metrics", to_json(ms[worst])}};
  } else {
    doc["worst"] = nullptr;
  }
  nlohmann::json dl = nlohmann::json::array();
  for (std::size_t i : diverged) dl.push_back({{"index", i}, {"values", values(i)}, {"diverged_at_s", ms[i].diverged_at_s}});
  doc["diverged"] = {{"count", diverged.size()}, {"samples", dl}};
  nlohmann::json per = nlohmann::json::array();
  for (std::size_t i = 0; i < ms.size(); ++i)
    per.push_back({{"index", i},
                   {"values", values(i)},
                   {"mse", ms[i].diverged ? nlohmann::json(nullptr) : finite_or_null(ms[i].mse)},
                   {"diverged", ms[i].diverged}});
  doc["per_sample"] = std::move(per);
  null_non_finite(doc);
  return doc;
}

namespace {

/// Display width of UTF-8 text (code points; the labels hold no wide characters).
std::size_t width_of(const std::string& s) {
  std::size_t w = 0;
  for (unsigned char c : s) w += (c & 0xC0) != 0x80;
  return w;
}

std::string pad(const std::string& s, std::size_t w) { return s + std::string(w > width_of(s) ? w - width_of(s) : 0, ' '); }

std::string num(const nlohmann::json& v) { return v.is_number() ? format_g(v.get<double>(), 4) : "–"; }

}  // namespace

std::string sweep_summary(const nlohmann::json& doc) {
  std::string s = "sweep: " + doc.value("name", std::string()) + " (" + doc.value("config_file", std::string()) + ", " +
                  doc.value("compensator", std::string()) + "): " + std::to_string(doc.value("samples", 0ul)) +
                  " Latin-hypercube samples, seed " + std::to_string(doc.value("seed", 0ull)) + "\n";
  s += "ranges:";
  bool first = true;
  for (const auto& r : doc["ranges"]) {
    s += std::string(first ? " " : ", ") + r["key"].get<std::string>() + " " +
         (r["range"].is_string() ? r["range"].get<std::string>() + " = " : std::string()) + "[" + num(r["lo"]) + ", " +
         num(r["hi"]) + "]";
    first = false;
  }
  s += "\n";
  const auto& dv = doc["diverged"];
  s += "diverged: " + std::to_string(dv["count"].get<std::size_t>()) + " of " +
       std::to_string(doc.value("samples", 0ul)) + " (left out of the statistics)\n";
  const char* cols[] = {"mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "p99", "max"};
  auto row = [&](const std::string& label, auto&& cell) {
    std::string line = pad(label, 17);
    for (const char* c : cols) line += " " + pad(cell(c), 10);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    s += line + "\n";
  };
  row("", [](const char* c) { return std::string(c); });
  for (const auto& f : kFields) row(f.label, [&](const char* c) { return num(doc["statistics"][f.name][c]); });
  const auto& w = doc["worst"];
  if (w.is_object()) {
    s += "worst MSE: sample " + std::to_string(w["index"].get<std::size_t>()) + " (";
    first = true;
    for (const auto& r : doc["ranges"]) {
      const std::string key = r["key"].get<std::string>();
      s += std::string(first ? "" : ", ") + key + " = " + num(w["values"].value(key, nlohmann::json()));
      first = false;
    }
    s += "): mse " + num(w["metrics"]["mse"]) + " m², max |e| " + num(w["metrics"]["max_abs_e"]) + " m\n";
  } else {
    s += "worst MSE: none (every sample diverged)\n";
  }
  s += "percentiles: R type 7 (linear interpolation between closest ranks)\n";
  return s;
}

std::string default_sweep_out(const std::string& config_file) {
  return "results/sweep/" + std::filesystem::path(config_file).stem().string() + ".json";
}

void write_sweep(const std::string& path, const nlohmann::json& doc) {
  // Indented, with one line per sample: readable and a tenth of the size of a fully indented array.
  nlohmann::json head = nlohmann::json::object();  // everything but the (large) per-sample array
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "per_sample") head[it.key()] = it.value();
  std::string s = head.dump(2);
  s.pop_back();  // the closing brace of the object
  while (!s.empty() && s.back() == '\n') s.pop_back();
  s += ",\n  \"per_sample\": [";
  const auto it = doc.find("per_sample");  // (a reference: the array is most of the document)
  const std::size_t n = it != doc.end() && it->is_array() ? it->size() : 0;
  for (std::size_t i = 0; i < n; ++i) s += (i ? ",\n    " : "\n    ") + (*it)[i].dump();
  s += n ? "\n  ]\n}\n" : "]\n}\n";
  write_file_atomic(path, s);
}

}  // namespace ehs
