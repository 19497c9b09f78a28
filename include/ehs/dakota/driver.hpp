#pragma once
/// \file
/// The Dakota analysis driver (`ehstune dakota-driver --config BASE.json PARAMS RESULTS`): maps
/// each parameter set of a Dakota parameters file onto the base config, simulates it and returns
/// the requested responses (dakota/params.hpp has the file formats).
///
/// Variables, by descriptor:
///  - the free values of the base config's fuzzy section under its `tuning` section
///    (eval/parameterization.hpp), named as in the tuned JSON's "parameters" with the brackets
///    turned into a Dakota identifier: "centers_e[4]-[3]" (the increment c_4 - c_3 > 0) is
///    `centers_e_4_3`, "outputs[6]" is `outputs_6`, "centers_e[0]" is `centers_e_0`; the bracket
///    names are accepted too. Increments keep the centres sorted for every point in the bounds.
///  - any numeric value of the resolved config by its dotted key: `plant.kv`, `plant.Ps`,
///    `plant.dead_zone.delta_r`, `trajectory.amplitude`, `tuning.w_chattering`, `fuzzy.outputs.6`.
/// Dotted keys apply first; the free values then apply to that config (missing ones keep its
/// values; a group of the fuzzy section none of whose values is listed stays bit for bit as it
/// is). The result is validated like any config: a value it rejects is a ConfigError naming the
/// parameters file and the JSON path.
///
/// Responses, by descriptor: `objective` (the tuning objective: MSE plus the chattering and
/// effort weights, the divergence penalty, aggregated over the training scenarios), and the
/// metrics of the tuned JSON (mean over the training scenarios): mse rmse std_x max_abs_e iae
/// effort chattering max_abs_u samples diverged (0/1) diverged_at_s; with validation scenarios,
/// the same prefixed `validation_`. Values only: a gradient or Hessian request is a ConfigError.
///
/// Thread safety: evaluate() is const and runs each parameter set in its own Evaluator.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/dakota/params.hpp"
#include "ehs/eval/parameterization.hpp"

namespace ehs::dakota {

struct DriverOptions {
  int threads = 1;                 ///< simulation threads (scenarios, or the sets of a batch)
  bool fail_on_divergence = true;  ///< a diverged run is FAIL; else its values (objective with the penalty)
};

/// "centers_e[4]-[3]" -> "centers_e_4_3", "outputs[6]" -> "outputs_6".
std::string dakota_identifier(const std::string& parameter_name);

class Driver {
 public:
  Driver(Config base, DriverOptions o);

  /// Dakota descriptors of the free parameters, in parameterization order.
  const std::vector<std::string>& variable_names() const { return names_; }
  /// Every response descriptor this config offers.
  std::vector<std::string> response_names() const;
  /// A `variables` block for a Dakota input: the free parameters with the config's own values as
  /// the initial point and the tuning bounds (`config_arg` names the config in the comment).
  std::string variables_block(const std::string& config_arg) const;

  /// Evaluates every set of `p` (in parallel for a batch); validates all sets before simulating
  /// any. `notes` (optional) receives one line per FAIL. Throws ConfigError for a bad set.
  std::vector<EvalResults> evaluate(const ParamsFile& p, std::vector<std::string>* notes = nullptr) const;

  /// The validated config one parameter set describes (exposed for tests).
  Config config_for(const ParameterSet& s, const std::string& file) const;

 private:
  Config base_;
  DriverOptions opt_;
  nlohmann::json resolved_;
  std::optional<Parameterization> par_;
  std::vector<std::string> names_, raw_names_;
};

struct RunOptions {
  std::string config;  ///< base config; empty: $EHSTUNE_CONFIG
  std::string params, results;
  bool list = false;   ///< print the variables block instead of evaluating
  DriverOptions driver;
};

/// `ehstune dakota-driver`: evaluates PARAMS and writes RESULTS atomically (or, with `list`,
/// prints the variables block on `out`). FAIL lines go to `err`. Returns the exit code (0; a
/// written FAIL is a success for Dakota). Throws ConfigError (bad input, nothing written) and
/// OutputError (RESULTS not writable).
int run(const RunOptions& o, std::ostream& out, std::ostream& err);

}  // namespace ehs::dakota
