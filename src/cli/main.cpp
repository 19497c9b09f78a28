// ehstune command line: a thin layer over the ehs library (see README.md "CLI").
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "ehs/batch/batch.hpp"
#include "ehs/config/config.hpp"
#include "ehs/dakota/driver.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/report/export.hpp"
#include "ehs/report/report.hpp"
#include "ehs/sim/run.hpp"
#include "ehs/sweep/sweep.hpp"
#include "ehs/tune/front.hpp"
#include "ehs/tune/summary.hpp"
#include "ehs/tune/tuner.hpp"
#include "identify_command.hpp"

#ifdef EHS_WITH_MPI
#include "ehs/mpi/farm.hpp"
#endif

namespace {

using ehs::Config;

std::string fmt_g(double v, int prec = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

std::string trace_csv(const std::vector<ehs::TraceRow>& rows) {
  std::string out = "t,x,x_d,e,de,u,v,Ps,dx,ddx,dx_d,ddx_d,dddx_d\n";
  char buf[768];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.t, r.x,
                  r.x_d, r.e, r.de, r.u, r.v, r.Ps, r.dx, r.ddx, r.dx_d, r.ddx_d, r.dddx_d);
    out += buf;
  }
  return out;
}

// --- option checks: one-line messages "--flag: is X (expected ...)" (CLI11 prefixes the flag) ---

/// A whole decimal number in [lo, hi], lo >= 0 (no sign, no hex, no exponent).
CLI::Validator whole_in(std::int64_t lo, std::uint64_t hi) {
  const std::string want = "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, want](std::string& s) -> std::string {
        const std::string bad = "is " + ehs::one_line(ehs::clip(s)) + " (" + want + ")";
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) return bad;
        errno = 0;
        const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v > hi || static_cast<long double>(v) < static_cast<long double>(lo)) return bad;
        return "";
      },
      "", "whole number");
}

/// A finite decimal number >= 0 (> 0 when `positive`): "nan", "inf" and hex are refused.
CLI::Validator finite_number(bool positive) {
  const std::string want = positive ? "expected a finite number > 0" : "expected a finite number >= 0";
  return CLI::Validator(
      [positive, want](std::string& s) -> std::string {
        const std::string bad = "is " + ehs::one_line(ehs::clip(s)) + " (" + want + ")";
        if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return bad;
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() + s.size() || !std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0))) return bad;
        return "";
      },
      "", "number");
}

/// --threads: 0 (all cores) or 1 to ehs::kMaxThreads; `zero_ok` false for dakota-driver.
CLI::Validator threads_check(bool zero_ok = true) { return whole_in(zero_ok ? 0 : 1, ehs::kMaxThreads); }

std::string row_label(const Config& c) {
  if (!c.name.empty()) return c.name;
  return std::filesystem::path(c.file).stem().string();
}

int cmd_simulate(const std::string& file, const std::string& trace_file) {
  const nlohmann::json doc = ehs::read_json_file(file);
  const Config c = ehs::parse_config(doc, file);
  const bool is_result = doc.is_object() && doc.contains("config") && doc.contains("tool");  // as parse_config
  if (!c.scenarios_json.is_null()) {
    // Every scenario through the parallel evaluator; per-scenario metrics and the aggregates.
    if (!trace_file.empty()) throw ehs::ConfigError("--trace: a config with scenarios has no single trace (expected a config without \"scenarios\")");
    const ehs::ObjectiveSpec obj = ehs::objective_spec(c);
    nlohmann::json out;
    bool diverged = false;
    for (const auto* group : {&c.train, &c.validation}) {
      if (group->empty()) continue;
      std::vector<ehs::SimSpec> specs;
      for (const auto& s : *group) specs.push_back(s.spec);
      ehs::Evaluator ev(ehs::Parameterization::none(), specs, obj, 0);
      const auto ms = ev.evaluate_spec(c.fuzzy ? &*c.fuzzy : nullptr);
      nlohmann::json per = nlohmann::json::array();
      for (std::size_t i = 0; i < ms.size(); ++i) {
        per.push_back({{"name", (*group)[i].name}, {"metrics", ehs::to_json(ms[i])}});
        diverged |= ms[i].diverged;
      }
      const char* key = group == &c.train ? "train" : "validation";
      out[key] = {{"objective", ev.objective_of(ms)}, {"aggregate", c.scenarios.aggregate},
                  {"mean", ehs::to_json(ehs::mean_metrics(ms.data(), ms.size()))}, {"scenarios", per}};
    }
    std::cout << out.dump() << "\n";
    return diverged ? 1 : 0;
  }
  ehs::Metrics m;
  if (!trace_file.empty()) {
    ehs::check_output_file(trace_file, "--trace");
    const std::size_t rows = c.spec.last_sample() + 1;
    if (rows > ehs::kMaxTraceRows)
      throw ehs::ConfigError(file + ": " + (is_result ? "/config" : "") + "/simulation/horizon_s: is " + fmt_g(c.spec.sim.horizon_s, 12) +
                             " s, so --trace would write " + std::to_string(rows) + " rows, over the limit of " +
                             std::to_string(ehs::kMaxTraceRows) + " (expected a shorter horizon_s, or no --trace)");
    std::vector<ehs::TraceRow> trace;
    m = ehs::run_config(c, trace);
    ehs::write_file_atomic(trace_file, trace_csv(trace));
  } else {
    m = ehs::run_config(c);
  }
  std::cout << ehs::to_json(m).dump() << "\n";
  return m.diverged ? 1 : 0;
}

int cmd_table(const std::vector<std::string>& files) {
  std::vector<Config> configs;
  for (const auto& f : files) configs.push_back(ehs::load_config(f));  // validate all first
  std::map<std::string, double> group_base;
  std::cout << "| row | controller | MSE (m²) | improvement | std of x (m) | chattering (V/s) | effort (V²) |\n"
            << "|---|---|---|---|---|---|---|\n";
  int rc = 0;
  for (const auto& c : configs) {
    const ehs::Metrics m = ehs::run_config(c);
    const auto& k = c.spec.controller;
    std::string group = ehs::name_of(k.type);
    if (k.type == ehs::ControllerType::sm) group += std::string(" (") + ehs::name_of(k.switching) + ")";
    std::string ctrl = group;
    if (c.fuzzy) ctrl += std::string(" + fuzzy ") + ehs::name_of(c.fuzzy->rules);
    std::string impr = "–";
    if (auto it = group_base.find(group); it == group_base.end()) {
      group_base[group] = m.mse;
    } else if (it->second > 0) {
      impr = fmt_g(100.0 * (1.0 - m.mse / it->second), 4) + " %";
    }
    std::string mse = fmt_g(m.mse, 5);
    if (m.diverged) {
      mse += " (diverged at " + fmt_g(m.diverged_at_s, 4) + " s)";
      rc = 1;
    }
    std::cout << "| " << row_label(c) << " | " << ctrl << " | " << mse << " | " << impr << " | " << fmt_g(m.std_x, 4)
              << " | " << fmt_g(m.chattering, 4) << " | " << fmt_g(m.effort, 4) << " |\n";
  }
  return rc;
}

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct TuneArgs {
  std::string config, out, method = "cobyla";
  std::uint64_t seed = 0;
  int threads = 0, starts = 1, max_evals = 2000;
  double xtol = 1e-6, ftol = 1e-9, max_time = 0;
  bool quiet = false, force = false;
  std::string report;  ///< write a report folder of the result afterwards
};

constexpr std::uint64_t kMaxInt = std::numeric_limits<int>::max();
const CLI::Validator kSeedCheck = whole_in(0, std::numeric_limits<std::uint64_t>::max());

void add_tune_options(CLI::App* a, TuneArgs& t, bool config_required) {
  auto* c = a->add_option("config", t.config, "Config JSON to tune (its fuzzy section is the start)");
  if (config_required) c->required();
  a->add_option("--method,-m", t.method, "Optimization method (see `ehstune methods`)")->capture_default_str();
  a->add_option("--out,-o", t.out, "Tuned JSON (default results/<config-stem>.<method>.json)");
  a->add_option("--seed", t.seed, "Seed for multi-start points and stochastic methods")->check(kSeedCheck)->capture_default_str();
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

std::string default_out(const std::string& config, const std::string& method) {
  return "results/" + std::filesystem::path(config).stem().string() + "." + method + ".json";
}

/// Fails early (before any work) when `path` cannot take the output file: a device, FIFO,
/// socket or folder, or a folder that cannot be written. Creates nothing (the folders are made
/// when the file is written), so an error found later leaves no empty folder behind.
void probe_writable(const std::string& path, const std::string& option = "--out") { ehs::check_output_file(path, option); }

/// The report plots a trace of every config: one over ehs::kMaxTraceRows is a config error
/// at its horizon, said before any work (files that are not configs are left to the report).
void check_trace_length(const std::string& file, const std::string& what) {
  nlohmann::json doc;
  Config c;
  try {
    doc = ehs::read_json_file(file);
    c = ehs::parse_config(doc, file);
  } catch (const ehs::ConfigError&) {
    return;
  }
  const std::size_t rows = c.spec.last_sample() + 1;
  const bool is_result = doc.is_object() && doc.contains("config") && doc.contains("tool");
  if (rows > ehs::kMaxTraceRows)
    throw ehs::ConfigError(file + ": " + (is_result ? "/config" : "") + "/simulation/horizon_s: is " + fmt_g(c.spec.sim.horizon_s, 12) +
                           " s, so " + what + " would hold " + std::to_string(rows) + " rows, over the limit of " +
                           std::to_string(ehs::kMaxTraceRows) + " (expected a shorter horizon_s)");
}

int cmd_tune(const TuneArgs& a) {
  if (a.config.empty()) throw ehs::ConfigError("no config given (expected `ehstune [tune] --method M CONFIG.json`)");
  const Config c = ehs::load_config(a.config);
  if (!ehs::is_method(a.method)) {
    std::vector<std::string> names;
    for (const auto& m : ehs::all_methods()) names.push_back(m.name);
    const std::string near = ehs::closest_name(a.method, names);
    throw ehs::ConfigError("--method: \"" + a.method + "\" is not a method (expected one of `ehstune methods`)" +
                           (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
  }
  const std::string out = a.out.empty() ? default_out(a.config, a.method) : a.out;
  if (a.out.empty() && !a.force && std::filesystem::exists(out))
    throw ehs::OutputError(out + ": exists (expected --force to overwrite it, or --out FILE)");
  probe_writable(out);
  if (!a.report.empty()) {
    ehs::check_output_dir(a.report, "--report");
    check_trace_length(a.config, "the --report traces");
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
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
  const nlohmann::json doc = ehs::tune(c, o);
  if (live) std::fprintf(stderr, "\r\033[K");
  ehs::write_file_atomic(out, doc.dump(2) + "\n");
  if (!a.quiet) {
    const auto& tm = doc["tuned"]["metrics"];
    const auto& sm = doc["start"]["metrics"];
    std::fprintf(stderr, "%s: %s, MSE %.6g -> %.6g (%.2f %% better), chattering %.4g -> %.4g V/s, %ld evaluations, %.2f s -> %s\n",
                 a.method.c_str(), doc["complete"].get<bool>() ? "done" : "INTERRUPTED", sm["mse"].get<double>(),
                 tm["mse"].get<double>(), 100.0 * doc["tuned"]["improvement_vs_start"].get<double>(),
                 sm["chattering"].get<double>(), tm["chattering"].get<double>(), doc["evaluations"].get<long>(),
                 doc["wall_time_s"].get<double>(), out.c_str());
  }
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
  if (doc["tuned"]["all_diverged"].get<bool>()) {
    std::fprintf(stderr, "ehstune: error: %s: every scenario of the tuned point diverged\n", a.config.c_str());
    return 1;
  }
  return 0;
}

struct BatchArgs {
  std::string file, out_dir, method, shard;
  bool merge = false;
  int threads = 0, weights = 0, levels = 0, starts = 1, max_evals = 2000;
  std::uint64_t seed = 0;
  double w_max = 0;
  bool force = false, quiet = false;
  std::string summary_stem = "summary";
};

/// Runs a batch with SIGINT/SIGTERM stopping it (through the progress callback), job lines on
/// stderr and, on a terminal, a live line of the running jobs.
ehs::BatchReport run_batch_cli(const ehs::Batch& b, const BatchArgs& a) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool live = !a.quiet && ::isatty(STDERR_FILENO);
  auto last = std::chrono::steady_clock::now();
  std::map<std::size_t, int> running;  // job -> evaluations
  std::size_t finished = 0;
  ehs::BatchOptions o;
  o.threads = a.threads;
  o.force = a.force;
  o.summary_stem = a.summary_stem;
  o.progress = [&](const ehs::BatchProgress& p) {
    if (p.finished) {
      running.erase(p.job);
      ++finished;
    } else {
      running[p.job] = p.evaluations;
    }
    const auto now = std::chrono::steady_clock::now();
    if (live && now - last > std::chrono::milliseconds(200)) {
      last = now;
      std::string line = "batch: " + std::to_string(finished) + " finished; running:";
      for (const auto& [j, e] : running) line += " " + b.jobs[j].name + " (" + std::to_string(e) + " evaluations)";
      std::fprintf(stderr, "\r\033[K%.*s", 160, line.c_str());
    }
    return g_signal.load() == 0;
  };
  if (!a.quiet)
    o.log = [&](const std::string& line) { std::fprintf(stderr, "%s%s\n", live ? "\r\033[K" : "", line.c_str()); };
  ehs::BatchReport r = ehs::run_batch(b, o);
  if (live) std::fprintf(stderr, "\r\033[K");
  if (!a.quiet)
    std::fprintf(stderr, "batch: %zu jobs (%d at once, %d thread(s) each): %zu done, %zu skipped, %zu interrupted, %zu not run, %zu failed\n",
                 b.jobs.size(), r.schedule.concurrency, r.schedule.threads_per_job, r.count(ehs::JobStatus::done),
                 r.count(ehs::JobStatus::skipped), r.count(ehs::JobStatus::interrupted),
                 r.count(ehs::JobStatus::pending), r.count(ehs::JobStatus::failed));
  std::printf("summary: %s\nsummary: %s\n", r.summary_json.c_str(), r.summary_md.c_str());
  return r;
}

/// 128+signal when stopped by one, the first job error (main maps it), 1 when a tuned point
/// diverged in every scenario, else 0.
int batch_exit_code(const ehs::Batch& b, const ehs::BatchReport& r) {
  if (const int sig = g_signal.load()) return 128 + sig;
  ehs::rethrow_first_error(r);
  int rc = 0;
  for (std::size_t i = 0; i < r.jobs.size(); ++i) {
    const auto& res = r.jobs[i].result;
    if (res.is_object() && res.contains("tuned") && res["tuned"].value("all_diverged", false)) {
      std::fprintf(stderr, "ehstune: error: %s: every scenario of the tuned point diverged\n", r.jobs[i].file.c_str());
      rc = 1;
    }
  }
  (void)b;
  return rc;
}

/// `ehstune batch JOBS --merge`: the summary of every shard's outputs.
int cmd_batch_merge(const ehs::Batch& b, const BatchArgs& a) {
  const ehs::BatchReport r = ehs::merge_batch(b);
  const auto left = ehs::unfinished_jobs(r);
  if (!a.quiet)
    std::fprintf(stderr, "merge: %zu jobs: %zu done, %zu interrupted, %zu failed, %zu without a finished output\n",
                 b.jobs.size(), r.count(ehs::JobStatus::done), r.count(ehs::JobStatus::interrupted),
                 r.count(ehs::JobStatus::failed), r.count(ehs::JobStatus::pending));
  std::printf("summary: %s\nsummary: %s\n", r.summary_json.c_str(), r.summary_md.c_str());
  if (left.empty()) return 0;
  std::fprintf(stderr, "ehstune: error: %s: %zu of %zu jobs are not finished: %s; run their shards again (or `ehstune batch %s`) to finish them\n",
               a.file.c_str(), left.size(), b.jobs.size(), ehs::unfinished_list(b, r, left).c_str(), a.file.c_str());
  return 1;
}

#ifdef EHS_WITH_MPI
// --- MPI: `mpirun -n R ehstune batch|sweep ...` (docs/mpi.md) ---

std::unique_ptr<ehs::mpi::Session> g_mpi;  ///< set when an MPI launcher started us
std::atomic<bool> g_run_stopped{false};   ///< rank 0: the farm stopped (any rank's signal): stop rank 0's own job too

bool mpi_parallel() { return g_mpi && g_mpi->size() > 1; }

/// Every rank reports its set-up outcome (0 or an exit code); rank 0's error is printed once,
/// another rank's only when rank 0 had none (e.g. a file missing on one node). Returns the
/// largest code on every rank, so all ranks stop together.
int mpi_agree(int code, const std::string& err) {
  const int rank0 = g_mpi->broadcast(code);
  const int worst = g_mpi->max_over_ranks(code);
  if (code && (g_mpi->rank() == 0 || rank0 == 0)) {
    if (g_mpi->rank() == 0) std::fprintf(stderr, "ehstune: error: %s\n", err.c_str());
    else std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", g_mpi->rank(), err.c_str());
  }
  return worst;
}

/// Runs the set-up of an MPI command on every rank (validation: every rank reads the same
/// files), maps its exception to an exit code (ConfigError 2, OutputError 3, else 1), agrees on
/// the outcome with mpi_agree, and installs the SIGINT/SIGTERM handlers when all went well.
template <class F>
int mpi_setup(F&& setup) {
  int code = 0;
  std::string err;
  try {
    setup();
  } catch (const ehs::ConfigError& e) {
    code = 2, err = e.what();
  } catch (const ehs::OutputError& e) {
    code = 3, err = e.what();
  } catch (const std::exception& e) {
    code = 1, err = e.what();
  }
  if (const int rc = mpi_agree(code, err)) return rc;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return 0;
}

/// The farm on every rank, stopped by this rank's signal; an MPI failure ends the whole job.
ehs::mpi::FarmReport run_farm(const ehs::mpi::Session& s, const std::vector<std::uint64_t>& tasks,
                              ehs::mpi::FarmHooks hooks) {
  hooks.stop = [] { return g_signal.load() != 0; };
  try {
    return ehs::mpi::farm(s, tasks, hooks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", s.rank(), e.what());
    s.abort(1);
  }
}

/// Exit code of a rank other than 0 after the farm.
int worker_exit_code() { return g_signal.load() ? 128 + g_signal.load() : 0; }

/// "signal 15", or "a signal to another rank" when this rank got none.
std::string stop_cause() {
  return g_signal.load() ? "signal " + std::to_string(g_signal.load()) : "a signal to another rank";
}

/// "6, 6": tasks each rank ran.
std::string per_rank_text(const ehs::mpi::FarmReport& fr) {
  std::string t;
  for (std::size_t r = 0; r < fr.tasks_per_rank.size(); ++r) t += (r ? ", " : "") + std::to_string(fr.tasks_per_rank[r]);
  return t;
}

/// A finished job as a message: 'D' + the tuned JSON, or C/O/E (config, output, other error) + the message.
std::string mpi_run_job(const ehs::BatchJob& job, int threads) {
  try {
    const nlohmann::json doc =
        ehs::tune_job(job, threads, [](int, double) { return g_signal.load() == 0 && !g_run_stopped.load(); });
    return "D" + doc.dump();
  } catch (const ehs::ConfigError& e) {
    return std::string("C") + e.what();
  } catch (const ehs::OutputError& e) {
    return std::string("O") + e.what();
  } catch (const std::exception& e) {
    return std::string("E") + e.what();
  } catch (...) {
    return "Eunknown error";
  }
}

int cmd_batch_mpi(const BatchArgs& a) {
  const ehs::mpi::Session& s = *g_mpi;
  ehs::Batch b;
  std::string stem = "summary";
  const int rc = mpi_setup([&] {
    b = ehs::load_batch(a.file);
    if (!a.out_dir.empty()) b.out_dir = a.out_dir;
    if (!a.shard.empty()) {
      const ehs::Shard sh = ehs::parse_shard(a.shard);
      b = ehs::shard_of(b, sh);
      stem = "summary.shard-" + ehs::shard_name(sh);
    }
    if (s.rank() == 0) {
      ehs::check_output_dir(b.out_dir, a.out_dir.empty() ? "out_dir" : "--out-dir");
      ehs::check_batch_outputs(b, stem, a.out_dir.empty() ? "out_dir" : "--out-dir");
    }
  });
  if (rc) return rc;
  const int threads = a.threads > 0 ? a.threads : ehs::mpi::threads_per_rank(s);
  auto log = [&](const std::string& line) {
    if (!a.quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  ehs::BatchReport rep;
  std::vector<std::uint64_t> tasks;
  if (s.rank() == 0) {
    for (const std::size_t i : ehs::scan_outputs(b, a.force, rep, log)) tasks.push_back(i);
    rep.schedule = {s.size(), threads};
    log("batch: " + std::to_string(b.jobs.size()) + " jobs, " + std::to_string(tasks.size()) + " to run on " +
        std::to_string(s.size()) + " MPI ranks (" + ehs::mpi::Session::library_version() + "), rank 0: " +
        std::to_string(threads) + " thread(s) per job");
  }
  ehs::mpi::FarmHooks hooks;
  // Fault injection for the tests (tests/mpi_test.cpp): on its first task, rank R > 0 dies
  // (EHSTUNE_FAULT_KILL_RANK=R: SIGKILL) or gets a SIGTERM of its own (EHSTUNE_FAULT_TERM_RANK=R).
  auto fault_rank = [](const char* var) {
    const char* v = std::getenv(var);
    return v ? std::atoi(v) : -1;
  };
  const int kill_rank = fault_rank("EHSTUNE_FAULT_KILL_RANK"), term_rank = fault_rank("EHSTUNE_FAULT_TERM_RANK");
  hooks.work = [&](std::uint64_t t) {
    if (kill_rank > 0 && kill_rank == s.rank()) std::raise(SIGKILL);
    if (term_rank > 0 && term_rank == s.rank()) std::raise(SIGTERM);
    return mpi_run_job(b.jobs[t], threads);
  };
  // The summary is rewritten while the farm runs, so that even a rank 0 killed without warning
  // leaves the state of every job on disk: every 2 s, or less often when a rewrite takes longer
  // than 1/20 of that (1000 jobs: ~0.16 s), so it never takes more than 5 % of rank 0.
  auto next_summary = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  hooks.on_result = [&](std::uint64_t t, int rank, std::string&& msg) {
    struct Later {
      std::chrono::steady_clock::time_point& next;
      const ehs::Batch& b;
      ehs::BatchReport& rep;
      const std::string& stem;
      ~Later() {
        const auto t0 = std::chrono::steady_clock::now();
        if (t0 < next) return;
        try {
          ehs::write_summary(b, rep, stem);
        } catch (const std::exception&) {
          // the final write reports it
        }
        const auto t1 = std::chrono::steady_clock::now();
        next = t1 + std::max<std::chrono::steady_clock::duration>(std::chrono::seconds(2), 20 * (t1 - t0));
      }
    } later{next_summary, b, rep, stem};
    const ehs::BatchJob& job = b.jobs[t];
    ehs::JobOutcome& out = rep.jobs[t];
    const char kind = msg.empty() ? 'E' : msg[0];
    const std::string body = msg.empty() ? std::string("empty message") : msg.substr(1);
    const std::string at = " [rank " + std::to_string(rank) + "]";
    if (kind == 'D') {
      try {
        log(ehs::record_result(job, nlohmann::json::parse(body), out) + at);
      } catch (const std::exception& e) {
        log(ehs::record_failure(job, e.what(), std::current_exception(), out) + at);
      }
      return;
    }
    std::exception_ptr ep = kind == 'C'   ? std::make_exception_ptr(ehs::ConfigError(body))
                            : kind == 'O' ? std::make_exception_ptr(ehs::OutputError(body))
                                          : std::make_exception_ptr(std::runtime_error(body));
    log(ehs::record_failure(job, body, ep, out) + at);
  };
  // What is left, said at once when the run stops (a dead rank never reports, and Open MPI
  // SIGKILLs rank 0 1 s after its SIGTERM), and again at the end if it changed.
  std::string said;
  auto say_left = [&] {
    const auto left = ehs::unfinished_jobs(rep);
    if (left.empty()) return;
    const std::string line = "ehstune: error: " + a.file + ": stopped by " + stop_cause() + " with " + std::to_string(left.size()) +
                             " unfinished jobs: " + ehs::unfinished_list(b, rep, left) + "; run the same command again to finish them\n";
    if (line == said) return;
    said = line;
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
  };
  hooks.on_stop = [&] {
    g_run_stopped.store(true);
    say_left();
    try {
      ehs::write_summary(b, rep, stem);
    } catch (const std::exception&) {
      // the final write reports it
    }
  };
  const ehs::mpi::FarmReport fr = run_farm(s, tasks, hooks);
  if (s.rank() != 0) return worker_exit_code();
  rep.stopped = fr.stopped;
  if (fr.stopped) say_left();
  ehs::write_summary(b, rep, stem);
  if (!a.quiet) {
    std::fprintf(stderr, "batch: %zu jobs over %d ranks (jobs per rank: %s): %zu done, %zu skipped, %zu interrupted, %zu not run, %zu failed\n",
                 b.jobs.size(), s.size(), per_rank_text(fr).c_str(), rep.count(ehs::JobStatus::done),
                 rep.count(ehs::JobStatus::skipped), rep.count(ehs::JobStatus::interrupted),
                 rep.count(ehs::JobStatus::pending), rep.count(ehs::JobStatus::failed));
  }
  std::printf("summary: %s\nsummary: %s\n", rep.summary_json.c_str(), rep.summary_md.c_str());
  const int code = batch_exit_code(b, rep);
  return code == 0 && fr.stopped ? 1 : code;  // stopped by another rank's signal: not a success
}
#endif

int cmd_batch(const BatchArgs& a) {
#ifdef EHS_WITH_MPI
  if (mpi_parallel()) return cmd_batch_mpi(a);
#endif
  ehs::Batch b = ehs::load_batch(a.file);  // validates everything before any work
  if (!a.out_dir.empty()) b.out_dir = a.out_dir;
  ehs::check_output_dir(b.out_dir, a.out_dir.empty() ? "out_dir" : "--out-dir");
  const std::string option = a.out_dir.empty() ? "out_dir" : "--out-dir";
  if (a.merge) {
    ehs::Batch summary_only = b;
    summary_only.jobs.clear();
    ehs::check_batch_outputs(summary_only, "summary", option);
    return cmd_batch_merge(b, a);
  }
  if (a.shard.empty()) {
    ehs::check_batch_outputs(b, "summary", option);
    return batch_exit_code(b, run_batch_cli(b, a));
  }
  const ehs::Shard sh = ehs::parse_shard(a.shard);
  const ehs::Batch part = ehs::shard_of(b, sh);
  ehs::check_batch_outputs(part, "summary.shard-" + ehs::shard_name(sh), option);
  if (!a.quiet)
    std::fprintf(stderr, "shard %d/%d: %zu of %zu jobs (assigned by the hash of their names)\n", sh.index, sh.count,
                 part.jobs.size(), b.jobs.size());
  BatchArgs sa = a;
  sa.summary_stem = "summary.shard-" + ehs::shard_name(sh);
  return batch_exit_code(part, run_batch_cli(part, sa));
}


/// `pareto --levels K`: the epsilon-constraint front, one tuned JSON per level next to pareto.json.
int cmd_pareto_epsilon(const BatchArgs& a) {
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
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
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

int cmd_pareto(const BatchArgs& a) {
  if (a.levels > 0) return cmd_pareto_epsilon(a);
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

struct SweepArgs {
  std::string config, out;
  std::int64_t samples = 1000;
  std::uint64_t seed = 0;
  std::vector<std::string> ranges;
  int threads = 0;
  bool force = false, quiet = false;
};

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
  const nlohmann::json doc = ehs::sweep_json(plan, ms);
  ehs::write_sweep(out, doc);
  if (!a.quiet) {
    std::cout << ehs::sweep_summary(doc);
    std::printf("wrote %s (%s)\n", out.c_str(), how.c_str());
  }
  if (doc["diverged"]["count"].get<std::size_t>() == plan.samples) {
    std::fprintf(stderr, "ehstune: error: %s: every sweep sample diverged\n", a.config.c_str());
    return 1;
  }
  return 0;
}

#ifdef EHS_WITH_MPI
/// `mpirun -n R ehstune sweep`: blocks of samples handed out by rank 0 (ehs/mpi/farm.hpp); each
/// block comes back as raw Metrics (same binary on every rank). Every sample's metrics are the
/// same whatever the blocks, so the document equals the single-process one.
int cmd_sweep_mpi(const SweepArgs& a) {
  static_assert(std::is_trivially_copyable_v<ehs::Metrics>);
  const ehs::mpi::Session& s = *g_mpi;
  ehs::SweepPlan plan;
  std::string out;
  const int rc = mpi_setup([&] {
    plan = ehs::plan_sweep(a.config, sweep_options(a));
    if (s.rank() == 0) out = sweep_out(a);
  });
  if (rc) return rc;
  const int threads = a.threads > 0 ? a.threads : ehs::mpi::threads_per_rank(s);
  // Blocks of 8..512 samples (whole lanes), about 8 per rank: small enough to balance, large
  // enough that a block's message (~100 B a sample) and its hand-out cost nothing.
  const std::size_t n = plan.samples, ranks = static_cast<std::size_t>(s.size());
  std::size_t block = (n + ranks * 8 - 1) / (ranks * 8);
  block = std::clamp<std::size_t>((block + 7) / 8 * 8, 8, 512);
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::uint64_t> tasks;
  if (s.rank() == 0)
    for (std::size_t t = 0; t < blocks; ++t) tasks.push_back(t);
  std::vector<ehs::Metrics> ms(s.rank() == 0 ? n : 0);
  std::size_t received = 0;
  const auto t0 = std::chrono::steady_clock::now();
  ehs::mpi::FarmHooks hooks;
  hooks.work = [&](std::uint64_t t) {
    const std::size_t begin = t * block, end = std::min(n, begin + block);
    std::vector<ehs::Metrics> buf(end - begin);
    std::uint64_t done = 0;
    try {
      done = ehs::evaluate_sweep(plan, begin, end, threads, buf.data(), [](std::size_t) { return g_signal.load() == 0; });
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", s.rank(), e.what());
      done = 0;
    }
    std::string msg(sizeof done + done * sizeof(ehs::Metrics), '\0');
    std::memcpy(msg.data(), &done, sizeof done);
    if (done) std::memcpy(msg.data() + sizeof done, buf.data(), done * sizeof(ehs::Metrics));
    return msg;
  };
  hooks.on_result = [&](std::uint64_t t, int, std::string&& msg) {
    std::uint64_t done = 0;
    if (msg.size() >= sizeof done) std::memcpy(&done, msg.data(), sizeof done);
    const std::size_t begin = t * block, want = std::min(n, begin + block) - begin;
    if (done > want || msg.size() != sizeof done + done * sizeof(ehs::Metrics)) done = 0;
    if (done) std::memcpy(static_cast<void*>(ms.data() + begin), msg.data() + sizeof done, done * sizeof(ehs::Metrics));
    if (done == want) received += want;
  };
  hooks.on_stop = [&] {  // at once: a dead rank never reports
    std::fprintf(stderr, "ehstune: error: %s: sweep stopped by %s after %zu of %zu samples; nothing written\n",
                 a.config.c_str(), stop_cause().c_str(), received, n);
    std::fflush(stderr);
  };
  const ehs::mpi::FarmReport fr = run_farm(s, tasks, hooks);
  if (s.rank() != 0) return worker_exit_code();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (fr.stopped || received < n) {
    if (!fr.stopped) {
      std::fprintf(stderr, "ehstune: error: %s: sweep got %zu of %zu samples (a rank failed: see above); nothing written\n",
                   a.config.c_str(), received, n);
    }
    return g_signal.load() ? 128 + g_signal.load() : 1;
  }
  char head[160];
  std::snprintf(head, sizeof head, "%.2f s, %d MPI ranks x %d thread(s), %zu blocks of %zu samples", wall, s.size(), threads,
                blocks, block);
  return finish_sweep(a, plan, ms, out, std::string(head) + ", blocks per rank: " + per_rank_text(fr));
}
#endif

/// plan -> evaluate (every sample) -> document -> write; under MPI, cmd_sweep_mpi replaces the
/// evaluate step.
int cmd_sweep(const SweepArgs& a) {
#ifdef EHS_WITH_MPI
  if (mpi_parallel()) return cmd_sweep_mpi(a);
#endif
  const ehs::SweepPlan plan = ehs::plan_sweep(a.config, sweep_options(a));  // validates everything before any work
  const std::string out = sweep_out(a);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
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

int cmd_summary(const std::vector<std::string>& files) {
  std::vector<ehs::ResultRow> rows;
  for (const auto& f : files) rows.push_back({std::filesystem::path(f).stem().string(), ehs::load_result(f)});
  std::cout << ehs::results_table(rows);
  return 0;
}

int cmd_report(const std::vector<std::string>& files, const std::string& out, const ehs::ReportOptions& o) {
  for (const auto& f : files) check_trace_length(f, "the report's traces");
  ehs::write_dir_atomic(out, "--out", [&](const std::string& dir) { ehs::write_report(files, dir, o); });
  std::fprintf(stderr, "report: %s/report.md, %s/report.html\n", out.c_str(), out.c_str());
  return 0;
}

int cmd_export(const std::string& file, const std::string& format, const std::string& out) {
  const ehs::ExportFormat fmt = ehs::parse_export_format(format);
  if (fmt == ehs::ExportFormat::c) {
    if (out.empty()) throw ehs::ConfigError("--out: the C export writes two files (expected --out FOLDER)");
    const Config c = ehs::load_config(file);
    ehs::write_c_export(c, out, c.name.empty() ? std::filesystem::path(file).stem().string() : c.name);
    return 0;
  }
  std::string name;
  if (!out.empty()) ehs::check_output_file(out, "--out");
  const ehs::FuzzySpec f = ehs::load_fuzzy_for_export(file, &name);
  if (out.empty()) std::cout << ehs::export_string(f, fmt, name);
  else ehs::write_export_file(f, fmt, out, name);
  return 0;
}

int cmd_methods() {
  for (const auto& m : ehs::all_methods()) std::printf("%-17s %s\n", m.name.c_str(), m.summary.c_str());
  return 0;
}

}  // namespace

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

int main(int argc, char** argv) {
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

namespace {

std::string version_string() {
  std::string v = std::string("ehstune ") + EHS_VERSION;
#ifdef EHS_WITH_MPI
  v += " (MPI: " + ehs::mpi::Session::library_version() + ")";
#else
  v += " (no MPI: build with -DEHS_WITH_MPI=ON for mpirun/srun)";
#endif
  return v;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"ehstune: fuzzy-compensator tuning for electro-hydraulic servo controllers"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(0, 1);

  std::string sim_file, trace_file;
  auto* sim = app.add_subcommand("simulate", "Simulate one config; print its metrics as JSON");
  sim->add_option("config", sim_file, "Config (or tuned result) JSON")->required();
  sim->add_option("--trace", trace_file, "Write the trace CSV (t,x,x_d,e,de,u,v,Ps,dx,ddx,dx_d,ddx_d,dddx_d) at the controller rate");

  std::vector<std::string> table_files;
  auto* table = app.add_subcommand("table", "Simulate configs and print a Markdown table like the study's Table 1");
  table->add_option("configs", table_files, "Configs, in row order")->required();

  TuneArgs top_tune, sub_tune;
  add_tune_options(&app, top_tune, false);
  auto* tune = app.add_subcommand("tune", "Tune the fuzzy compensator of a config (the default command)");
  add_tune_options(tune, sub_tune, true);
  auto* methods = app.add_subcommand("methods", "List every optimization method");
  std::vector<std::string> summary_files;
  auto* summary = app.add_subcommand("summary", "Print a Markdown table of tuned results");
  summary->add_option("results", summary_files, "Tuned-result JSON files")->required();
  std::vector<std::string> report_files;
  std::string report_out = "report";
  auto* report = app.add_subcommand("report", "Write a report folder (Markdown, HTML, gnuplot PNG plots; SVG on request) of results and configs");
  report->add_option("results", report_files, "Tuned-result or config JSON files")->required();
  report->add_option("--out,-o", report_out, "Report folder")->capture_default_str();
  ehs::ReportOptions report_opt;
  report->add_flag("--svg", report_opt.svg, "Also write every plot as SVG");
  report->add_flag("--gnuplot", report_opt.gnuplot, "Keep report.gp and its .dat files (gnuplot report.gp re-renders the plots)");
  std::string export_file, export_format, export_out;
  auto* exporter = app.add_subcommand("export", "Export the tuned fuzzy compensator as fuzzylite FLL, MATLAB .fis or C99 code");
  exporter->add_option("result", export_file, "Tuned-result (or config) JSON")->required();
  exporter->add_option("--format,-f", export_format, "fll, fis or c")->required()->check(CLI::IsMember({"fll", "fis", "c"}));
  exporter->add_option("--out,-o", export_out, "Output file (default: standard output); for c the folder of ehs_controller.h/.c");

  BatchArgs batch_args;
  auto* batch = app.add_subcommand("batch", "Run a jobs file of tuning jobs concurrently, resumably; write a summary");
  batch->add_option("jobs", batch_args.file, "Jobs JSON ({\"jobs\": [...]} and/or {\"configs\", \"methods\", \"seeds\"})")->required();
  batch->add_option("--out-dir", batch_args.out_dir, "Output folder (default: the jobs file's out_dir, else results/batch/<jobs-stem>)");
  batch->add_option("--threads", batch_args.threads, "Cores to use (default: all; at most 256)")->check(threads_check());
  batch->add_flag("--force", batch_args.force, "Redo every job, even one whose output is complete and up to date");
  batch->add_flag("--quiet,-q", batch_args.quiet, "No job lines and no progress line");
  batch->add_option("--shard", batch_args.shard, "Run only shard K of N (K/N, 0 <= K < N; jobs assigned by a stable hash of their names); writes summary.shard-K-of-N.json");
  batch->add_flag("--merge", batch_args.merge, "Run nothing: build summary.json from the outputs of every shard; exit 1 listing the unfinished jobs")->excludes("--shard");

  BatchArgs pareto_args;
  auto* pareto = app.add_subcommand("pareto", "Tune one config for K chattering weights; write the MSE/chattering Pareto front");
  pareto->add_option("config", pareto_args.file, "Config JSON to tune (its fuzzy section is the start)")->required();
  pareto->add_option("--method,-m", pareto_args.method, "Optimization method (an NLopt one: see `ehstune methods`)")->required();
  auto* weights_opt = pareto->add_option("--weights", pareto_args.weights, "Weighted sum: K >= 2 weights, 0 and K-1 log-spaced from W/1000 to W")->check(whole_in(2, 1000));
  pareto->add_option("--levels", pareto_args.levels, "Epsilon-constraint: K >= 2 chattering levels from the uncompensated loop to the unconstrained optimum (plus the reference's)")->check(whole_in(2, 1000))->excludes(weights_opt);
  pareto->add_option("--w-max", pareto_args.w_max, "W, the largest weight (m² per V/s; default 10 * MSE / chattering of the start point)")->check(finite_number(true));
  pareto->add_option("--out-dir", pareto_args.out_dir, "Output folder (default results/pareto/<config-stem>.<method>)");
  pareto->add_option("--seed", pareto_args.seed, "Seed for multi-start points and stochastic methods")->check(kSeedCheck)->capture_default_str();
  pareto->add_option("--starts", pareto_args.starts, "Multi-start: K seeded starting points per weight")->check(whole_in(1, kMaxInt))->capture_default_str();
  pareto->add_option("--max-evals", pareto_args.max_evals, "Evaluation budget per start")->check(whole_in(1, kMaxInt))->capture_default_str();
  pareto->add_option("--threads", pareto_args.threads, "Cores to use (default: all; at most 256)")->check(threads_check());
  pareto->add_flag("--force", pareto_args.force, "Redo every weight, even one whose output is complete and up to date");
  pareto->add_flag("--quiet,-q", pareto_args.quiet, "No job lines and no progress line");

  SweepArgs sweep_args;
  auto* sweep = app.add_subcommand("sweep", "Monte-Carlo sweep: simulate one config on N sampled plant variations; write the metric distribution");
  sweep->add_option("config", sweep_args.config, "Config or tuned-result JSON")->required();
  sweep->add_option("--samples,-n", sweep_args.samples, "N Latin-hypercube samples (1 to 1000000)")->check(whole_in(1, ehs::SweepOptions::kMaxSamples))->capture_default_str();
  sweep->add_option("--seed", sweep_args.seed, "Latin-hypercube seed")->check(kSeedCheck)->capture_default_str();
  sweep->add_option("--range", sweep_args.ranges,
                    "KEY=RANGE, repeatable: plant.kv=±5% or plant.Ps=[6.2e6,7.8e6] (default: the config's scenarios sample ranges)")
      ->allow_extra_args(false);
  sweep->add_option("--threads", sweep_args.threads, "Threads (default: all cores; at most 256)")->check(threads_check());
  sweep->add_option("--out,-o", sweep_args.out, "Sweep JSON (default results/sweep/<config-stem>.json)");
  sweep->add_flag("--force", sweep_args.force, "Overwrite an existing default output file");
  sweep->add_flag("--quiet,-q", sweep_args.quiet, "No progress line and no summary");

  ehs::dakota::RunOptions dakota_args;
  std::string dakota_on_divergence = "fail";
  auto* dakota = app.add_subcommand("dakota-driver", "Dakota analysis driver: read a Dakota parameters file, simulate, write the results file");
  dakota->add_option("params", dakota_args.params, "Dakota parameters file (standard or APREPRO format)");
  dakota->add_option("results", dakota_args.results, "Dakota results file to write");
  dakota->add_option("--config,-c", dakota_args.config, "Base config (or tuned result) JSON (default: $EHSTUNE_CONFIG)");
  dakota->add_flag("--list", dakota_args.list, "Print the Dakota variables block (free parameters, initial point, bounds) and the response names");
  dakota->add_option("--threads", dakota_args.driver.threads, "Threads per driver run (Dakota runs the evaluations concurrently)")->check(threads_check(false))->capture_default_str();
  dakota->add_option("--on-divergence", dakota_on_divergence, "fail: write FAIL for Dakota's failure_capture; penalty: write the values")->check(CLI::IsMember({"fail", "penalty"}))->capture_default_str();

  ehs::cli::IdentifyArgs identify_args;
  auto* identify = ehs::cli::add_identify_command(app, identify_args);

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
    if (*sim) return cmd_simulate(sim_file, trace_file);
    if (*table) return cmd_table(table_files);
    if (*methods) return cmd_methods();
    if (*summary) return cmd_summary(summary_files);
    if (*report) return cmd_report(report_files, report_out, report_opt);
    if (*exporter) return cmd_export(export_file, export_format, export_out);
    if (*batch) return cmd_batch(batch_args);
    if (*pareto) return cmd_pareto(pareto_args);
    if (*sweep) return cmd_sweep(sweep_args);
    if (*identify) return ehs::cli::run_identify(identify_args);
    if (*dakota) {
      dakota_args.driver.fail_on_divergence = dakota_on_divergence == "fail";
      return ehs::dakota::run(dakota_args, std::cout, std::cerr);
    }
    if (*tune) return cmd_tune(sub_tune);
    if (!top_tune.config.empty()) return cmd_tune(top_tune);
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
