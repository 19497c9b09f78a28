#pragma once
/// \file
/// `ehstune report RESULT... [--out DIR] [--svg] [--gnuplot]` and `ehstune summary RESULT...`.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "ehs/report/report.hpp"

namespace ehs::cli {

struct SummaryArgs {
  std::vector<std::string> results;
};
CLI::App* add_summary_command(CLI::App& app, SummaryArgs& a);
/// Prints a Markdown table of tuned results.
int run_summary(const SummaryArgs& a);

struct ReportArgs {
  std::vector<std::string> files;
  std::string out = "report";
  ehs::ReportOptions options;
};
/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_report_command(CLI::App& app, ReportArgs& a);
/// Writes the report folder atomically (every trace length checked first).
int run_report(const ReportArgs& a);

}  // namespace ehs::cli
