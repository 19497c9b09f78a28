#pragma once
/// \file
/// The chattering/MSE Pareto front of one config by weighted sums (`ehstune pareto --weights`):
/// one tuning job per weight of the chattering term, run as a batch.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"
#include "ehs/config/config.hpp"

namespace ehs {

struct ParetoOptions {
  std::string method = "cobyla";
  int weights = 5;           ///< K >= 2 values of tuning.w_chattering
  std::uint64_t seed = 0;
  int starts = 1;
  int max_evals = 2000;
  double w_max = 0;          ///< largest weight (0 = 10 * MSE / chattering of the config's start point)
  double xtol_rel = 1e-6, ftol_rel = 1e-9;
  std::string out_dir;       ///< "" = results/pareto/<config-stem>.<method>
  int threads = 0;           ///< for the start-point evaluation of the default w_max
};

/// The weights: 0, then K-1 values log-spaced from w_max/1000 to w_max (w_max alone when K = 2).
std::vector<double> pareto_weights(int k, double w_max);

/// 10 * MSE / chattering of the config's start point (its own fuzzy section, mean over the
/// training scenarios); ConfigError when the chattering is 0.
double default_w_max(const Config& c, int threads = 0);

/// A Pareto sweep: one job per weight (named <config-stem>.<method>.w<i>), run as a batch.
struct ParetoPlan {
  std::string config_file;
  ParetoOptions options;
  double w_max = 0;            ///< the largest weight used
  bool w_max_derived = false;  ///< w_max came from default_w_max
  double start_mse = 0, start_chattering = 0;  ///< of the config's start point (training mean)
  std::vector<double> weights;
  Batch batch;                 ///< out_dir set; validated like a jobs file
};
ParetoPlan plan_pareto(const std::string& config_file, const ParetoOptions& o);

/// Non-dominated flags for points (a, b) minimized in both: a point is dominated when another is
/// <= in both and < in one. Non-finite points are never on the front (and dominate nothing).
std::vector<bool> non_dominated(const std::vector<std::pair<double, double>>& pts);

/// One weight's point of pareto.json (nullopt, written as null, where the job has no result).
struct ParetoPoint {
  std::string job;
  double w = 0;  ///< the weight of the chattering term, m^2 per V/s
  std::optional<double> mse, chattering, effort, objective;  ///< tuned: m^2, V/s, V^2
  bool complete = false;
  std::optional<std::string> file;  ///< the result, relative to pareto.json
  bool on_front = false;            ///< not dominated in (mse, chattering)
};

/// pareto.json as a type (after Ceres' Solver::Summary).
struct ParetoDocument {
  std::string config, method;
  std::uint64_t seed = 0;
  int starts = 1, max_evals = 0;
  double w_max = 0;
  std::string w_max_source;                ///< "--w-max" or how it was derived
  double start_mse = 0, start_chattering = 0;  ///< "start": the config's start point
  bool complete = false;                   ///< every point's job complete
  std::vector<ParetoPoint> points;

  /// Two lines: "pareto: CONFIG, METHOD: K weights, F on the front, complete" and the front's
  /// MSE and chattering ranges.
  std::string brief_report() const;
};

/// The document of a Pareto sweep as run.
ParetoDocument pareto_document(const ParetoPlan& p, const BatchReport& r);
nlohmann::json to_json(const ParetoDocument& d);
/// Reads pareto.json; ConfigError "FILE: /points/2/mse: ... (expected ...)" when it is not one.
ParetoDocument pareto_document_from_json(const nlohmann::json& j, const std::string& file = "");
void to_json(nlohmann::json& j, const ParetoDocument& d);
void from_json(const nlohmann::json& j, ParetoDocument& d);

/// pareto.json: to_json(pareto_document(p, r)): config, method, seed, starts, max_evals, w_max,
/// start, complete, and points (job, w, mse, chattering, effort, objective, complete, file
/// relative to pareto.json, on_front).
nlohmann::json pareto_json(const ParetoPlan& p, const BatchReport& r);
std::string pareto_markdown(const ParetoDocument& d);
/// pareto_markdown of a document (pareto_document_from_json).
std::string pareto_markdown(const nlohmann::json& pareto);
/// Writes out_dir/pareto.json and pareto.md atomically; returns their paths.
std::pair<std::string, std::string> write_pareto(const ParetoPlan& p, const BatchReport& r);

}  // namespace ehs
