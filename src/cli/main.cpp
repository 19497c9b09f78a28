// ehstune command line: a thin layer over the ehs library (docs/cli.md). main builds the
// CLI11 app from the subcommands (src/cli/<command>_command.hpp) and dispatches to the one given.
#include <CLI/CLI.hpp>
#include <glog/logging.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "batch_command.hpp"
#include "cli_common.hpp"
#include "cli_markdown.hpp"
#include "dakota_command.hpp"
#include "ehs/config/config.hpp"
#include "ehs/config/config_reference.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "export_command.hpp"
#include "identify_command.hpp"
#include "pareto_command.hpp"
#include "report_command.hpp"
#include "simulate_command.hpp"
#include "sweep_command.hpp"
#include "tune_command.hpp"

namespace {

using namespace ehs::cli;

int run(int argc, char** argv);

#ifdef EHS_WITH_MPI
bool wants_mpi(int argc, char** argv) {
  if (argc < 2 || !ehs::mpi::launched_by_mpi()) return false;
  if (const char* off = std::getenv("EHSTUNE_NO_MPI"); off && *off && std::string(off) != "0") return false;
  const std::string cmd = argv[1];
  if (cmd == "sweep") return true;
  if (cmd != "batch") return false;
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--merge") return false;
  return true;
}
#endif

std::string version_string() {
  std::string v = std::string("ehstune ") + EHS_VERSION;
#ifdef EHS_WITH_MPI
  v += " (MPI: " + ehs::mpi::Session::library_version() + ")";
#else
  v += " (no MPI: build with -DEHS_WITH_MPI=ON for mpirun/srun)";
#endif
  return v;
}

int run(int argc, char** argv) {
  CLI::App app{"ehstune: fuzzy-compensator tuning for electro-hydraulic servo controllers"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(0, 1);

  // The order of the subcommands is the order of `ehstune --help`.
  SimulateArgs simulate_args;
  auto* sim = add_simulate_command(app, simulate_args);
  TableArgs table_args;
  auto* table = add_table_command(app, table_args);
  TuneArgs top_tune, sub_tune;
  add_tune_options(&app, top_tune, false);
  auto* tune = add_tune_command(app, sub_tune);
  auto* methods = add_methods_command(app);
  SummaryArgs summary_args;
  auto* summary = add_summary_command(app, summary_args);
  ReportArgs report_args;
  auto* report = add_report_command(app, report_args);
  ExportArgs export_args;
  auto* exporter = add_export_command(app, export_args);
  BatchArgs batch_args;
  auto* batch = add_batch_command(app, batch_args);
  BatchArgs pareto_args;
  auto* pareto = add_pareto_command(app, pareto_args);
  SweepArgs sweep_args;
  auto* sweep = add_sweep_command(app, sweep_args);
  DakotaArgs dakota_args;
  auto* dakota = add_dakota_command(app, dakota_args);
  IdentifyArgs identify_args;
  auto* identify = add_identify_command(app, identify_args);

  // The generated reference pages (scripts/gen-docs.sh): docs/reference/cli.md from the app
  // above, docs/reference/config.md from the config field lists.
  if (argc == 2 && std::string(argv[1]) == "--help-markdown") {
    std::cout << cli_markdown(app);
    return 0;
  }
  if (argc == 2 && std::string(argv[1]) == "--config-reference-markdown") {
    std::cout << ehs::config_reference_markdown();
    return 0;
  }

  int mpi_rank = 0;
#ifdef EHS_WITH_MPI
  if (g_mpi) mpi_rank = g_mpi->rank();
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (mpi_rank != 0) return e.get_exit_code() == 0 ? 0 : 2;  // rank 0 prints it
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line, like every other error (CLI11 adds "Run with --help" on a second line).
    std::cerr << "ehstune: error: " << ehs::one_line(ehs::clip(e.what(), 400)) << "\n";
    return 2;
  }
  try {
    if (*sim) return run_simulate(simulate_args);
    if (*table) return run_table(table_args);
    if (*methods) return run_methods();
    if (*summary) return run_summary(summary_args);
    if (*report) return run_report(report_args);
    if (*exporter) return run_export(export_args);
    if (*batch) return run_batch(batch_args);
    if (*pareto) return run_pareto(pareto_args);
    if (*sweep) return run_sweep(sweep_args);
    if (*identify) return run_identify(identify_args);
    if (*dakota) return run_dakota(dakota_args);
    if (*tune) return run_tune(sub_tune);
    if (!top_tune.config.empty()) return run_tune(top_tune);
    std::cout << app.help();
    return 0;
  } catch (const ehs::ConfigError& e) {
    std::cerr << "ehstune: error: " << e.what() << "\n";
    return 2;
  } catch (const ehs::OutputError& e) {
    std::cerr << "ehstune: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "ehstune: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Ceres logs through glog, whose lines reach stderr without InitGoogleLogging (e.g. "Terminating:
  // Number of consecutive invalid steps ..." when a short-horizon Ceres stage ends on diverging
  // candidates). ehstune states every solver's stop reason in its own output, so only glog's
  // fatal messages (a failed CHECK) are let through.
  FLAGS_minloglevel = google::GLOG_FATAL;
#ifdef EHS_WITH_MPI
  // MPI only for `batch` (not --merge) and `sweep`, and only under mpirun/srun: a plain
  // `ehstune` (a Slurm array task, a test) never starts it, nor does any other command, which
  // may well run as a child of an MPI program (Dakota's evaluation servers fork dakota-driver)
  // and inherit its launcher's environment. EHSTUNE_NO_MPI=1 turns it off.
  if (wants_mpi(argc, argv)) {
    try {
      g_mpi = std::make_unique<ehs::mpi::Session>(&argc, &argv);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ehstune: error: %s\n", e.what());
      return 1;
    }
  }
  const int rc = run(argc, argv);
  g_mpi.reset();  // MPI_Finalize
  return rc;
#else
  return run(argc, argv);
#endif
}
