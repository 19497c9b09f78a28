#pragma once
/// \file
/// `ehstune simulate CONFIG [--trace T.csv]` and `ehstune table CONFIG...`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ehs::cli {

struct SimulateArgs {
  std::string config, trace;
  std::string precision;  ///< overrides fuzzy.precision when set
};
/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& a);
/// Prints the metrics as JSON (per scenario for a config with scenarios); 1 when one diverged.
int run_simulate(const SimulateArgs& a);

struct TableArgs {
  std::vector<std::string> configs;
};
CLI::App* add_table_command(CLI::App& app, TableArgs& a);
/// Prints a Markdown table like the study's Table 1; 1 when one diverged.
int run_table(const TableArgs& a);

}  // namespace ehs::cli
