#pragma once
/// \file
/// `ehstune [tune] --method M CONFIG.json` (tune is the default command) and `ehstune methods`.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace ehs::cli {

struct TuneArgs {
  std::string config, out, method = "cobyla";
  std::uint64_t seed = 0;
  int threads = 0, starts = 1, max_evals = 2000;
  double xtol = 1e-6, ftol = 1e-9, max_time = 0;
  bool quiet = false, force = false;
  std::string report;  ///< write a report folder of the result afterwards
};

/// The tuning options on `a`: the app itself (`ehstune CONFIG`, config optional) or the tune
/// subcommand (config required).
void add_tune_options(CLI::App* a, TuneArgs& t, bool config_required);
/// Adds the tune subcommand to `app`; the values land in `a`.
CLI::App* add_tune_command(CLI::App& app, TuneArgs& a);
/// Tunes, writes the tuned JSON (and the --report folder); the summary line on stderr.
/// 128+signal when interrupted, 1 when infeasible or every scenario diverged.
int run_tune(const TuneArgs& a);

CLI::App* add_methods_command(CLI::App& app);
/// Lists every optimization method with its one-line summary.
int run_methods();

}  // namespace ehs::cli
