#include "dakota_command.hpp"

#include <iostream>

#include "cli_common.hpp"

namespace ehs::cli {

CLI::App* add_dakota_command(CLI::App& app, DakotaArgs& a) {
  ehs::dakota::RunOptions& dakota_args = a.run;
  auto* dakota = app.add_subcommand("dakota-driver", "Dakota analysis driver: read a Dakota parameters file, simulate, write the results file");
  dakota->add_option("params", dakota_args.params, "Dakota parameters file (standard or APREPRO format)");
  dakota->add_option("results", dakota_args.results, "Dakota results file to write");
  dakota->add_option("--config,-c", dakota_args.config, "Base config (or tuned result) JSON (default: $EHSTUNE_CONFIG)");
  dakota->add_flag("--list", dakota_args.list, "Print the Dakota variables block (free parameters, initial point, bounds) and the response names");
  dakota->add_option("--threads", dakota_args.driver.threads, "Threads per driver run (Dakota runs the evaluations concurrently)")->check(threads_check(false))->capture_default_str();
  dakota->add_option("--on-divergence", a.on_divergence, "fail: write FAIL for Dakota's failure_capture; penalty: write the values")->check(CLI::IsMember({"fail", "penalty"}))->capture_default_str();
  return dakota;
}

int run_dakota(DakotaArgs& a) {
  a.run.driver.fail_on_divergence = a.on_divergence == "fail";
  return ehs::dakota::run(a.run, std::cout, std::cerr);
}

}  // namespace ehs::cli
