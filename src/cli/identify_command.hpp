#pragma once
/// \file
/// `ehstune identify CONFIG --data F.csv [--data G.csv ...] [--free kv,Bt,...] [--out FITTED.json]`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "ehs/identify/identify.hpp"

namespace ehs::cli {

struct IdentifyArgs {
  std::string config, out, hold = "zoh", free;
  std::vector<std::string> data, validation;
  IdentifyOptions options;
  bool quiet = false;
};

/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_identify_command(CLI::App& app, IdentifyArgs& a);
/// Runs it: the brief report on stderr, the result document to --out (or standard output).
int run_identify(IdentifyArgs& a);

}  // namespace ehs::cli
