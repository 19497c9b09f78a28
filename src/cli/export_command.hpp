#pragma once
/// \file
/// `ehstune export RESULT --format fll|fis|c [--precision double|float|q31|q15] [--out FILE|FOLDER]`.

#include <CLI/CLI.hpp>
#include <string>

namespace ehs::cli {

struct ExportArgs {
  std::string file, format, out;
  std::string precision;  ///< empty: double (C only)
};
/// Adds the subcommand to `app`; the values land in `a`.
CLI::App* add_export_command(CLI::App& app, ExportArgs& a);
/// Writes the export (to standard output when no --out; c: the folder of ehs_controller.h/.c).
int run_export(const ExportArgs& a);

}  // namespace ehs::cli
