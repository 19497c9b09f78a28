#include "ehs/sweep/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "ehs/config/document_reader.hpp"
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
  SampleStats SweepStatistics::*stats;
  const char* name;
  const char* label;
};
constexpr MetricField kFields[] = {{&Metrics::mse, &SweepStatistics::mse, "mse", "mse (m²)"},
                                   {&Metrics::max_abs_e, &SweepStatistics::max_abs_e, "max_abs_e", "max |e| (m)"},
                                   {&Metrics::chattering, &SweepStatistics::chattering, "chattering", "chattering (V/s)"},
                                   {&Metrics::effort, &SweepStatistics::effort, "effort", "effort (V²)"}};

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

SweepResult sweep_result(const SweepPlan& plan, const std::vector<Metrics>& ms) {
  if (ms.size() != plan.samples) throw std::invalid_argument("sweep_result: expected one Metrics per sample");
  const std::size_t dims = plan.ranges.size();
  auto values = [&](std::size_t i) {
    SweepValues v;
    for (std::size_t d = 0; d < dims; ++d) v.push_back(plan.value(i, d));
    return v;
  };
  SweepResult r;
  r.tool_version = EHS_VERSION;
  r.config_file = plan.config_file;
  r.config_hash = plan.config_hash;
  r.name = plan.config.name.empty() ? std::filesystem::path(plan.config_file).stem().string() : plan.config.name;
  r.compensator = plan.config.fuzzy ? std::string("fuzzy ") + name_of(plan.config.fuzzy->rules) : "none";
  r.samples = plan.samples;
  r.seed = plan.seed;
  r.ranges_source = plan.ranges_source;
  for (const auto& q : plan.ranges) r.ranges.push_back({q.key, q.written, q.nominal, q.lo, q.hi});
  r.percentiles = kPercentileDefinition;
  r.units = {{"mse", "m^2"}, {"max_abs_e", "m"}, {"chattering", "V/s"}, {"effort", "V^2"}};

  std::size_t worst = ms.size();
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (ms[i].diverged) {
      r.diverged.push_back({i, values(i), ms[i].diverged_at_s});
    } else if (std::isfinite(ms[i].mse) && (worst == ms.size() || ms[i].mse > ms[worst].mse)) {
      worst = i;
    }
  }
  for (const auto& f : kFields) {
    std::vector<double> v;
    v.reserve(ms.size());
    for (const auto& m : ms)
      if (!m.diverged && std::isfinite(m.*f.member)) v.push_back(m.*f.member);
    r.statistics.*f.stats = describe(std::move(v));
  }
  if (worst < ms.size()) r.worst = SweepWorst{worst, values(worst), ms[worst]};
  r.per_sample.reserve(ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i)
    r.per_sample.push_back({i, values(i), ms[i].diverged ? NAN : ms[i].mse, ms[i].diverged});
  return r;
}

nlohmann::json to_json(const SweepResult& r) {
  nlohmann::json doc;
  doc["tool"] = {{"name", r.tool_name}, {"version", r.tool_version}};
  doc["kind"] = "sweep";
  doc["config_file"] = r.config_file;
  doc["config_hash"] = r.config_hash;
  doc["name"] = r.name;
  doc["compensator"] = r.compensator;
  doc["sampling"] = r.sampling;
  doc["samples"] = r.samples;
  doc["seed"] = r.seed;
  doc["ranges_source"] = r.ranges_source;
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& q : r.ranges)
    rs.push_back({{"key", q.key}, {"range", q.range}, {"nominal", q.nominal}, {"lo", q.lo}, {"hi", q.hi}});
  doc["ranges"] = rs;
  doc["percentiles"] = r.percentiles;
  doc["units"] = r.units;
  nlohmann::json stats;
  for (const auto& f : kFields) stats[f.name] = to_json(r.statistics.*f.stats);
  doc["statistics"] = stats;
  if (r.worst) {
    nlohmann::json named;
    for (std::size_t d = 0; d < r.ranges.size() && d < r.worst->values.size(); ++d)
      named[r.ranges[d].key] = r.worst->values[d];
    doc["worst"] = {{"index", r.worst->index}, {"values", named}, {"metrics", to_json(r.worst->metrics)}};
  } else {
    doc["worst"] = nullptr;
  }
  nlohmann::json dl = nlohmann::json::array();
  for (const auto& d : r.diverged) dl.push_back({{"index", d.index}, {"values", d.values}, {"diverged_at_s", d.diverged_at_s}});
  doc["diverged"] = {{"count", r.diverged.size()}, {"samples", dl}};
  nlohmann::json per = nlohmann::json::array();
  for (const auto& p : r.per_sample)
    per.push_back({{"index", p.index}, {"values", p.values}, {"mse", finite_or_null(p.mse)}, {"diverged", p.diverged}});
  doc["per_sample"] = std::move(per);
  null_non_finite(doc);
  return doc;
}

nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<Metrics>& ms) { return to_json(sweep_result(plan, ms)); }

namespace {

// --- reading: every member checked, a wrong document is a ConfigError naming the JSON path ---

using DocReader = DocumentReader;
constexpr const char* kSweepWriter = "`ehstune sweep`";

/// A sample's values: one number per range.
SweepValues read_values(const DocReader& r, std::size_t dims) {
  if (r.size() != dims)
    r.fail("", "has " + std::to_string(r.raw().size()) + " values, not one per range (" + std::to_string(dims) + ")");
  SweepValues v;
  for (std::size_t d = 0; d < dims; ++d) v.push_back(r.at(d).number_value());
  return v;
}

SampleStats read_stats(const DocReader& r) {
  SampleStats s;
  s.n = r.index("n");
  double SampleStats::*members[] = {&SampleStats::mean, &SampleStats::std, &SampleStats::min, &SampleStats::p5,
                                    &SampleStats::p25,  &SampleStats::p50, &SampleStats::p75, &SampleStats::p95,
                                    &SampleStats::p99,  &SampleStats::max};
  const char* names[] = {"mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "p99", "max"};
  for (std::size_t k = 0; k < 10; ++k) {
    const double v = r.num(names[k]);
    if (s.n == 0 && !std::isnan(v)) r.at(names[k]).fail("", "is a number while n is 0, not null");
    s.*members[k] = s.n == 0 ? 0.0 : v;
  }
  return s;
}

}  // namespace

SweepResult sweep_result_from_json(const nlohmann::json& j, const std::string& file) {
  const DocReader r(j, file, "", kSweepWriter);
  SweepResult s;
  const DocReader tool = r.at("tool");
  s.tool_name = tool.str("name");
  s.tool_version = tool.str("version");
  if (r.str("kind") != "sweep") r.at("kind").fail("", "is \"" + one_line(r.str("kind")) + "\", not \"sweep\"");
  s.config_file = r.str("config_file");
  s.config_hash = r.str("config_hash");
  s.name = r.str("name");
  s.compensator = r.str("compensator");
  s.sampling = r.str("sampling");
  s.samples = r.index("samples");
  {
    const DocReader v = r.at("seed");
    if (!v.raw().is_number_unsigned() && !(v.raw().is_number_integer() && v.raw().get<std::int64_t>() >= 0))
      v.fail("", "is " + json_type_name(v.raw()) + ", not a whole number");
    s.seed = v.raw().get<std::uint64_t>();
  }
  s.ranges_source = r.str("ranges_source");
  const DocReader rs = r.at("ranges");
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const DocReader q = rs.at(i);
    SweepRangeInfo info{q.str("key"), q.at("range").raw(), q.num("nominal"), q.num("lo"), q.num("hi")};
    if (!info.range.is_string() && !info.range.is_array())
      q.at("range").fail("", "is " + json_type_name(info.range) + ", not a range (\"±5%\" or [lo, hi])");
    s.ranges.push_back(std::move(info));
  }
  const std::size_t dims = s.ranges.size();
  s.percentiles = r.str("percentiles");
  const DocReader units = r.at("units");
  if (!units.raw().is_object()) units.fail("", "is " + json_type_name(units.raw()) + ", not an object");
  for (auto it = units.raw().begin(); it != units.raw().end(); ++it) s.units[it.key()] = units.str(it.key().c_str());
  const DocReader st = r.at("statistics");
  for (const auto& f : kFields) s.statistics.*f.stats = read_stats(st.at(f.name));
  const DocReader w = r.at("worst");
  if (!w.raw().is_null()) {
    SweepWorst worst;
    worst.index = w.index("index");
    const DocReader named = w.at("values");
    for (const auto& q : s.ranges) worst.values.push_back(named.at(q.key).number_value());
    if (named.raw().size() != dims)
      named.fail("", "has " + std::to_string(named.raw().size()) + " values, not one per range (" + std::to_string(dims) + ")");
    worst.metrics = read_metrics(w.at("metrics"));
    s.worst = std::move(worst);
  }
  const DocReader dv = r.at("diverged");
  const DocReader dl = dv.at("samples");
  for (std::size_t i = 0; i < dl.size(); ++i) {
    const DocReader d = dl.at(i);
    s.diverged.push_back({d.index("index"), read_values(d.at("values"), dims), d.num("diverged_at_s")});
  }
  if (dv.index("count") != s.diverged.size())
    dv.at("count").fail("", "is " + std::to_string(dv.index("count")) + ", not the number of samples listed (" +
                                std::to_string(s.diverged.size()) + ")");
  const DocReader per = r.at("per_sample");
  for (std::size_t i = 0; i < per.size(); ++i) {
    const DocReader p = per.at(i);
    s.per_sample.push_back({p.index("index"), read_values(p.at("values"), dims), p.num("mse"), p.boolean("diverged")});
  }
  if (s.per_sample.size() != s.samples)
    per.fail("", "has " + std::to_string(s.per_sample.size()) + " samples, not \"samples\" (" + std::to_string(s.samples) + ")");
  return s;
}

void to_json(nlohmann::json& j, const SweepResult& r) { j = to_json(r); }
void from_json(const nlohmann::json& j, SweepResult& r) { r = sweep_result_from_json(j); }

namespace {

/// Display width of UTF-8 text (code points; the labels hold no wide characters).
std::size_t width_of(const std::string& s) {
  std::size_t w = 0;
  for (unsigned char c : s) w += (c & 0xC0) != 0x80;
  return w;
}

std::string pad(const std::string& s, std::size_t w) { return s + std::string(w > width_of(s) ? w - width_of(s) : 0, ' '); }

std::string num(double v) { return std::isfinite(v) ? format_g(v, 4) : "–"; }
std::string num(const nlohmann::json& v) { return v.is_number() ? format_g(v.get<double>(), 4) : "–"; }

/// A statistic as the document holds it: null when there are no values or it is not finite.
double stat(const SampleStats& st, const char* col) {
  if (st.n == 0) return NAN;
  const std::string c = col;
  return c == "mean" ? st.mean : c == "std" ? st.std : c == "min" ? st.min : c == "p5" ? st.p5 : c == "p25" ? st.p25
         : c == "p50" ? st.p50 : c == "p75" ? st.p75 : c == "p95" ? st.p95 : c == "p99" ? st.p99 : st.max;
}

std::string named_values(const SweepResult& r, const SweepValues& v) {
  std::string s;
  for (std::size_t d = 0; d < r.ranges.size(); ++d)
    s += std::string(d ? ", " : "") + r.ranges[d].key + " = " + num(d < v.size() ? v[d] : nlohmann::json());
  return s;
}

}  // namespace

std::string SweepResult::brief_report() const {
  const SampleStats& m = statistics.mse;
  std::string s = "sweep: " + name + ": " + std::to_string(samples) + " samples, " + std::to_string(diverged.size()) +
                  " diverged; mse p50 " + num(stat(m, "p50")) + " m², p95 " + num(stat(m, "p95")) + " m², max " +
                  num(stat(m, "max")) + " m²\n";
  s += worst ? "worst MSE: sample " + std::to_string(worst->index) + " (" + named_values(*this, worst->values) + ")\n"
             : std::string("worst MSE: none (every sample diverged)\n");
  return s;
}

std::string sweep_summary(const SweepResult& r) {
  std::string s = "sweep: " + r.name + " (" + r.config_file + ", " + r.compensator + "): " + std::to_string(r.samples) +
                  " Latin-hypercube samples, seed " + std::to_string(r.seed) + "\n";
  s += "ranges:";
  bool first = true;
  for (const auto& q : r.ranges) {
    s += std::string(first ? " " : ", ") + q.key + " " +
         (q.range.is_string() ? q.range.get<std::string>() + " = " : std::string()) + "[" + num(q.lo) + ", " +
         num(q.hi) + "]";
    first = false;
  }
  s += "\n";
  s += "diverged: " + std::to_string(r.diverged.size()) + " of " + std::to_string(r.samples) +
       " (left out of the statistics)\n";
  const char* cols[] = {"mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "p99", "max"};
  auto row = [&](const std::string& label, auto&& cell) {
    std::string line = pad(label, 17);
    for (const char* c : cols) line += " " + pad(cell(c), 10);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    s += line + "\n";
  };
  row("", [](const char* c) { return std::string(c); });
  for (const auto& f : kFields) row(f.label, [&](const char* c) { return num(stat(r.statistics.*f.stats, c)); });
  if (r.worst) {
    s += "worst MSE: sample " + std::to_string(r.worst->index) + " (" + named_values(r, r.worst->values) +
         "): mse " + num(r.worst->metrics.mse) + " m², max |e| " + num(r.worst->metrics.max_abs_e) + " m\n";
  } else {
    s += "worst MSE: none (every sample diverged)\n";
  }
  s += "percentiles: R type 7 (linear interpolation between closest ranks)\n";
  return s;
}

std::string sweep_summary(const nlohmann::json& doc) { return sweep_summary(sweep_result_from_json(doc)); }

std::string default_sweep_out(const std::string& config_file) {
  return "results/sweep/" + std::filesystem::path(config_file).stem().string() + ".json";
}

void write_sweep(const std::string& path, const SweepResult& r) { write_sweep(path, to_json(r)); }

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
