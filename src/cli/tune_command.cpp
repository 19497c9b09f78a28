#include "tune_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_common.hpp"
#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/report/report.hpp"
#include "ehs/tune/result.hpp"
#include "ehs/tune/summary.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs::cli {

namespace {

std::string default_out(const std::string& config, const std::string& method) {
  return "results/" + std::filesystem::path(config).stem().string() + "." + method + ".json";
}

}  // namespace

void add_tune_options(CLI::App* a, TuneArgs& t, bool config_required) {
  auto* c = a->add_option("config", t.config, "Config JSON to tune (its fuzzy section is the start)");
  if (config_required) c->required();
  a->add_option("--method,-m", t.method, "Optimization method (see `ehstune methods`)")->capture_default_str();
  a->add_option("--out,-o", t.out, "Tuned JSON (default results/<config-stem>.<method>.json)");
  a->add_option("--seed", t.seed, "Seed for multi-start points and stochastic methods")->check(seed_check())->capture_default_str();
  a->add_option("--threads", t.threads, "Threads (default: all cores; at most 256)")->check(threads_check());
  a->add_option("--starts", t.starts, "Multi-start: K seeded starting points, best kept")->check(whole_in(1, kMaxInt))->capture_default_str();
  a->add_option("--max-evals", t.max_evals, "Evaluation budget per start (Ceres: iterations = max-evals/10)")->check(whole_in(1, kMaxInt))->capture_default_str();
  a->add_option("--xtol", t.xtol, "Relative x tolerance")->check(finite_number(false))->capture_default_str();
  a->add_option("--ftol", t.ftol, "Relative f tolerance")->check(finite_number(false))->capture_default_str();
  a->add_option("--max-time", t.max_time, "Time limit per start, s (0 = none; makes results timing-dependent)")->check(finite_number(false));
  a->add_flag("--quiet,-q", t.quiet, "No progress line and no summary");
  a->add_flag("--force", t.force, "Overwrite an existing default output file");
  a->add_option("--report", t.report, "After tuning, write a report folder (Markdown, HTML, plots) of the result there");
}

CLI::App* add_tune_command(CLI::App& app, TuneArgs& a) {
  auto* tune = app.add_subcommand("tune", "Tune the fuzzy compensator of a config (the default command)");
  add_tune_options(tune, a, true);
  return tune;
}

CLI::App* add_methods_command(CLI::App& app) { return app.add_subcommand("methods", "List every optimization method"); }

int run_tune(const TuneArgs& a) {
  if (a.config.empty()) throw ehs::ConfigError("no config given (expected `ehstune [tune] --method M CONFIG.json`)");
  const Config c = ehs::load_config(a.config);
  if (!ehs::is_method(a.method)) throw ehs::ConfigError(ehs::unknown_method_message(a.method));
  const std::string out = a.out.empty() ? default_out(a.config, a.method) : a.out;
  if (a.out.empty() && !a.force && std::filesystem::exists(out))
    throw ehs::OutputError(out + ": exists (expected --force to overwrite it, or --out FILE)");
  probe_writable(out);
  if (!a.report.empty()) {
    ehs::check_output_dir(a.report, "--report");
    check_trace_length(a.config, "the --report traces");
  }

  stop_on_signals();
  const bool live = !a.quiet && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  ehs::TuneOptions o;
  o.method = a.method;
  o.seed = a.seed;
  o.threads = a.threads;
  o.starts = a.starts;
  o.stop = {a.max_evals, a.xtol, a.ftol, a.max_time};
  o.progress = [&](int evals, double best) {
    if (live) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last > std::chrono::milliseconds(200)) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        std::fprintf(stderr, "\r%s: %d evaluations, best %.6g, %.0f eval/s, %.1f s   ", a.method.c_str(), evals, best,
                     el > 0 ? evals / el : 0.0, el);
      }
    }
    return g_signal.load() == 0;
  };
  const ehs::TuneResult result = ehs::tune(c, o);
  const nlohmann::json doc = ehs::to_json(result);
  if (live) std::fprintf(stderr, "\r\033[K");
  ehs::write_file_atomic(out, doc.dump(2) + "\n");
  if (!a.quiet) std::fprintf(stderr, "%s -> %s\n", result.brief_report().c_str(), out.c_str());
  // An unconstrained tune that buys its MSE with chattering: say how to bound it (issue 12).
  if (const double ref = result.reference ? result.reference->metrics.chattering : 0.0;
      !a.quiet && !c.tuning.chattering_max.set() && ref > 0 && result.tuned.metrics.chattering > 1.1 * ref)
    std::fprintf(stderr, "note: the tuned set chatters %.3gx the reference set's (%.4g against %.4g V/s); %s\n",
                 result.tuned.metrics.chattering / ref, result.tuned.metrics.chattering, ref,
                 c.tuning.profile == ehs::TuningProfile::deploy
                     ? "\"tuning\": {\"constraints\": {\"chattering_max\": \"reference\"}} bounds it (README, tuning.constraints)"
                     : "\"tuning\": {\"profile\": \"deploy\"} bounds chattering and effort by the reference's, with "
                       "8 kv replicas per candidate for paired rules (README, tuning.profile)");
  if (const int sig = g_signal.load()) return 128 + sig;
  if (!a.report.empty()) {
    ehs::write_dir_atomic(a.report, "--report", [&](const std::string& dir) { ehs::write_report({out}, dir); });
    std::fprintf(stderr, "report: %s/report.md, %s/report.html\n", a.report.c_str(), a.report.c_str());
  }
  if (const std::string why = ehs::infeasibility(doc); !why.empty()) {
    std::fprintf(stderr, "ehstune: error: %s: /tuning/constraints: %s; %s is written with \"feasible\": false\n",
                 a.config.c_str(), why.c_str(), out.c_str());
    return 1;
  }
  if (result.tuned.all_diverged.value_or(false)) {
    std::fprintf(stderr, "ehstune: error: %s: every scenario of the tuned point diverged\n", a.config.c_str());
    return 1;
  }
  return 0;
}

int run_methods() {
  for (const auto& m : ehs::all_methods()) std::printf("%-17s %s\n", m.name.c_str(), m.summary.c_str());
  return 0;
}

}  // namespace ehs::cli
