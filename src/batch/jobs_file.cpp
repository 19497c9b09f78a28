#include "ehs/batch/jobs_file.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>
#include <map>
#include <set>

#include "batch_text.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/core/hash.hpp"

namespace ehs {

namespace fs = std::filesystem;
using namespace batch_text;

namespace {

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
    if (!is_method(method)) throw ConfigError(unknown_method_message(method));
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

}  // namespace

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
      if (!is_method(pe.method)) jr.fail("method", unknown_method_message(pe.method, ""));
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
      if (!is_method(m)) throw ConfigError(unknown_method_message(m, file + ": " + p));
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


}  // namespace ehs
