#pragma once
/// \file
/// Scenarios: named variations of a config (any plant, trajectory or simulation value), listed
/// or drawn by a seeded Latin hypercube, split into a training and a validation set.
///
///     "scenarios": {
///       "train":      {"list": [{"name": "low Ps", "plant": {"Ps": 6.2e6}}, ...],
///                      "sample": {"count": 8, "seed": 1,
///                                 "ranges": {"plant.kv": "±5%", "plant.supply_fluctuation.phase": [0, 6.283]}}},
///       "validation": {... same form ...},
///       "include_nominal": true,          // the config itself is training scenario 0
///       "aggregate": "mean" | "max" | "cvar", "cvar_alpha": 0.25
///     }
/// `train` and `validation` may also be plain arrays (= "list"). A range is [lo, hi] or "±P%"
/// (relative to the config's own value). Overrides are checked key by key against the resolved
/// config, so a misspelt key is an error at its own JSON path.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace ehs {
/// How per-scenario costs become one objective (scenarios.aggregate).
enum class Aggregate { mean, max, cvar };
}  // namespace ehs

namespace ehs {

struct Config;
class JsonReader;

struct Scenario {
  std::string name;
  nlohmann::json overrides;  ///< the override object applied to the resolved config
};

struct ScenarioSet {
  std::vector<Scenario> train, validation;
  bool include_nominal = true;
  Aggregate aggregate = Aggregate::mean;
  double cvar_alpha = 0.25;
  bool empty() const { return train.empty() && validation.empty(); }
};

/// Latin hypercube in [0,1)^dims: for each dimension one seeded permutation of the n strata,
/// a seeded uniform offset inside each stratum. Deterministic for (n, dims, seed).
std::vector<std::vector<double>> latin_hypercube(std::size_t n, std::size_t dims, std::uint64_t seed);

/// One dimension of a sampled set: a numeric plant, trajectory or simulation key and its closed
/// range [lo, hi], written [lo, hi] or "±P%" (lo, hi = v0·(1 ∓ P/100), v0 the config's own value).
/// A point u in [0, 1) maps to v = lo + u·(hi − lo); an integer key (the random supply seed) takes
/// floor(max(0, v)) as a 64-bit unsigned integer.
struct SampleRange {
  std::string key;                       ///< as written: "plant.kv" or "/plant/kv"
  nlohmann::json::json_pointer pointer;  ///< where the key lives in the config
  nlohmann::json written;                ///< the range as written ("±5%" or [lo, hi])
  double nominal = 0;                    ///< the config's own value v0
  double lo = 0, hi = 0;
  bool integer = false;

  /// The value at u, as the override holds it (an unsigned integer for integer keys).
  nlohmann::json value_at(double u) const;
};

/// Parses one range against the resolved base config. Every error is a ConfigError
/// "WHERE: what is wrong (expected ...)", WHERE being e.g. "FILE: /scenarios/train/sample/ranges/plant.kv"
/// or "--range plant.kv=±5%"; a misspelt key gets a "did you mean".
SampleRange parse_sample_range(const std::string& key, const nlohmann::json& range, const nlohmann::json& resolved_base,
                               const std::string& where);

/// The override object of one sample point u (one coordinate per range, in order).
nlohmann::json sample_overrides(const std::vector<SampleRange>& ranges, std::span<const double> u);

/// Parses the "scenarios" section against the already parsed base config (file and path for messages).
ScenarioSet parse_scenarios(const nlohmann::json& section, const nlohmann::json& resolved_base, const std::string& file,
                            const std::string& path);

/// The JSON of the scenario's config: resolved base with the overrides merged in.
nlohmann::json apply_overrides(const nlohmann::json& resolved_base, const nlohmann::json& overrides);

}  // namespace ehs
