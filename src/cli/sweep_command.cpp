#include "sweep_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/sweep/sweep.hpp"

#ifdef EHS_WITH_MPI
#include "ehs/mpi/sweep_farm.hpp"
#endif

namespace ehs::cli {

namespace {

ehs::SweepOptions sweep_options(const SweepArgs& a) {
  ehs::SweepOptions o;
  o.samples = a.samples;
  o.seed = a.seed;
  o.ranges = a.ranges;
  return o;
}

/// The sweep's output path, checked before any work: an existing default output needs --force.
std::string sweep_out(const SweepArgs& a) {
  const std::string out = a.out.empty() ? ehs::default_sweep_out(a.config) : a.out;
  if (a.out.empty() && !a.force && std::filesystem::exists(out))
    throw ehs::OutputError(out + ": exists (expected --force to overwrite it, or --out FILE)");
  probe_writable(out);
  return out;
}

/// Writes the document, prints the summary; exit 1 when every sample diverged.
int finish_sweep(const SweepArgs& a, const ehs::SweepPlan& plan, const std::vector<ehs::Metrics>& ms,
                 const std::string& out, const std::string& how) {
  const ehs::SweepResult r = ehs::sweep_result(plan, ms);
  ehs::write_sweep(out, r);
  if (!a.quiet) {
    std::cout << ehs::sweep_summary(r);
    std::printf("wrote %s (%s)\n", out.c_str(), how.c_str());
  }
  if (r.diverged.size() == plan.samples) {
    std::fprintf(stderr, "ehstune: error: %s: every sweep sample diverged\n", a.config.c_str());
    return 1;
  }
  return 0;
}

#ifdef EHS_WITH_MPI
/// `mpirun -n R ehstune sweep`: the farm (ehs/mpi/sweep_farm.hpp) evaluates the samples; rank 0
/// writes the document as a single process does.
int run_sweep_mpi(const SweepArgs& a) {
  ehs::mpi::SweepFarmArgs fa;
  fa.config = a.config;
  fa.options = sweep_options(a);
  fa.threads = a.threads;
  fa.output = [&a] { return sweep_out(a); };
  ehs::mpi::SweepFarmOutcome r = ehs::mpi::run_sweep_farm(mpi_env(), fa);
  if (!r.judge) return r.exit_code;
  return finish_sweep(a, r.plan, r.metrics, r.out, r.how);
}
#endif

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepArgs& a) {
  auto* sweep = app.add_subcommand("sweep", "Monte-Carlo sweep: simulate one config on N sampled plant variations; write the metric distribution");
  sweep->add_option("config", a.config, "Config or tuned-result JSON")->required();
  sweep->add_option("--samples,-n", a.samples, "N Latin-hypercube samples (1 to 1000000)")->check(whole_in(1, ehs::SweepOptions::kMaxSamples))->capture_default_str();
  sweep->add_option("--seed", a.seed, "Latin-hypercube seed")->check(seed_check())->capture_default_str();
  sweep->add_option("--range", a.ranges,
                    "KEY=RANGE, repeatable: plant.kv=±5% or plant.Ps=[6.2e6,7.8e6] (default: the config's scenarios sample ranges)")
      ->allow_extra_args(false);
  sweep->add_option("--threads", a.threads, "Threads (default: all cores; at most 256)")->check(threads_check());
  sweep->add_option("--out,-o", a.out, "Sweep JSON (default results/sweep/<config-stem>.json)");
  sweep->add_flag("--force", a.force, "Overwrite an existing default output file");
  sweep->add_flag("--quiet,-q", a.quiet, "No progress line and no summary");
  return sweep;
}

int run_sweep(const SweepArgs& a) {
#ifdef EHS_WITH_MPI
  if (mpi_parallel()) return run_sweep_mpi(a);
#endif
  const ehs::SweepPlan plan = ehs::plan_sweep(a.config, sweep_options(a));  // validates everything before any work
  const std::string out = sweep_out(a);

  stop_on_signals();
  const bool live = !a.quiet && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ehs::Metrics> ms(plan.samples);
  const std::size_t done = ehs::evaluate_sweep(plan, 0, plan.samples, a.threads, ms.data(), [&](std::size_t n) {
    if (live) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\rsweep: %zu of %zu samples, %.0f samples/s, %.1f s   ", n, plan.samples, el > 0 ? n / el : 0.0, el);
    }
    return g_signal.load() == 0;
  });
  if (live) std::fprintf(stderr, "\r\033[K");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (done < plan.samples) {
    std::fprintf(stderr, "ehstune: interrupted after %zu of %zu samples; nothing written\n", done, plan.samples);
    return 128 + g_signal.load();
  }
  char how[96];
  std::snprintf(how, sizeof how, "%.2f s, %d thread(s)", wall, a.threads > 0 ? a.threads : ehs::default_threads());
  return finish_sweep(a, plan, ms, out, how);
}

}  // namespace ehs::cli
