#include "pareto_command.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/tune/front.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs::cli {

namespace {

/// `pareto --levels K`: the epsilon-constraint front, one tuned JSON per level next to pareto.json.
int run_pareto_epsilon(const BatchArgs& a) {
  const Config c = ehs::load_config(a.file);
  const std::string stem = std::filesystem::path(a.file).stem().string();
  const std::filesystem::path dir =
      a.out_dir.empty() ? std::filesystem::path("results") / "pareto" / (stem + "." + a.method + ".eps") : std::filesystem::path(a.out_dir);
  ehs::FrontOptions fo;
  fo.levels = a.levels;
  fo.tune.method = a.method;
  fo.tune.seed = a.seed;
  fo.tune.threads = a.threads;
  fo.tune.starts = a.starts;
  fo.tune.stop.max_evals = a.max_evals;
  fo.tune.progress = [](int, double) { return g_signal.load() == 0; };
  ehs::check_tunable(c, a.method);
  probe_writable((dir / "pareto.json").string());
  stop_on_signals();
  fo.on_level = [&](std::size_t i, const nlohmann::json& d) {
    const std::string f = (dir / (stem + "." + a.method + ".eps" + std::to_string(i) + ".json")).string();
    ehs::write_file_atomic(f, d.dump(2) + "\n");
    if (!a.quiet)
      std::fprintf(stderr, "level %zu: chattering %.4g V/s, MSE %.4g m² -> %s\n", i,
                   d["tuned"]["metrics"]["chattering"].get<double>(), d["tuned"]["metrics"]["mse"].get<double>(), f.c_str());
  };
  const nlohmann::json front = ehs::epsilon_front(c, fo);
  const std::string pj = (dir / "pareto.json").string(), pm = (dir / "pareto.md").string();
  ehs::write_file_atomic(pj, front.dump(2) + "\n");
  ehs::write_file_atomic(pm, ehs::front_markdown(front));
  std::printf("pareto: %s\npareto: %s\n", pj.c_str(), pm.c_str());
  if (const int sig = g_signal.load()) return 128 + sig;
  return 0;
}

}  // namespace

CLI::App* add_pareto_command(CLI::App& app, BatchArgs& a) {
  auto* pareto = app.add_subcommand("pareto", "Tune one config for K chattering weights; write the MSE/chattering Pareto front");
  pareto->add_option("config", a.file, "Config JSON to tune (its fuzzy section is the start)")->required();
  pareto->add_option("--method,-m", a.method, "Optimization method (an NLopt one: see `ehstune methods`)")->required();
  auto* weights_opt = pareto->add_option("--weights", a.weights, "Weighted sum: K >= 2 weights, 0 and K-1 log-spaced from W/1000 to W")->check(whole_in(2, 1000));
  pareto->add_option("--levels", a.levels, "Epsilon-constraint: K >= 2 chattering levels from the uncompensated loop to the unconstrained optimum (plus the reference's)")->check(whole_in(2, 1000))->excludes(weights_opt);
  pareto->add_option("--w-max", a.w_max, "W, the largest weight (m² per V/s; default 10 * MSE / chattering of the start point)")->check(finite_number(true));
  pareto->add_option("--out-dir", a.out_dir, "Output folder (default results/pareto/<config-stem>.<method>)");
  pareto->add_option("--seed", a.seed, "Seed for multi-start points and stochastic methods")->check(seed_check())->capture_default_str();
  pareto->add_option("--starts", a.starts, "Multi-start: K seeded starting points per weight")->check(whole_in(1, kMaxInt))->capture_default_str();
  pareto->add_option("--max-evals", a.max_evals, "Evaluation budget per start")->check(whole_in(1, kMaxInt))->capture_default_str();
  pareto->add_option("--threads", a.threads, "Cores to use (default: all; at most 256)")->check(threads_check());
  pareto->add_flag("--force", a.force, "Redo every weight, even one whose output is complete and up to date");
  pareto->add_flag("--quiet,-q", a.quiet, "No job lines and no progress line");
  return pareto;
}

int run_pareto(const BatchArgs& a) {
  if (a.levels > 0) return run_pareto_epsilon(a);
  if (a.weights == 0) throw ehs::ConfigError("pareto: neither --weights nor --levels given (expected one of them)");
  ehs::ParetoOptions po;
  po.method = a.method;
  po.weights = a.weights;
  po.seed = a.seed;
  po.starts = a.starts;
  po.max_evals = a.max_evals;
  po.w_max = a.w_max;
  po.out_dir = a.out_dir;
  po.threads = a.threads;
  if (!a.out_dir.empty()) ehs::check_output_dir(a.out_dir, "--out-dir");
  const ehs::ParetoPlan plan = ehs::plan_pareto(a.file, po);
  const ehs::BatchReport r = run_batch_cli(plan.batch, a);
  const auto [pj, pm] = ehs::write_pareto(plan, r);
  std::printf("pareto: %s\npareto: %s\n", pj.c_str(), pm.c_str());
  return batch_exit_code(plan.batch, r);
}

}  // namespace ehs::cli
