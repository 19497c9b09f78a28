#include "ehs/batch/scheduler.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "batch_text.hpp"
#include "ehs/batch/batch_summary.hpp"
#include "ehs/batch/resume.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/tune/methods.hpp"

namespace ehs {

namespace fs = std::filesystem;
using namespace batch_text;

namespace {

/// Jobs of this method may run next to each other (the registry's thread safety).
bool reentrant(const std::string& method) { return method_thread_safety(method) != ThreadSafety::none; }

}  // namespace

void check_out_dir(const std::string& dir) {
  check_output_dir(dir, "out_dir");  // the one check of an output folder (io/input_file.hpp)
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(clip(dir) + ": cannot be written: " + ec.message());
}

void check_batch_outputs(const Batch& b, const std::string& stem, const std::string& option) {
  const fs::path dir(b.out_dir);
  for (const auto& j : b.jobs) check_output_file((dir / (j.name + ".json")).string(), option);
  for (const char* ext : {".json", ".md"}) check_output_file((dir / (stem + ext)).string(), option);
}

Schedule plan_schedule(std::size_t pending_jobs, int cores) {
  Schedule s;
  cores = std::max(1, cores);
  const int j = static_cast<int>(std::min<std::size_t>(std::max<std::size_t>(pending_jobs, 1), INT_MAX));
  s.concurrency = std::min(j, cores);
  s.threads_per_job = std::max(1, cores / s.concurrency);
  return s;
}

TuneResult tune_job(const BatchJob& job, int threads, const std::function<bool(int, double)>& progress) {
  TuneOptions to;
  to.method = job.method;
  to.seed = job.seed;
  to.threads = threads;
  to.starts = job.starts;
  to.stop = job.stop;
  to.progress = progress;
  return tune(job.config, to);
}

std::string record_result(const BatchJob& job, TuneResult r, JobOutcome& out) {
  write_file_atomic(out.file, to_json(r).dump(2) + "\n");
  out.status = r.complete ? JobStatus::done : JobStatus::interrupted;
  std::string line = std::string(r.complete ? "done " : "INTERRUPTED ") + job.name + ": MSE " +
                     g(r.start.metrics.mse) + " -> " + g(r.tuned.metrics.mse) + ", " + std::to_string(r.evaluations) +
                     " evaluations, " + g(r.wall_time_s, 3) + " s -> " + out.file +
                     (r.complete ? "" : " (\"complete\": false)");
  out.result = std::move(r);
  return line;
}

std::string record_failure(const BatchJob& job, const std::string& error, std::exception_ptr e, JobOutcome& out) {
  out.status = JobStatus::failed;
  out.error = error;
  out.error_ptr = e ? e : std::make_exception_ptr(std::runtime_error(error));
  return "FAILED " + job.name + ": " + error;
}

BatchReport run_batch(const Batch& b, const BatchOptions& o) {
  check_out_dir(b.out_dir);
  BatchReport rep;

  std::mutex cb_mu;  // serializes the caller's callbacks
  std::atomic<bool> stopped{false};
  auto log = [&](const std::string& line) {
    if (!o.log) return;
    std::lock_guard<std::mutex> lk(cb_mu);
    try {
      o.log(line);
    } catch (...) {
    }
  };
  auto notify = [&](const BatchProgress& p) -> bool {
    if (stopped.load()) return false;
    if (!o.progress) return true;
    std::lock_guard<std::mutex> lk(cb_mu);
    bool go = false;
    try {
      go = o.progress(p);
    } catch (...) {
    }
    if (!go) stopped.store(true);
    return go;
  };

  // Resume: an output that is complete and matches its job is kept.
  const std::vector<std::size_t> todo = scan_outputs(b, o.force, rep, log);

  // At most one non-re-entrant NLopt job runs at a time: count it once when sizing the team.
  std::size_t runnable = 0;
  bool any_exclusive = false;
  for (std::size_t i : todo) {
    if (reentrant(b.jobs[i].method)) ++runnable;
    else any_exclusive = true;
  }
  runnable += any_exclusive ? 1 : 0;
  const int cores = o.threads > 0 ? o.threads : default_threads();
  rep.schedule = plan_schedule(runnable, cores);
  const Schedule sched = rep.schedule;

  auto run_job = [&](std::size_t i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    try {
      TuneResult r =
          tune_job(job, sched.threads_per_job, [&, i](int evals, double best) { return notify({i, evals, best}); });
      log(record_result(job, std::move(r), out));
    } catch (const std::exception& e) {
      log(record_failure(job, e.what(), std::current_exception(), out));
    } catch (...) {
      log(record_failure(job, "unknown error", std::current_exception(), out));
    }
    BatchProgress fin{i, out.result ? static_cast<int>(out.result->evaluations) : 0, NAN, true};
    if (o.progress) {
      std::lock_guard<std::mutex> lk(cb_mu);
      try {
        o.progress(fin);
      } catch (...) {
      }
    }
  };

  // The queue: file order; a worker takes the first job it may run (a non-re-entrant one only
  // while no other non-re-entrant job runs), or waits for one to finish.
  std::mutex q_mu;
  std::condition_variable q_cv;
  std::vector<char> taken(todo.size(), 0);
  bool exclusive_running = false;
  auto worker = [&] {
    for (;;) {
      std::size_t pick = todo.size();
      bool exclusive = false;
      {
        std::unique_lock<std::mutex> lk(q_mu);
        for (;;) {
          if (stopped.load()) return;
          bool left = false;
          for (std::size_t k = 0; k < todo.size(); ++k) {
            if (taken[k]) continue;
            left = true;
            if (reentrant(b.jobs[todo[k]].method) || !exclusive_running) {
              pick = k;
              break;
            }
          }
          if (pick < todo.size()) break;
          if (!left) return;
          q_cv.wait(lk);
        }
        taken[pick] = 1;
        exclusive = !reentrant(b.jobs[todo[pick]].method);
        if (exclusive) exclusive_running = true;
      }
      const std::size_t i = todo[pick];
      if (notify({i, 0, NAN, false})) run_job(i);
      {
        std::lock_guard<std::mutex> lk(q_mu);
        if (exclusive) exclusive_running = false;
      }
      q_cv.notify_all();
    }
  };
  if (sched.concurrency <= 1 || todo.size() <= 1) {
    worker();
  } else {
    // A job's own parallel regions are nested in the team: allow them when it has threads to use.
    const int saved_levels = omp_get_max_active_levels();
    if (sched.threads_per_job > 1 && saved_levels < 2) omp_set_max_active_levels(2);
#pragma omp parallel num_threads(sched.concurrency)
    worker();
    omp_set_max_active_levels(saved_levels);
  }
  rep.stopped = stopped.load();

  write_summary(b, rep, o.summary_stem);
  return rep;
}


}  // namespace ehs
