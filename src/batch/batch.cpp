#include "ehs/batch/batch.hpp"

#include <glob.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "ehs/config/json_reader.hpp"
#include "ehs/core/format.hpp"
#include "ehs/core/hash.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/optimizers/nlopt_adapter.hpp"
#include "ehs/tune/parameterization.hpp"
#include "ehs/tune/summary.hpp"

namespace ehs {

namespace fs = std::filesystem;

namespace {

std::string g(double v, int prec = 6) { return format_g(v, prec); }

std::string dq(const std::string& s) { return "\"" + s + "\""; }

std::vector<std::string> method_names() {
  std::vector<std::string> v;
  for (const auto& m : all_methods()) v.push_back(m.name);
  return v;
}

/// "is "x" (expected a method of `ehstune methods`); did you mean "y"?"
std::string bad_method_what(const std::string& m) {
  const std::string near = closest_name(m, method_names());
  return "is " + dq(m) + " (expected a method of `ehstune methods`)" +
         (near.empty() ? std::string() : "; did you mean " + dq(near) + "?");
}

bool reentrant(const std::string& method) {
  const NloptMethod* m = find_nlopt_method(method);
  return !m || m->reentrant;  // Ceres methods keep all their state in the solve
}

/// The checks ehs::tune makes before any work, so that a batch fails before its first job.
/// Applying `a` then `b` (JSON merge patches) = applying compose(a, b) (for object members).
nlohmann::json compose_patches(nlohmann::json a, const nlohmann::json& b) {
  if (a.is_null()) return b;
  if (b.is_null()) return a;
  for (auto it = b.begin(); it != b.end(); ++it) {
    auto at = a.find(it.key());
    if (it.value().is_object() && at != a.end() && at->is_object()) *at = compose_patches(*at, it.value());
    else a[it.key()] = it.value();
  }
  return a;
}

nlohmann::json stop_json(const StopCriteria& s) {
  return {{"max_evals", s.max_evals}, {"xtol_rel", s.xtol_rel}, {"ftol_rel", s.ftol_rel}, {"max_time_s", s.max_time_s}};
}

int positive_int(JsonReader& r, const std::string& key, int def) {
  if (!r.has(key)) {  // null is an error (unsigned_integer says so), not the default
    r.accept(key);
    return def;
  }
  const std::uint64_t v = r.unsigned_integer(key, static_cast<std::uint64_t>(def));
  if (v < 1 || v > static_cast<std::uint64_t>(INT_MAX))
    r.fail(key, "is " + std::to_string(v) + " (expected an integer in [1, " + std::to_string(INT_MAX) + "])");
  return static_cast<int>(v);
}

/// The job settings every level of a jobs file may give (top level: the defaults).
struct JobSettings {
  int starts = 1;
  StopCriteria stop;
  nlohmann::json overrides;  // null = none
};

JobSettings read_settings(JsonReader& r, const JobSettings& def) {
  JobSettings s = def;
  s.starts = positive_int(r, "starts", def.starts);
  s.stop.max_evals = positive_int(r, "max_evals", def.stop.max_evals);
  s.stop.xtol_rel = r.number("xtol_rel", def.stop.xtol_rel, JsonReader::non_negative());
  s.stop.ftol_rel = r.number("ftol_rel", def.stop.ftol_rel, JsonReader::non_negative());
  s.stop.max_time_s = r.number("max_time_s", def.stop.max_time_s, JsonReader::non_negative());
  const nlohmann::json& ov = r.raw("overrides");
  if (!ov.is_null()) {
    if (!ov.is_object())
      r.fail("overrides", "is " + json_type_name(ov) + " (expected an object: a JSON merge patch of the config)");
    s.overrides = compose_patches(def.overrides, ov);
  }
  return s;
}

std::string escape_glob(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '*' || c == '?' || c == '[' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

bool has_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

fs::path resolve(const fs::path& base, const std::string& p) {
  const fs::path pp(p);
  return (pp.is_absolute() ? pp : base / pp).lexically_normal();
}

/// A config entry: an existing file, or a glob with at least one match (sorted).
std::vector<std::string> config_paths(const std::string& entry, const fs::path& base, const std::string& where) {
  auto fail = [&](const std::string& what) { throw ConfigError(where + ": " + what); };
  if (entry.empty()) fail("is empty (expected a config file path)");
  std::vector<std::string> out;
  if (has_glob(entry)) {
    const fs::path pat(entry);
    const std::string pattern = pat.is_absolute() ? entry : escape_glob(base.string()) + (base.empty() ? "" : "/") + entry;
    glob_t gl{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &gl);
    if (rc == 0)
      for (std::size_t i = 0; i < gl.gl_pathc; ++i) {
        std::error_code ec;
        if (fs::is_regular_file(gl.gl_pathv[i], ec)) out.push_back(fs::path(gl.gl_pathv[i]).lexically_normal().string());
      }
    ::globfree(&gl);
    if (out.empty())
      fail(dq(entry) + " matches no file (expected a glob matching config files; relative to the jobs file's folder)");
    return out;
  }
  const fs::path p = resolve(base, entry);
  std::error_code ec;
  if (!fs::exists(p, ec))
    fail(dq(entry) + ": " + p.string() +
         " does not exist (expected a config file; relative paths are from the jobs file's folder)");
  if (!fs::is_regular_file(p, ec)) fail(dq(entry) + ": " + p.string() + " is not a file (expected a config file)");
  out.push_back(p.string());
  return out;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n[0] == '.' || n.size() > 200) return false;
  for (unsigned char c : n)
    if (!(std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+' || c == '=' || c == ',')) return false;
  return true;
}

/// Parsed configs by (file, overrides): the product form reads each config once.
using ConfigCache = std::map<std::string, Config>;

Config parse_job_config(const std::string& file, const nlohmann::json& overrides, ConfigCache* cache) {
  const std::string key = file + "\n" + overrides.dump();
  if (cache) {
    if (auto it = cache->find(key); it != cache->end()) return it->second;
  }
  nlohmann::json raw = read_json_file(file);
  if (!overrides.is_null() && raw.is_object()) {  // (not an object: parse_config says so)
    const bool is_result = raw.contains("config") && raw.contains("tool");
    nlohmann::json& target = is_result ? raw["config"] : raw;
    if (target.is_object()) target.merge_patch(overrides);
  }
  Config c = parse_config(raw, file);
  if (cache) cache->emplace(key, c);
  return c;
}

BatchJob make_job_impl(const std::string& config_file, const nlohmann::json& overrides, const std::string& method,
                       std::uint64_t seed, int starts, const StopCriteria& stop, const std::string& name,
                       const std::string& where, ConfigCache* cache) {
  try {
    if (!is_method(method)) throw ConfigError("--method: " + bad_method_what(method));
    BatchJob j;
    j.name = name;
    j.config_file = config_file;
    j.overrides = overrides;
    j.config = parse_job_config(config_file, overrides, cache);
    check_tunable(j.config, method);
    j.config_hash = config_hash(j.config);
    j.method = method;
    j.seed = seed;
    j.starts = std::max(1, starts);
    j.stop = stop;
    j.where = where;
    return j;
  } catch (const ConfigError& e) {
    if (where.empty()) throw;
    throw ConfigError(where + ": " + e.what());
  }
}

std::string auto_name(const std::string& config_file, const std::string& method, std::uint64_t seed) {
  return fs::path(config_file).stem().string() + "." + method + ".s" + std::to_string(seed);
}

const nlohmann::json* at(const nlohmann::json& j, const char* pointer) {
  if (!j.is_object()) return nullptr;
  const nlohmann::json::json_pointer p(pointer);
  if (!j.contains(p)) return nullptr;
  return &j.at(p);
}

nlohmann::json number_at(const nlohmann::json& j, const char* pointer) {
  const nlohmann::json* v = at(j, pointer);
  return v && v->is_number() ? *v : nlohmann::json(nullptr);
}

std::string cell(const nlohmann::json& v, int prec = 5) {
  if (v.is_number_float()) return g(v.get<double>(), prec);
  if (v.is_number()) return v.dump();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return "–";
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string relative_to(const std::string& file, const std::string& dir) {
  std::error_code ec;
  const fs::path rel = fs::path(file).lexically_relative(fs::path(dir));
  return rel.empty() ? file : rel.string();
}

void probe_dir_writable(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string tmpl = (fs::path(dir) / ".ehstune-probe.XXXXXX").string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw OutputError(dir + ": cannot be written: " + std::strerror(errno));
  ::close(fd);
  ::unlink(tmpl.c_str());
}

}  // namespace

void check_out_dir(const std::string& dir) { probe_dir_writable(dir); }

std::string default_batch_out_dir(const std::string& jobs_file) {
  return (fs::path("results") / "batch" / fs::path(jobs_file).stem()).string();
}

BatchJob make_job(const std::string& config_file, const nlohmann::json& overrides, const std::string& method,
                  std::uint64_t seed, int starts, const StopCriteria& stop, const std::string& name,
                  const std::string& where) {
  return make_job_impl(config_file, overrides, method, seed, starts, stop, name, where, nullptr);
}

Batch load_batch(const std::string& jobs_file) { return parse_batch(read_json_file(jobs_file), jobs_file); }

Batch parse_batch(const nlohmann::json& j, const std::string& file) {
  JsonReader r(j, file, "");
  const fs::path base = fs::path(file).parent_path();
  Batch b;
  b.file = file;
  b.out_dir = r.string("out_dir", default_batch_out_dir(file));
  if (b.out_dir.empty()) r.fail("out_dir", "is empty (expected a folder)");
  const JobSettings top = read_settings(r, JobSettings{});

  // Every job's description first (cheap checks, in file order), then the configs.
  struct Pending {
    std::string config, method, name, where;
    std::uint64_t seed;
    JobSettings s;
  };
  std::vector<Pending> pend;
  std::set<std::string> taken{"summary", "pareto"};
  std::map<std::string, std::string> explicit_at;

  const nlohmann::json& jobs = r.raw("jobs");
  if (!jobs.is_null()) {
    if (!jobs.is_array()) r.fail("jobs", "is " + json_type_name(jobs) + " (expected an array of job objects)");
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const std::string p = "/jobs/" + std::to_string(i);
      JsonReader jr(jobs[i], file, p);
      if (!jr.has_value("config")) jr.fail_missing("config", "a config file path");
      const std::string cfg = jr.string("config", "");
      if (has_glob(cfg)) jr.fail("config", "is a glob " + dq(cfg) + " (expected one config file; use \"configs\" for globs)");
      Pending pe;
      pe.config = config_paths(cfg, base, file + ": " + p + "/config").front();
      pe.method = jr.string("method", "cobyla");
      if (!is_method(pe.method)) jr.fail("method", bad_method_what(pe.method));
      pe.seed = jr.unsigned_integer("seed", 0);
      pe.s = read_settings(jr, top);
      pe.name = jr.string("name", "");
      if (jr.has_value("name")) {
        if (!valid_name(pe.name))
          jr.fail("name", "is " + dq(pe.name) +
                              " (expected a file name: letters, digits, . _ - + = , not starting with '.')");
        if (pe.name == "summary" || pe.name == "pareto" || pe.name.rfind("summary.", 0) == 0)
          jr.fail("name", "is " + dq(pe.name) + ", the name of the batch's own output (expected another name)");
        if (auto it = explicit_at.find(pe.name); it != explicit_at.end())
          jr.fail("name", "is " + dq(pe.name) + ", already the name of " + it->second + " (expected a unique name)");
        explicit_at[pe.name] = p;
        taken.insert(pe.name);
      }
      pe.where = file + ": " + p;
      jr.finish();
      pend.push_back(std::move(pe));
    }
  }

  const bool product = r.has_value("configs") || r.has_value("methods") || r.has_value("seeds");
  if (product) {
    if (!r.has_value("configs")) r.fail_missing("configs", "config paths or globs to combine with \"methods\"");
    if (!r.has_value("methods")) r.fail_missing("methods", "methods to combine with \"configs\"");
    auto strings = [&](const std::string& key) {
      const nlohmann::json& v = r.raw(key);
      std::vector<std::pair<std::string, std::string>> out;  // value, path
      if (v.is_string()) {
        out.push_back({v.get<std::string>(), "/" + key});
      } else if (v.is_array() && !v.empty()) {
        for (std::size_t i = 0; i < v.size(); ++i) {
          const std::string p = "/" + key + "/" + std::to_string(i);
          if (!v[i].is_string())
            throw ConfigError(file + ": " + p + ": is " + json_type_name(v[i]) + " (expected a string)");
          out.push_back({v[i].get<std::string>(), p});
        }
      } else {
        r.fail(key, (v.is_array() ? std::string("is an empty array") : "is " + json_type_name(v)) +
                        " (expected a string or a non-empty array of strings)");
      }
      return out;
    };
    std::vector<std::pair<std::string, std::string>> configs;  // path, where
    for (const auto& [entry, p] : strings("configs"))
      for (const auto& f : config_paths(entry, base, file + ": " + p)) configs.push_back({f, file + ": " + p});
    std::vector<std::string> methods;
    for (const auto& [m, p] : strings("methods")) {
      if (!is_method(m)) throw ConfigError(file + ": " + p + ": " + bad_method_what(m));
      methods.push_back(m);
    }
    std::vector<std::uint64_t> seeds;
    const nlohmann::json& sv = r.raw("seeds");
    if (sv.is_null()) {
      seeds.push_back(0);
    } else {
      const nlohmann::json arr = sv.is_array() ? sv : nlohmann::json::array({sv});
      if (arr.empty()) r.fail("seeds", "is an empty array (expected non-negative integers)");
      for (std::size_t i = 0; i < arr.size(); ++i) {
        const auto& e = arr[i];
        const std::string p = sv.is_array() ? "/seeds/" + std::to_string(i) : "/seeds";
        if (e.is_number_unsigned()) seeds.push_back(e.get<std::uint64_t>());
        else if (e.is_number_integer() && e.get<std::int64_t>() >= 0) seeds.push_back(static_cast<std::uint64_t>(e.get<std::int64_t>()));
        else
          throw ConfigError(file + ": " + p + ": is " + (e.is_number() ? g(e.get<double>(), 12) : json_type_name(e)) +
                            " (expected a non-negative integer)");
      }
    }
    for (const auto& [cfg, where] : configs)
      for (const auto& m : methods)
        for (const auto s : seeds) {
          Pending pe;
          pe.config = cfg;
          pe.method = m;
          pe.seed = s;
          pe.s = top;
          pe.where = where;
          pend.push_back(std::move(pe));
        }
  } else {
    r.accept("configs");
    r.accept("methods");
    r.accept("seeds");
  }
  r.finish();
  if (pend.empty()) r.fail_here("has no jobs (expected \"jobs\": [...] or \"configs\" with \"methods\")");

  // Names: explicit ones as given, the others <config-stem>.<method>.s<seed>, made unique in order.
  for (auto& pe : pend) {
    if (!pe.name.empty()) continue;
    const std::string stem = auto_name(pe.config, pe.method, pe.seed);
    std::string n = stem;
    for (int k = 2; taken.count(n); ++k) n = stem + "." + std::to_string(k);
    pe.name = n;
    taken.insert(n);
  }
  ConfigCache cache;
  for (const auto& pe : pend)
    b.jobs.push_back(make_job_impl(pe.config, pe.s.overrides, pe.method, pe.seed, pe.s.starts, pe.s.stop, pe.name,
                                   pe.where, &cache));
  return b;
}

std::string stale_reason(const BatchJob& job, const nlohmann::json& result) {
  try {
    if (!result.is_object()) return "not a tuned result";
    if (!result.contains("complete") || !result["complete"].is_boolean() || !result["complete"].get<bool>())
      return "incomplete";
    if (!result.contains("config_hash") || result["config_hash"] != job.config_hash) return "config changed";
    if (!result.contains("method") || result["method"] != job.method) return "method changed";
    if (!result.contains("seed") || result["seed"] != job.seed) return "seed changed";
    if (!result.contains("starts") || result["starts"] != job.starts) return "starts changed";
    if (!result.contains("stop_criteria") || result["stop_criteria"] != stop_json(job.stop))
      return "stop criteria changed";
    return "";
  } catch (const std::exception&) {
    return "not a tuned result";
  }
}

Schedule plan_schedule(std::size_t pending_jobs, int cores) {
  Schedule s;
  cores = std::max(1, cores);
  const int j = static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(pending_jobs, 1), INT_MAX));
  s.concurrency = std::min(j, cores);
  s.threads_per_job = std::max(1, cores / s.concurrency);
  return s;
}

const char* name_of(JobStatus s) {
  switch (s) {
    case JobStatus::pending: return "pending";
    case JobStatus::skipped: return "skipped";
    case JobStatus::done: return "done";
    case JobStatus::interrupted: return "interrupted";
    case JobStatus::failed: return "failed";
  }
  return "?";
}

std::size_t BatchReport::count(JobStatus s) const {
  return static_cast<std::size_t>(std::count_if(jobs.begin(), jobs.end(), [&](const JobOutcome& o) { return o.status == s; }));
}

std::vector<std::size_t> scan_outputs(const Batch& b, bool force, BatchReport& rep,
                                      const std::function<void(const std::string&)>& log) {
  rep.jobs.resize(b.jobs.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    out.file = (fs::path(b.out_dir) / (job.name + ".json")).string();
    std::error_code ec;
    if (!force && fs::exists(out.file, ec)) {
      std::string reason;
      nlohmann::json doc;
      try {
        doc = load_result(out.file);
        reason = stale_reason(job, doc);
      } catch (const std::exception&) {
        reason = "not a tuned result";
      }
      if (reason.empty()) {
        out.status = JobStatus::skipped;
        out.result = std::move(doc);
        if (log) log("skip " + job.name + ": up to date (" + out.file + ")");
        continue;
      }
      if (log) log("redo " + job.name + ": " + reason);
    }
    todo.push_back(i);
  }
  return todo;
}

nlohmann::json tune_job(const BatchJob& job, int threads, const std::function<bool(int, double)>& progress) {
  TuneOptions to;
  to.method = job.method;
  to.seed = job.seed;
  to.threads = threads;
  to.starts = job.starts;
  to.stop = job.stop;
  to.progress = progress;
  return tune(job.config, to);
}

std::string record_result(const BatchJob& job, nlohmann::json doc, JobOutcome& out) {
  write_file_atomic(out.file, doc.dump(2) + "\n");
  const bool complete = doc["complete"].get<bool>();
  out.status = complete ? JobStatus::done : JobStatus::interrupted;
  const double ms = doc["start"]["metrics"]["mse"].get<double>(), mt = doc["tuned"]["metrics"]["mse"].get<double>();
  std::string line = std::string(complete ? "done " : "INTERRUPTED ") + job.name + ": MSE " + g(ms) + " -> " + g(mt) +
                     ", " + std::to_string(doc["evaluations"].get<long>()) + " evaluations, " +
                     g(doc["wall_time_s"].get<double>(), 3) + " s -> " + out.file +
                     (complete ? "" : " (\"complete\": false)");
  out.result = std::move(doc);
  return line;
}

std::string record_failure(const BatchJob& job, const std::string& error, std::exception_ptr e, JobOutcome& out) {
  out.status = JobStatus::failed;
  out.error = error;
  out.error_ptr = e ? e : std::make_exception_ptr(std::runtime_error(error));
  return "FAILED " + job.name + ": " + error;
}

void write_summary(const Batch& b, BatchReport& rep, const std::string& stem) {
  rep.summary_json = (fs::path(b.out_dir) / (stem + ".json")).string();
  rep.summary_md = (fs::path(b.out_dir) / (stem + ".md")).string();
  write_file_atomic(rep.summary_json, summary_json(b, rep).dump(2) + "\n");
  write_file_atomic(rep.summary_md, summary_markdown(b, rep));
}

BatchReport run_batch(const Batch& b, const BatchOptions& o) {
  probe_dir_writable(b.out_dir);
  BatchReport rep;

  std::mutex cb_mu;  // serializes the caller's callbacks
  std::atomic<bool> stopped{false};
  auto log = [&](const std::string& line) {
    if (!o.log) return;
    std::lock_guard<std::mutex> lk(cb_mu);
    try {
      o.log(line);
    } catch (...) {
    }
  };
  auto notify = [&](const BatchProgress& p) -> bool {
    if (stopped.load()) return false;
    if (!o.progress) return true;
    std::lock_guard<std::mutex> lk(cb_mu);
    bool go = false;
    try {
      go = o.progress(p);
    } catch (...) {
    }
    if (!go) stopped.store(true);
    return go;
  };

  // Resume: an output that is complete and matches its job is kept.
  const std::vector<std::size_t> todo = scan_outputs(b, o.force, rep, log);

  // At most one non-re-entrant NLopt job runs at a time: count it once when sizing the team.
  std::size_t runnable = 0;
  bool any_exclusive = false;
  for (std::size_t i : todo) {
    if (reentrant(b.jobs[i].method)) ++runnable;
    else any_exclusive = true;
  }
  runnable += any_exclusive ? 1 : 0;
  const int cores = o.threads > 0 ? o.threads : default_threads();
  rep.schedule = plan_schedule(runnable, cores);
  const Schedule sched = rep.schedule;

  auto run_job = [&](std::size_t i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    try {
      nlohmann::json doc =
          tune_job(job, sched.threads_per_job, [&, i](int evals, double best) { return notify({i, evals, best}); });
      log(record_result(job, std::move(doc), out));
    } catch (const std::exception& e) {
      log(record_failure(job, e.what(), std::current_exception(), out));
    } catch (...) {
      log(record_failure(job, "unknown error", std::current_exception(), out));
    }
    BatchProgress fin{i, out.result.is_object() ? out.result.value("evaluations", 0) : 0, NAN, true};
    if (o.progress) {
      std::lock_guard<std::mutex> lk(cb_mu);
      try {
        o.progress(fin);
      } catch (...) {
      }
    }
  };

  // The queue: file order; a worker takes the first job it may run (a non-re-entrant one only
  // while no other non-re-entrant job runs), or waits for one to finish.
  std::mutex q_mu;
  std::condition_variable q_cv;
  std::vector<char> taken(todo.size(), 0);
  bool exclusive_running = false;
  auto worker = [&] {
    for (;;) {
      std::size_t pick = todo.size();
      bool exclusive = false;
      {
        std::unique_lock<std::mutex> lk(q_mu);
        for (;;) {
          if (stopped.load()) return;
          bool left = false;
          for (std::size_t k = 0; k < todo.size(); ++k) {
            if (taken[k]) continue;
            left = true;
            if (reentrant(b.jobs[todo[k]].method) || !exclusive_running) {
              pick = k;
              break;
            }
          }
          if (pick < todo.size()) break;
          if (!left) return;
          q_cv.wait(lk);
        }
        taken[pick] = 1;
        exclusive = !reentrant(b.jobs[todo[pick]].method);
        if (exclusive) exclusive_running = true;
      }
      const std::size_t i = todo[pick];
      if (notify({i, 0, NAN, false})) run_job(i);
      {
        std::lock_guard<std::mutex> lk(q_mu);
        if (exclusive) exclusive_running = false;
      }
      q_cv.notify_all();
    }
  };
  if (sched.concurrency <= 1 || todo.size() <= 1) {
    worker();
  } else {
    // A job's own parallel regions are nested in the team: allow them when it has threads to use.
    const int saved_levels = omp_get_max_active_levels();
    if (sched.threads_per_job > 1 && saved_levels < 2) omp_set_max_active_levels(2);
#pragma omp parallel num_threads(sched.concurrency)
    worker();
    omp_set_max_active_levels(saved_levels);
  }
  rep.stopped = stopped.load();

  write_summary(b, rep, o.summary_stem);
  return rep;
}

void rethrow_first_error(const BatchReport& r) {
  for (const auto& j : r.jobs)
    if (j.error_ptr) std::rethrow_exception(j.error_ptr);
}

nlohmann::json summary_json(const Batch& b, const BatchReport& r) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    const JobOutcome& out = i < r.jobs.size() ? r.jobs[i] : JobOutcome{};
    const nlohmann::json& res = out.result;
    nlohmann::json e;
    e["job"] = job.name;
    e["config"] = job.config_file;
    e["method"] = job.method;
    e["seed"] = job.seed;
    e["starts"] = job.starts;
    e["status"] = name_of(out.status);
    const nlohmann::json* complete = at(res, "/complete");
    e["complete"] = complete && complete->is_boolean() && complete->get<bool>();
    e["objective"] = number_at(res, "/tuned/objective");
    e["mse"] = number_at(res, "/tuned/metrics/mse");
    e["chattering"] = number_at(res, "/tuned/metrics/chattering");
    e["validation_objective"] = number_at(res, "/validation/tuned/objective");
    e["validation_mse"] = number_at(res, "/validation/tuned/metrics/mse");
    e["evaluations"] = number_at(res, "/evaluations");
    e["wall_time_s"] = number_at(res, "/wall_time_s");
    e["file"] = res.is_object() ? nlohmann::json(relative_to(out.file, b.out_dir)) : nlohmann::json(nullptr);
    if (out.status == JobStatus::failed) e["error"] = out.error;
    list.push_back(e);
  }
  return list;
}

std::string summary_markdown(const Batch& b, const BatchReport& r) {
  std::string s = "# Batch " + (b.file.empty() ? b.out_dir : b.file) + "\n\n";
  s += std::to_string(b.jobs.size()) + " jobs: " + std::to_string(r.count(JobStatus::done)) + " done, " +
       std::to_string(r.count(JobStatus::skipped)) + " skipped (up to date), " +
       std::to_string(r.count(JobStatus::interrupted)) + " interrupted, " + std::to_string(r.count(JobStatus::pending)) +
       " not run, " + std::to_string(r.count(JobStatus::failed)) + " failed.\n\n";
  s += "| job | config | method | seed | starts | status | MSE train (m²) | MSE validation (m²) | objective | "
       "evaluations | wall time (s) | file |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const nlohmann::json list = summary_json(b, r);
  std::vector<ResultRow> rows;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& e = list[i];
    std::string status = e["status"].get<std::string>();
    if (e.contains("error")) status += ": " + e["error"].get<std::string>();
    s += "| " + md_escape(e["job"].get<std::string>()) + " | " + md_escape(e["config"].get<std::string>()) + " | " +
         e["method"].get<std::string>() + " | " + e["seed"].dump() + " | " + e["starts"].dump() + " | " +
         md_escape(status) + " | " + cell(e["mse"]) + " | " + cell(e["validation_mse"]) + " | " + cell(e["objective"]) +
         " | " + cell(e["evaluations"]) + " | " + cell(e["wall_time_s"], 3) + " | " + cell(e["file"]) + " |\n";
    if (i < r.jobs.size() && r.jobs[i].result.is_object()) rows.push_back({b.jobs[i].name, r.jobs[i].result});
  }
  if (!rows.empty()) s += "\n## Results\n\n" + results_table(rows);
  return s;
}

// --- Sharding and merging ---

Shard parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return ConfigError("--shard: is \"" + text + "\"" + why + " (expected K/N with 0 <= K < N, e.g. 0/4)");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad("");
  const auto number = [&](const std::string& part) -> long long {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) throw bad("");
    return std::stoll(part);
  };
  const long long k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (n < 1) throw bad(", N < 1");
  if (k >= n) throw bad(", K >= N");
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

std::string shard_name(Shard s) { return std::to_string(s.index) + "-of-" + std::to_string(s.count); }

std::uint64_t job_hash(const BatchJob& job) {
  return fnv1a64(job.name);
}

bool in_shard(const BatchJob& job, Shard s) { return job_hash(job) % static_cast<std::uint64_t>(s.count) == static_cast<std::uint64_t>(s.index); }

Batch shard_of(const Batch& b, Shard s) {
  Batch out;
  out.file = b.file;
  out.out_dir = b.out_dir;
  for (const auto& j : b.jobs)
    if (in_shard(j, s)) out.jobs.push_back(j);
  return out;
}

BatchReport merge_batch(const Batch& b) {
  probe_dir_writable(b.out_dir);
  BatchReport rep;
  rep.jobs.resize(b.jobs.size());
  // Errors that earlier runs recorded in their summaries (a failed job writes no output): the
  // shards' and a previous summary.json (a plain or MPI run), read before it is rewritten. An
  // entry counts only for the same job: name, config file, method, seed and starts.
  std::map<std::string, nlohmann::json> recorded_errors;
  std::error_code ec;
  if (fs::is_directory(b.out_dir, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(b.out_dir, ec)) {
      const std::string n = e.path().filename().string();
      if ((n == "summary.json" || n.rfind("summary.shard-", 0) == 0) && e.path().extension() == ".json")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        const nlohmann::json list = read_json_file(f.string());
        for (const auto& e : list)
          if (e.is_object() && e.value("status", "") == "failed" && e.contains("error") && e["error"].is_string())
            recorded_errors[e.value("job", "")] = e;
      } catch (const std::exception&) {
        // a damaged summary only loses its error messages
      }
    }
  }
  auto recorded_error = [&](const BatchJob& job) -> std::string {
    const auto it = recorded_errors.find(job.name);
    if (it == recorded_errors.end()) return "";
    const nlohmann::json& e = it->second;
    if (e.value("config", "") != job.config_file || e.value("method", "") != job.method || !e.contains("seed") ||
        e["seed"] != job.seed || !e.contains("starts") || e["starts"] != job.starts)
      return "";
    return e["error"].get<std::string>();
  };
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    out.file = (fs::path(b.out_dir) / (job.name + ".json")).string();
    if (fs::exists(out.file, ec)) {
      try {
        nlohmann::json doc = load_result(out.file);
        const std::string reason = stale_reason(job, doc);
        if (reason.empty()) {
          out.status = JobStatus::done;  // as the single-process batch that ran it reports it
          out.result = std::move(doc);
          continue;
        }
        if (reason == "incomplete") {
          out.status = JobStatus::interrupted;
          out.result = std::move(doc);
          continue;
        }
        out.error = "stale output (" + reason + ")";
      } catch (const std::exception&) {
        out.error = "not a tuned result";
      }
    }
    if (const std::string err = recorded_error(job); !err.empty()) {
      out.status = JobStatus::failed;
      out.error = err;
    } else if (out.error.empty()) {
      out.error = "no output";  // pending: why (summary_json shows errors of failed jobs only)
    }
  }
  write_summary(b, rep, "summary");
  return rep;
}

std::vector<std::size_t> unfinished_jobs(const BatchReport& r) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < r.jobs.size(); ++i)
    if (r.jobs[i].status != JobStatus::done && r.jobs[i].status != JobStatus::skipped) v.push_back(i);
  return v;
}

// --- Pareto ---

std::vector<double> pareto_weights(int k, double w_max) {
  std::vector<double> w{0.0};
  if (k < 2) return w;
  if (k == 2) {
    w.push_back(w_max);
    return w;
  }
  for (int i = 0; i < k - 1; ++i) w.push_back(w_max / 1000.0 * std::pow(1000.0, static_cast<double>(i) / (k - 2)));
  w.back() = w_max;
  return w;
}

namespace {

Metrics start_metrics(const Config& c, int threads) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: missing (expected a fuzzy section to start the tuning from)");
  const Evaluator ev(Parameterization::none(), training_scenarios(c), objective_spec(c), threads);
  const std::vector<Metrics> ms = ev.evaluate_spec(&*c.fuzzy);
  return mean_metrics(ms.data(), ms.size());
}

double w_max_of(const Config& c, const Metrics& m) {
  if (!(m.chattering > 0) || !std::isfinite(m.chattering) || !std::isfinite(m.mse))
    throw ConfigError(c.file + ": /fuzzy: the start point's chattering is " + g(m.chattering) +
                      " V/s, so no default weight follows from it (expected --w-max W)");
  return 10.0 * m.mse / m.chattering;
}

}  // namespace

double default_w_max(const Config& c, int threads) { return w_max_of(c, start_metrics(c, threads)); }

ParetoPlan plan_pareto(const std::string& config_file, const ParetoOptions& o) {
  if (!is_method(o.method)) throw ConfigError("--method: " + bad_method_what(o.method));
  if (o.weights < 2) throw ConfigError("--weights: is " + std::to_string(o.weights) + " (expected an integer >= 2)");
  if (!(o.w_max >= 0) || !std::isfinite(o.w_max))
    throw ConfigError("--w-max: is " + g(o.w_max) + " (expected a finite number > 0, or 0 for the default)");
  ParetoPlan p;
  p.config_file = config_file;
  p.options = o;
  const Config base = load_config(config_file);
  const Metrics m = start_metrics(base, o.threads);
  p.start_mse = m.mse;
  p.start_chattering = m.chattering;
  p.w_max_derived = !(o.w_max > 0);
  p.w_max = p.w_max_derived ? w_max_of(base, m) : o.w_max;
  p.weights = pareto_weights(o.weights, p.w_max);
  const std::string stem = fs::path(config_file).stem().string();
  p.batch.out_dir = o.out_dir.empty() ? (fs::path("results") / "pareto" / (stem + "." + o.method)).string() : o.out_dir;
  StopCriteria stop;
  stop.max_evals = o.max_evals;
  stop.xtol_rel = o.xtol_rel;
  stop.ftol_rel = o.ftol_rel;
  for (std::size_t i = 0; i < p.weights.size(); ++i) {
    const nlohmann::json ov = {{"tuning", {{"w_chattering", p.weights[i]}}}};
    p.batch.jobs.push_back(make_job(config_file, ov, o.method, o.seed, o.starts, stop,
                                    stem + "." + o.method + ".w" + std::to_string(i), ""));
  }
  return p;
}

std::vector<bool> non_dominated(const std::vector<std::pair<double, double>>& pts) {
  auto finite = [](const std::pair<double, double>& q) { return std::isfinite(q.first) && std::isfinite(q.second); };
  std::vector<bool> front(pts.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!finite(pts[i])) continue;
    bool dominated = false;
    for (std::size_t k = 0; k < pts.size() && !dominated; ++k) {
      if (k == i || !finite(pts[k])) continue;
      dominated = pts[k].first <= pts[i].first && pts[k].second <= pts[i].second &&
                  (pts[k].first < pts[i].first || pts[k].second < pts[i].second);
    }
    front[i] = !dominated;
  }
  return front;
}

nlohmann::json pareto_json(const ParetoPlan& p, const BatchReport& r) {
  const Batch& b = p.batch;
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const nlohmann::json& res = i < r.jobs.size() ? r.jobs[i].result : nlohmann::json();
    const auto mse = number_at(res, "/tuned/metrics/mse"), ch = number_at(res, "/tuned/metrics/chattering");
    pts.push_back({mse.is_number() ? mse.get<double>() : NAN, ch.is_number() ? ch.get<double>() : NAN});
  }
  const std::vector<bool> front = non_dominated(pts);
  nlohmann::json points = nlohmann::json::array();
  bool all_complete = true;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const nlohmann::json& res = i < r.jobs.size() ? r.jobs[i].result : nlohmann::json();
    const nlohmann::json* c = at(res, "/complete");
    const bool complete = c && c->is_boolean() && c->get<bool>();
    all_complete &= complete;
    points.push_back({{"job", b.jobs[i].name},
                      {"w", p.weights[i]},
                      {"mse", number_at(res, "/tuned/metrics/mse")},
                      {"chattering", number_at(res, "/tuned/metrics/chattering")},
                      {"effort", number_at(res, "/tuned/metrics/effort")},
                      {"objective", number_at(res, "/tuned/objective")},
                      {"complete", complete},
                      {"file", res.is_object() ? nlohmann::json(relative_to(r.jobs[i].file, b.out_dir))
                                               : nlohmann::json(nullptr)},
                      {"on_front", static_cast<bool>(front[i])}});
  }
  const ParetoOptions& o = p.options;
  return {{"config", p.config_file},
          {"method", o.method},
          {"seed", o.seed},
          {"starts", o.starts},
          {"max_evals", o.max_evals},
          {"w_max", p.w_max},
          {"w_max_source", p.w_max_derived ? "10 * MSE / chattering of the start point" : "--w-max"},
          {"start", {{"mse", p.start_mse}, {"chattering", p.start_chattering}}},
          {"complete", all_complete},
          {"points", points}};
}

std::string pareto_markdown(const nlohmann::json& pj) {
  std::string s = "# Pareto front: " + pj.value("config", std::string("?")) + ", " + pj.value("method", std::string("?")) +
                  "\n\nMSE against chattering for " + std::to_string(pj["points"].size()) +
                  " weights w of the chattering term (w_max " + cell(pj["w_max"]) + "; start point: MSE " +
                  cell(pj["start"]["mse"]) + " m², chattering " + cell(pj["start"]["chattering"]) +
                  " V/s). On the front: not dominated in (MSE, chattering).\n\n";
  s += "| w (m² per V/s) | MSE (m²) | chattering (V/s) | effort (V²) | objective | on front | complete | file |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const auto& pt : pj["points"]) {
    s += "| " + cell(pt["w"], 4) + " | " + cell(pt["mse"]) + " | " + cell(pt["chattering"]) + " | " +
         cell(pt["effort"]) + " | " + cell(pt["objective"]) + " | " + (pt["on_front"].get<bool>() ? "yes" : "") + " | " +
         (pt["complete"].get<bool>() ? "yes" : "no") + " | " + cell(pt["file"]) + " |\n";
  }
  return s;
}

std::pair<std::string, std::string> write_pareto(const ParetoPlan& p, const BatchReport& r) {
  const nlohmann::json pj = pareto_json(p, r);
  const std::string fj = (fs::path(p.batch.out_dir) / "pareto.json").string();
  const std::string fm = (fs::path(p.batch.out_dir) / "pareto.md").string();
  write_file_atomic(fj, pj.dump(2) + "\n");
  write_file_atomic(fm, pareto_markdown(pj));
  return {fj, fm};
}

}  // namespace ehs
