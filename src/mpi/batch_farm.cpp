#include "ehs/mpi/batch_farm.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/mpi/fault_injection.hpp"
#include "ehs/mpi/message.hpp"

namespace ehs::mpi {

namespace {

/// A finished job as a message: the tuned JSON, or the error (its class kept for the exit code).
std::string run_job(const ehs::BatchJob& job, int threads, const std::atomic<int>& signal, const std::atomic<bool>& run_stopped) {
  using Status = JobResultMessage::Status;
  try {
    const ehs::TuneResult r =
        ehs::tune_job(job, threads, [&](int, double) { return signal.load() == 0 && !run_stopped.load(); });
    return JobResultMessage{Status::done, ehs::to_json(r).dump()}.encode();
  } catch (const ehs::ConfigError& e) {
    return JobResultMessage{Status::config_error, e.what()}.encode();
  } catch (const ehs::OutputError& e) {
    return JobResultMessage{Status::output_error, e.what()}.encode();
  } catch (const std::exception& e) {
    return JobResultMessage{Status::error, e.what()}.encode();
  } catch (...) {
    return JobResultMessage{Status::error, "unknown error"}.encode();
  }
}

}  // namespace

BatchFarmOutcome run_batch_farm(const CommandEnv& env, const BatchFarmArgs& a) {
  const Session& s = env.session;
  BatchFarmOutcome res;
  ehs::Batch b;
  std::string stem = "summary";
  const int rc = agree_on_setup(env, [&] {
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
  if (rc) {
    res.exit_code = rc;
    return res;
  }
  const int threads = a.threads > 0 ? a.threads : threads_per_rank(s);
  auto log = [&](const std::string& line) {
    if (!a.quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  ehs::BatchReport rep;
  std::vector<std::uint64_t> tasks;
  if (s.rank() == 0) {
    for (const std::size_t i : ehs::scan_outputs(b, a.force, rep, log)) tasks.push_back(i);
    rep.schedule = {s.size(), threads};
    log("batch: " + std::to_string(b.jobs.size()) + " jobs, " + std::to_string(tasks.size()) + " to run on " +
        std::to_string(s.size()) + " MPI ranks (" + Session::library_version() + "), rank 0: " +
        std::to_string(threads) + " thread(s) per job");
  }
  FarmHooks hooks;
  const FaultInjection faults = FaultInjection::from_environment();  // the tests' (tests/mpi_test.cpp)
  std::atomic<bool> run_stopped{false};  // rank 0: the farm stopped (any rank's signal): stop rank 0's own job too
  hooks.work = [&](std::uint64_t t) {
    faults.on_task(s.rank());
    return run_job(b.jobs[t], threads, env.signal, run_stopped);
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
    const std::string at = " [rank " + std::to_string(rank) + "]";
    JobResultMessage m;
    try {
      m = JobResultMessage::decode(msg);
    } catch (const MessageError& e) {
      log(ehs::record_failure(job, e.what(), std::make_exception_ptr(std::runtime_error(e.what())), out) + at);
      return;
    }
    using Status = JobResultMessage::Status;
    if (m.status == Status::done) {
      try {
        log(ehs::record_result(job, ehs::tune_result_from_json(nlohmann::json::parse(m.text), out.file), out) + at);
      } catch (const std::exception& e) {
        log(ehs::record_failure(job, e.what(), std::current_exception(), out) + at);
      }
      return;
    }
    std::exception_ptr ep = m.status == Status::config_error   ? std::make_exception_ptr(ehs::ConfigError(m.text))
                            : m.status == Status::output_error ? std::make_exception_ptr(ehs::OutputError(m.text))
                                                               : std::make_exception_ptr(std::runtime_error(m.text));
    log(ehs::record_failure(job, m.text, ep, out) + at);
  };
  // What is left, said at once when the run stops (a dead rank never reports, and Open MPI
  // SIGKILLs rank 0 1 s after its SIGTERM), and again at the end if it changed.
  std::string said;
  auto say_left = [&] {
    const auto left = ehs::unfinished_jobs(rep);
    if (left.empty()) return;
    const std::string line = "ehstune: error: " + a.file + ": stopped by " + stop_cause(env) + " with " + std::to_string(left.size()) +
                             " unfinished jobs: " + ehs::unfinished_list(b, rep, left) + "; run the same command again to finish them\n";
    if (line == said) return;
    said = line;
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
  };
  hooks.on_stop = [&] {
    run_stopped.store(true);
    say_left();
    try {
      ehs::write_summary(b, rep, stem);
    } catch (const std::exception&) {
      // the final write reports it
    }
  };
  const FarmReport fr = run_farm(env, tasks, hooks);
  if (s.rank() != 0) {
    res.exit_code = worker_exit_code(env);
    return res;
  }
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
  res.judge = true;
  res.batch = std::move(b);
  res.report = std::move(rep);
  res.stopped = fr.stopped;
  return res;
}

}  // namespace ehs::mpi
