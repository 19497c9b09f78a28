#include "export_command.hpp"

#include <filesystem>
#include <iostream>

#include "ehs/config/config.hpp"
#include "ehs/config/enum_names.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/report/export.hpp"

namespace ehs::cli {

CLI::App* add_export_command(CLI::App& app, ExportArgs& a) {
  auto* exporter = app.add_subcommand("export", "Export the tuned fuzzy compensator as fuzzylite FLL, MATLAB .fis or C99 code");
  exporter->add_option("result", a.file, "Tuned-result (or config) JSON")->required();
  exporter->add_option("--format,-f", a.format, "fll, fis or c")->required()->check(CLI::IsMember({"fll", "fis", "c"}));
  exporter->add_option("--out,-o", a.out, "Output file (default: standard output); for c the folder of ehs_controller.h/.c");
  exporter->add_option("--precision", a.precision,
                       "c only: the compensator alone in float, q31 or q15 (ehs_compensator_<p>.h/.c, with its worst-case error); double: the controller")
      ->check(CLI::IsMember({"double", "float", "q31", "q15"}));
  return exporter;
}

int run_export(const ExportArgs& a) {
  const std::string& file = a.file;
  const std::string& out = a.out;
  const ehs::ExportFormat fmt = ehs::parse_export_format(a.format);
  if (!a.precision.empty() && fmt != ehs::ExportFormat::c)
    throw ehs::ConfigError("--precision: applies to --format c only (expected no --precision with --format " + a.format + ")");
  if (fmt == ehs::ExportFormat::c) {
    if (out.empty()) throw ehs::ConfigError("--out: the C export writes two files (expected --out FOLDER)");
    const Config c = ehs::load_config(file);
    ehs::Precision p = ehs::Precision::f64;
    for (const auto& e : ehs::kPrecisionNames)
      if (a.precision == e.name) p = e.value;
    ehs::write_c_export(c, out, c.name.empty() ? std::filesystem::path(file).stem().string() : c.name, p);
    return 0;
  }
  std::string name;
  if (!out.empty()) ehs::check_output_file(out, "--out");
  const ehs::FuzzySpec f = ehs::load_fuzzy_for_export(file, &name);
  if (out.empty()) std::cout << ehs::export_string(f, fmt, name);
  else ehs::write_export_file(f, fmt, out, name);
  return 0;
}

}  // namespace ehs::cli
