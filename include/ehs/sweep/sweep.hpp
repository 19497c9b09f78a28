#pragma once
/// \file
/// Monte-Carlo sweep: one config (or tuned result) simulated on N Latin-hypercube variations of
/// its plant, trajectory or simulation values, and the distribution of the metrics.
///
/// Sample i sets every range key d to v_id = lo_d + u_id·(hi_d − lo_d), u = latin_hypercube(N,
/// D, seed), and runs the config's compensator on that plant. Statistics exclude diverged
/// samples (counted and listed apart). Percentiles are R's type 7 (linear interpolation between
/// closest ranks): for the n sorted values x_0 <= ... <= x_{n-1},
///     h = (n − 1)·p,  Q(p) = x_⌊h⌋ + (h − ⌊h⌋)·(x_{⌊h⌋+1} − x_⌊h⌋),
/// std is the sample standard deviation (n − 1 in the denominator; 0 for n = 1).
///
/// The work splits into plan → evaluate → document so that a distributed driver can hand out
/// sample ranges: plan_sweep validates everything and fixes the sample list; evaluate_sweep runs
/// any [begin, end) of it; every sample's metrics are bit-identical whatever the chunking and
/// the thread count (each sample is an independent closed loop, see eval/evaluator.hpp).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"

namespace ehs {

struct SweepOptions {
  static constexpr std::int64_t kMaxSamples = 1000000;
  std::int64_t samples = 1000;      ///< N, 1..kMaxSamples
  std::uint64_t seed = 0;           ///< Latin-hypercube seed
  /// "KEY=RANGE" as `--range` takes them (KEY "plant.kv" or "/plant/kv", RANGE "±P%", "+-P%" or
  /// [lo, hi]). Empty: the ranges of the config's own scenarios sample section (validation, else train).
  std::vector<std::string> ranges;
};

/// A validated sweep: the config, its ranges and the deterministic sample points.
struct SweepPlan {
  std::string config_file;
  Config config;
  std::string config_hash;          ///< config_hash(config), as in tuned results
  nlohmann::json base;              ///< scenario_base(config): what each sample overrides
  std::vector<SampleRange> ranges;
  std::string ranges_source;        ///< "--range" or "FILE: /scenarios/.../sample/ranges"
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  std::vector<double> points;       ///< samples × ranges.size() unit-cube coordinates, row-major
  ObjectiveSpec objective;          ///< the config's (divergence penalty etc.); not aggregated

  std::span<const double> point(std::size_t i) const { return {points.data() + i * ranges.size(), ranges.size()}; }
  /// Sample i's value of range d, as the override holds it.
  nlohmann::json value(std::size_t i, std::size_t d) const { return ranges[d].value_at(point(i)[d]); }
  /// Sample i's simulation spec (validated by plan_sweep).
  SimSpec spec(std::size_t i) const;
};

/// Loads CONFIG (a config or tuned result), parses the ranges against its resolved values and
/// draws the samples; every sample's config is validated. ConfigError (one line naming the
/// option or FILE: /json/path, and what was expected) on any problem.
SweepPlan plan_sweep(const std::string& config_file, const SweepOptions& options);

/// Called between blocks of samples with the number done so far in [begin, end); false stops.
using SweepProgress = std::function<bool(std::size_t done)>;

/// Metrics of samples [begin, end) into out[0 .. end-begin), with `threads` OpenMP threads
/// (0 = every core), lanes of 8. Returns the number of samples evaluated: end − begin unless
/// `progress` stopped it (then a prefix of out is filled).
std::size_t evaluate_sweep(const SweepPlan& plan, std::size_t begin, std::size_t end, int threads, Metrics* out,
                           const SweepProgress& progress = {});

/// Distribution summary of a set of finite values (all null when n = 0).
struct SampleStats {
  std::size_t n = 0;
  double mean = 0, std = 0, min = 0, p5 = 0, p25 = 0, p50 = 0, p75 = 0, p95 = 0, p99 = 0, max = 0;
};
/// Percentile p in [0, 1] of sorted values, R type 7 (see the file comment). Requires !sorted.empty().
double percentile_sorted(std::span<const double> sorted, double p);
SampleStats describe(std::vector<double> values);
nlohmann::json to_json(const SampleStats& s);

/// One range of the sweep document: the key and the range as written, the config's own value
/// and the interval sampled.
struct SweepRangeInfo {
  std::string key;
  nlohmann::json range;  ///< as written: "±5%" or [lo, hi]
  double nominal = 0, lo = 0, hi = 0;
};

/// A sample's values, one per range in the order of SweepResult::ranges, as the override held
/// them: a number (an unsigned integer for integer keys, so kept as the JSON number it was).
using SweepValues = std::vector<nlohmann::json>;

struct SweepStatistics {
  SampleStats mse, max_abs_e, chattering, effort;  ///< m^2, m, V/s, V^2; diverged samples left out
};
struct SweepWorst {
  std::size_t index = 0;
  SweepValues values;  ///< written as an object keyed by the range keys
  Metrics metrics;
};
struct SweepDivergedSample {
  std::size_t index = 0;
  SweepValues values;
  double diverged_at_s = 0;  ///< null
};
struct SweepSample {
  std::size_t index = 0;
  SweepValues values;
  double mse = 0;  ///< m^2; NaN (null) when it diverged or is not finite
  bool diverged = false;
};

/// The sweep document (README "Sweep") as a type, after Ceres' Solver::Summary. A number that
/// is not finite is written as null and read back as NaN.
struct SweepResult {
  std::string tool_name = "ehstune", tool_version;
  std::string config_file, config_hash;
  std::string name;         ///< the config's name, else its file's stem
  std::string compensator;  ///< "fuzzy <rules>" or "none"
  std::string sampling = "latin-hypercube";
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  std::string ranges_source;
  std::vector<SweepRangeInfo> ranges;
  std::string percentiles;                    ///< the definition of the percentiles, in words
  std::map<std::string, std::string> units;   ///< metric -> unit
  SweepStatistics statistics;
  std::optional<SweepWorst> worst;            ///< highest MSE of the samples that did not diverge
  std::vector<SweepDivergedSample> diverged;  ///< written with its count
  std::vector<SweepSample> per_sample;        ///< every sample, in order

  /// Two lines: "sweep: NAME: N samples, D diverged; mse p50 X m², p95 Y m², max Z m²" and the
  /// worst sample's index and values.
  std::string brief_report() const;
};

/// The sweep result of `plan` from every sample's metrics, in order. Deterministic: no timing,
/// no thread count.
SweepResult sweep_result(const SweepPlan& plan, const std::vector<Metrics>& metrics);
/// The document; no NaN or infinity (null instead).
nlohmann::json to_json(const SweepResult& r);
/// Reads a sweep document; ConfigError "FILE: /per_sample/3/mse: ... (expected ...)" when it is not one.
SweepResult sweep_result_from_json(const nlohmann::json& j, const std::string& file = "");
/// nlohmann's ADL hooks (sweep_result_from_json without a file name).
void to_json(nlohmann::json& j, const SweepResult& r);
void from_json(const nlohmann::json& j, SweepResult& r);

/// to_json(sweep_result(plan, metrics)).
nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<Metrics>& metrics);
/// A short human summary (what `ehstune sweep` prints): ranges, divergences, percentile table,
/// worst sample.
std::string sweep_summary(const SweepResult& r);
/// sweep_summary of a document (sweep_result_from_json).
std::string sweep_summary(const nlohmann::json& doc);
/// results/sweep/<config-stem>.json
std::string default_sweep_out(const std::string& config_file);
/// Writes the document atomically, one line per sample (OutputError on failure).
void write_sweep(const std::string& path, const nlohmann::json& doc);
void write_sweep(const std::string& path, const SweepResult& r);

}  // namespace ehs
