#include "report_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/tune/summary.hpp"

namespace ehs::cli {

CLI::App* add_summary_command(CLI::App& app, SummaryArgs& a) {
  auto* summary = app.add_subcommand("summary", "Print a Markdown table of tuned results");
  summary->add_option("results", a.results, "Tuned-result JSON files")->required();
  return summary;
}

CLI::App* add_report_command(CLI::App& app, ReportArgs& a) {
  auto* report = app.add_subcommand("report", "Write a report folder (Markdown, HTML, gnuplot PNG plots; SVG on request) of results and configs");
  report->add_option("results", a.files, "Tuned-result or config JSON files")->required();
  report->add_option("--out,-o", a.out, "Report folder")->capture_default_str();
  report->add_flag("--svg", a.options.svg, "Also write every plot as SVG");
  report->add_flag("--gnuplot", a.options.gnuplot, "Keep report.gp and its .dat files (gnuplot report.gp re-renders the plots)");
  return report;
}

int run_summary(const SummaryArgs& a) {
  std::vector<ehs::ResultRow> rows;
  for (const auto& f : a.results) rows.push_back({std::filesystem::path(f).stem().string(), ehs::load_result(f)});
  std::cout << ehs::results_table(rows);
  return 0;
}

int run_report(const ReportArgs& a) {
  for (const auto& f : a.files) check_trace_length(f, "the report's traces");
  ehs::write_dir_atomic(a.out, "--out", [&](const std::string& dir) { ehs::write_report(a.files, dir, a.options); });
  std::fprintf(stderr, "report: %s/report.md, %s/report.html\n", a.out.c_str(), a.out.c_str());
  return 0;
}

}  // namespace ehs::cli
