#pragma once
/// \file
/// `ehstune report`: a self-contained folder (report.md, report.html with the images inline and
/// the PNG plots rendered by gnuplot; on request SVG plots and the gnuplot script with its data
/// files) comparing tuned results and plain configs with the study (docs/MODEL.md §6, Table 1).
/// Plot data are reduced to what a 900 px figure resolves (min/max envelopes per pixel column,
/// phase-plane paths snapped to sub-pixel cells), so a folder stays well under 1 MB per input.
///
/// Every input is a tuned-result JSON (its uncompensated, start, heuristic reference and tuned
/// compensators) or a plain config. Table numbers come from the result files (plain configs:
/// their simulated metrics); plots come from re-simulating the configs (run_config with a trace).
/// The start set of a tuned result is its `start.fuzzy` when present, otherwise the result's
/// config file when it still holds the same start, otherwise it is rebuilt from the recorded
/// start parameters (a note says which, and whether the re-simulated MSE equals the stored one).
///
/// File names are stable: mse_chattering, tracking_<label>, error_<label>, control_<label>,
/// phase_<label>, membership_<label> (.png, and .svg with ReportOptions::svg), convergence,
/// switching_sign_vs_sat; <label> is the input file's stem with characters outside
/// [A-Za-z0-9._-] replaced by '_'.

#include <string>
#include <vector>

namespace ehs {

struct ReportOptions {
  bool svg = false;      ///< also render every plot as SVG (`--svg`)
  bool gnuplot = false;  ///< keep report.gp and the .dat files it plots (`--gnuplot`)
};

/// Writes the report for the given files into `out_dir` (created when missing). Throws
/// ConfigError for a bad input, std::runtime_error when gnuplot is missing or fails, and
/// OutputError when a file cannot be written.
void write_report(const std::vector<std::string>& result_or_config_files, const std::string& out_dir,
                  const ReportOptions& options = {});

/// The study's Table 1 as printed (docs/MODEL.md §6).
struct StudyRow {
  const char* row;          ///< "FL", "FL + fuzzy, equal", ...
  const char* mse;          ///< as printed, m²
  const char* improvement;  ///< as printed ("–" for none)
  const char* std_x;        ///< as printed, m
};
const std::vector<StudyRow>& study_table1();

/// Printed precision of the report's numbers ("%.*g"): MSE 5 significant digits, the others 4.
inline constexpr int kMsePrecision = 5;
inline constexpr int kValuePrecision = 4;

}  // namespace ehs
