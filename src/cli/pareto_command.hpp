#pragma once
/// \file
/// `ehstune pareto CONFIG --method M (--weights K | --levels K)`: the MSE/chattering front.

#include <CLI/CLI.hpp>

#include "batch_command.hpp"

namespace ehs::cli {

/// Adds the subcommand to `app`; the values land in `a` (the batch options: the weights run as a batch).
CLI::App* add_pareto_command(CLI::App& app, BatchArgs& a);
/// --weights: the weighted-sum front as a batch; --levels: the epsilon-constraint front.
int run_pareto(const BatchArgs& a);

}  // namespace ehs::cli
