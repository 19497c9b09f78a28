#include "batch_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>

#include "cli_common.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/tune/result.hpp"

#ifdef EHS_WITH_MPI
#include "ehs/mpi/batch_farm.hpp"
#endif

namespace ehs::cli {

namespace {

/// `ehstune batch JOBS --merge`: the summary of every shard's outputs.
int run_batch_merge(const ehs::Batch& b, const BatchArgs& a) {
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
/// `mpirun -n R ehstune batch`: the farm (ehs/mpi/batch_farm.hpp) runs the jobs; rank 0 judges
/// the outcome as a single-process batch does.
int run_batch_mpi(const BatchArgs& a) {
  const ehs::mpi::BatchFarmOutcome r =
      ehs::mpi::run_batch_farm(mpi_env(), {a.file, a.out_dir, a.shard, a.threads, a.force, a.quiet});
  if (!r.judge) return r.exit_code;
  const int code = batch_exit_code(r.batch, r.report);
  return code == 0 && r.stopped ? 1 : code;  // stopped by another rank's signal: not a success
}
#endif

}  // namespace

CLI::App* add_batch_command(CLI::App& app, BatchArgs& a) {
  auto* batch = app.add_subcommand("batch", "Run a jobs file of tuning jobs concurrently, resumably; write a summary");
  batch->add_option("jobs", a.file, "Jobs JSON ({\"jobs\": [...]} and/or {\"configs\", \"methods\", \"seeds\"})")->required();
  batch->add_option("--out-dir", a.out_dir, "Output folder (default: the jobs file's out_dir, else results/batch/<jobs-stem>)");
  batch->add_option("--threads", a.threads, "Cores to use (default: all; at most 256)")->check(threads_check());
  batch->add_flag("--force", a.force, "Redo every job, even one whose output is complete and up to date");
  batch->add_flag("--quiet,-q", a.quiet, "No job lines and no progress line");
  batch->add_option("--shard", a.shard, "Run only shard K of N (K/N, 0 <= K < N; jobs assigned by a stable hash of their names); writes summary.shard-K-of-N.json");
  batch->add_flag("--merge", a.merge, "Run nothing: build summary.json from the outputs of every shard; exit 1 listing the unfinished jobs")->excludes("--shard");
  return batch;
}

ehs::BatchReport run_batch_cli(const ehs::Batch& b, const BatchArgs& a) {
  stop_on_signals();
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

int batch_exit_code(const ehs::Batch& b, const ehs::BatchReport& r) {
  if (const int sig = g_signal.load()) return 128 + sig;
  ehs::rethrow_first_error(r);
  int rc = 0;
  for (std::size_t i = 0; i < r.jobs.size(); ++i) {
    const auto& res = r.jobs[i].result;
    if (res && res->tuned.all_diverged.value_or(false)) {
      std::fprintf(stderr, "ehstune: error: %s: every scenario of the tuned point diverged\n", r.jobs[i].file.c_str());
      rc = 1;
    }
  }
  (void)b;
  return rc;
}

int run_batch(const BatchArgs& a) {
#ifdef EHS_WITH_MPI
  if (mpi_parallel()) return run_batch_mpi(a);
#endif
  ehs::Batch b = ehs::load_batch(a.file);  // validates everything before any work
  if (!a.out_dir.empty()) b.out_dir = a.out_dir;
  ehs::check_output_dir(b.out_dir, a.out_dir.empty() ? "out_dir" : "--out-dir");
  const std::string option = a.out_dir.empty() ? "out_dir" : "--out-dir";
  if (a.merge) {
    ehs::Batch summary_only = b;
    summary_only.jobs.clear();
    ehs::check_batch_outputs(summary_only, "summary", option);
    return run_batch_merge(b, a);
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

}  // namespace ehs::cli
