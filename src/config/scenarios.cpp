#include "ehs/config/scenarios.hpp"

#include "ehs/io/input_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ehs/config/enum_names.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/plant/plant.hpp"
#include "scenario_fields.hpp"

namespace ehs {

std::vector<std::vector<double>> latin_hypercube(std::size_t n, std::size_t dims, std::uint64_t seed) {
  std::vector<std::vector<double>> pts(n, std::vector<double>(dims));
  std::uint64_t state = splitmix64(seed ^ 0x5CE7A1105ULL);
  auto next_u01 = [&] {
    state = splitmix64(state);
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (std::size_t d = 0; d < dims; ++d) {
    std::vector<std::size_t> perm(n);
    for (std::size_t i = 0; i < n; ++i) perm[i] = i;
    for (std::size_t i = n; i > 1; --i) {  // Fisher-Yates with our own generator (portable)
      const auto j = static_cast<std::size_t>(next_u01() * static_cast<double>(i));
      std::swap(perm[i - 1], perm[std::min(j, i - 1)]);
    }
    for (std::size_t i = 0; i < n; ++i) pts[i][d] = (static_cast<double>(perm[i]) + next_u01()) / static_cast<double>(n);
  }
  return pts;
}

nlohmann::json apply_overrides(const nlohmann::json& base, const nlohmann::json& overrides) {
  nlohmann::json out = base;
  out.merge_patch(overrides);
  return out;
}

namespace {

[[noreturn]] void fail_where(const std::string& where, const std::string& what) { throw ConfigError(where + ": " + what); }

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw ConfigError(file + ": " + path + ": " + what);
}

std::vector<std::string> keys_of(const nlohmann::json& o) {
  std::vector<std::string> k;
  for (auto it = o.begin(); it != o.end(); ++it) k.push_back(it.key());
  return k;
}

/// Every key of `ov` must exist in `base` with a compatible type.
void check_override(const nlohmann::json& ov, const nlohmann::json& base, const std::string& file,
                    const std::string& path) {
  if (!ov.is_object()) fail(file, path, "is " + json_type_name(ov) + " (expected an object of config overrides)");
  for (auto it = ov.begin(); it != ov.end(); ++it) {
    const std::string p = path + "/" + pointer_escape(it.key());
    if (!base.is_object() || !base.contains(it.key())) {
      const std::string near = base.is_object() ? closest_name(it.key(), keys_of(base)) : "";
      fail(file, p, "names no config key" + did_you_mean(near) +
                        " (expected a key of the resolved config)");
    }
    const auto& b = base[it.key()];
    if (b.is_object() && !b.empty()) {
      check_override(it.value(), b, file, p);
    } else if (b.is_number() != it.value().is_number() && !b.is_null()) {
      fail(file, p, "is " + json_type_name(it.value()) + " (expected " + json_type_name(b) + ")");
    }
  }
}

/// Resolves a dotted key ("plant.kv") or JSON pointer ("/plant/kv") to a pointer.
nlohmann::json::json_pointer key_pointer(const std::string& key) {
  if (!key.empty() && key[0] == '/') return nlohmann::json::json_pointer(key);
  std::string p;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) p += "/" + pointer_escape(part);
  return nlohmann::json::json_pointer(p);
}

/// The key as written with its first unknown part replaced by the closest existing one ("" if none).
std::string near_key(const std::string& key, const nlohmann::json::json_pointer& ptr, const nlohmann::json& base) {
  std::vector<std::string> parts;
  for (auto p = ptr; !p.empty(); p = p.parent_pointer()) parts.insert(parts.begin(), p.back());
  const nlohmann::json* cur = &base;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (cur->is_object() && cur->contains(parts[i])) {
      cur = &(*cur)[parts[i]];
      continue;
    }
    if (!cur->is_object()) return "";
    const std::string near = closest_name(parts[i], keys_of(*cur));
    if (near.empty()) return "";
    parts[i] = near;
    const bool pointer_form = !key.empty() && key[0] == '/';
    std::string out;
    for (std::size_t k = 0; k < parts.size(); ++k)
      out += pointer_form ? "/" + pointer_escape(parts[k]) : (k ? "." : "") + parts[k];
    return out;
  }
  return "";
}

std::vector<Scenario> parse_group(const nlohmann::json& g, const nlohmann::json& base, const std::string& file,
                                  const std::string& path, const std::string& prefix) {
  std::vector<Scenario> out;
  const nlohmann::json* list = nullptr;
  const nlohmann::json* sample = nullptr;
  std::string list_path = path;
  if (g.is_array()) {
    list = &g;
  } else if (g.is_object()) {
    for (auto it = g.begin(); it != g.end(); ++it)
      if (it.key() != "list" && it.key() != "sample" && (it.key().empty() || it.key()[0] != '_')) {
        const std::string near = closest_name(it.key(), {"list", "sample"});
        fail(file, path + "/" + pointer_escape(it.key()),
             "unknown key" + did_you_mean(near) +
                 " (expected \"list\" or \"sample\")");
      }
    if (g.contains("list")) {
      list = &g["list"];
      list_path = path + "/list";
      if (!list->is_array()) fail(file, list_path, "is " + json_type_name(*list) + " (expected an array of scenarios)");
    }
    if (g.contains("sample")) sample = &g["sample"];
  } else if (!g.is_null()) {
    fail(file, path, "is " + json_type_name(g) + " (expected an array of scenarios or {\"list\", \"sample\"})");
  }
  if (list) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string p = list_path + "/" + std::to_string(i);
      nlohmann::json ov = (*list)[i];
      if (!ov.is_object()) fail(file, p, "is " + json_type_name(ov) + " (expected an object of config overrides)");
      std::string name = prefix + "-" + std::to_string(out.size());
      if (ov.contains("name")) {
        if (!ov["name"].is_string()) fail(file, p + "/name", "is " + json_type_name(ov["name"]) + " (expected a string)");
        name = ov["name"].get<std::string>();
        ov.erase("name");
      }
      for (const char* forbidden : {"controller", "fuzzy", "reference", "tuning", "scenarios"})
        if (ov.contains(forbidden))
          fail(file, p + "/" + forbidden, "cannot vary per scenario (expected plant, trajectory or simulation values)");
      check_override(ov, base, file, p);
      out.push_back({name, ov});
    }
  }
  if (sample) {
    const std::string sp = list_path == path ? path + "/sample" : path + "/sample";
    JsonReader r(*sample, file, sp);
    const double count = r.number_required("count", fields::scenarios::kCount);
    if (count != std::floor(count)) r.fail("count", "is not a whole number (expected a count of scenarios)");
    const std::uint64_t seed = read_unsigned(r, fields::scenarios::seed);
    const auto& ranges = r.raw("ranges");
    if (!ranges.is_object() || ranges.empty())
      r.fail("ranges", "is " + (ranges.is_object() ? std::string("an empty object") : json_type_name(ranges)) + " (expected an object {\"plant.kv\": [lo, hi] or \"±P%\", ...})");
    std::vector<SampleRange> rs;
    for (auto it = ranges.begin(); it != ranges.end(); ++it)
      rs.push_back(parse_sample_range(it.key(), it.value(), base, file + ": " + sp + "/ranges/" + pointer_escape(it.key())));
    r.finish();
    const auto pts = latin_hypercube(static_cast<std::size_t>(count), rs.size(), seed);
    for (std::size_t i = 0; i < pts.size(); ++i) out.push_back({prefix + "-lhs" + std::to_string(i), sample_overrides(rs, pts[i])});
  }
  return out;
}

}  // namespace

nlohmann::json SampleRange::value_at(double u) const {
  const double v = lo + u * (hi - lo);
  if (integer) return static_cast<std::uint64_t>(std::floor(std::max(0.0, v)));
  return v;
}

SampleRange parse_sample_range(const std::string& key, const nlohmann::json& val, const nlohmann::json& base,
                               const std::string& where) {
  const auto fail_at = [&where](const std::string& what) { fail_where(where, what); };
  SampleRange rg;
  rg.key = key;
  rg.written = val;
  try {
    rg.pointer = key_pointer(key);
  } catch (const std::exception&) {
    fail_at("is not a config key (expected \"section.key\")");
  }
  const std::string ps = rg.pointer.to_string();
  const std::string top = rg.pointer.empty() ? "" : ps.substr(1, ps.find('/', 1) - 1);
  if (top != "plant" && top != "trajectory" && top != "simulation") {
    const std::string near = near_key(key, rg.pointer, nlohmann::json{{"plant", 0}, {"trajectory", 0}, {"simulation", 0}});
    fail_at("cannot vary per scenario" + did_you_mean(near) +
            " (expected a plant, trajectory or simulation key)");
  }
  if (!base.contains(rg.pointer) || !base[rg.pointer].is_number()) {
    const std::string near = base.contains(rg.pointer) ? "" : near_key(key, rg.pointer, base);
    fail_at("names no numeric config key" + did_you_mean(near) +
            " (expected e.g. \"plant.kv\")");
  }
  const auto& b = base[rg.pointer];
  rg.nominal = b.get<double>();
  rg.integer = b.is_number_integer() || b.is_number_unsigned();
  const std::string bad = "is " + (val.is_string() ? "\"" + clip(val.get<std::string>()) + "\"" : json_type_name(val)) +
                          " (expected [lo, hi] or \"±P%\")";
  if (val.is_array() && val.size() == 2 && val[0].is_number() && val[1].is_number()) {
    rg.lo = val[0].get<double>();
    rg.hi = val[1].get<double>();
  } else if (val.is_string()) {
    std::string s = val.get<std::string>();
    const std::string pm = "\u00b1";
    if (s.rfind(pm, 0) == 0) s = s.substr(pm.size());
    else if (s.rfind("+-", 0) == 0) s = s.substr(2);
    else fail_at(bad);
    if (s.empty() || s.back() != '%' || s.find_first_not_of("0123456789.eE+-%") != std::string::npos) fail_at(bad);  // decimal only
    char* end = nullptr;
    const double pct = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() - 1 || !(pct >= 0) || !std::isfinite(pct)) fail_at(bad);
    rg.lo = rg.nominal * (1 - pct / 100);
    rg.hi = rg.nominal * (1 + pct / 100);
    if (rg.lo > rg.hi) std::swap(rg.lo, rg.hi);
  } else {
    fail_at(bad);
  }
  if (!std::isfinite(rg.lo) || !std::isfinite(rg.hi) || rg.lo > rg.hi) {
    std::ostringstream os;
    os << "has lo = " << rg.lo << " > hi = " << rg.hi << " (expected lo <= hi)";
    fail_at(os.str());
  }
  // An integer key (the random seed) is drawn as floor(max(0, v)) in 64 bits.
  if (rg.integer && !(rg.hi < 18446744073709551616.0)) {
    std::ostringstream os;
    os.precision(12);
    os << "has hi = " << rg.hi << " (expected an integer range below 2^64)";
    fail_at(os.str());
  }
  return rg;
}

nlohmann::json sample_overrides(const std::vector<SampleRange>& ranges, std::span<const double> u) {
  nlohmann::json ov = nlohmann::json::object();
  for (std::size_t d = 0; d < ranges.size(); ++d) ov[ranges[d].pointer] = ranges[d].value_at(u[d]);
  return ov;
}

ScenarioSet parse_scenarios(const nlohmann::json& section, const nlohmann::json& base, const std::string& file,
                            const std::string& path) {
  ScenarioSet s;
  if (section.is_null()) return s;
  JsonReader r(section, file, path);
  s.train = parse_group(r.raw("train"), base, file, path + "/train", "train");
  s.validation = parse_group(r.raw("validation"), base, file, path + "/validation", "validation");
  s.include_nominal = r.boolean("include_nominal", true);
  s.aggregate = read_enum(r, "aggregate", Aggregate::mean, kAggregateNames);
  s.cvar_alpha = read_number(r, fields::scenarios::cvar_alpha);
  r.finish();
  return s;
}

}  // namespace ehs
