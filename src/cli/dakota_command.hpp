#pragma once
/// \file
/// `ehstune dakota-driver PARAMS RESULTS [--config C.json]`: the Dakota analysis driver.

#include <CLI/CLI.hpp>
#include <string>

#include "ehs/dakota/driver.hpp"

namespace ehs::cli {

struct DakotaArgs {
  ehs::dakota::RunOptions run;
  std::string on_divergence = "fail";
};
/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_dakota_command(CLI::App& app, DakotaArgs& a);
/// Runs the driver (ehs::dakota::run) on standard output and standard error.
int run_dakota(DakotaArgs& a);

}  // namespace ehs::cli
