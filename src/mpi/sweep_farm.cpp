#include "ehs/mpi/sweep_farm.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <exception>

#include "ehs/mpi/message.hpp"

namespace ehs::mpi {

std::size_t sweep_block_size(std::size_t samples, int ranks) {
  const std::size_t r = static_cast<std::size_t>(std::max(1, ranks));
  const std::size_t block = (samples + r * 8 - 1) / (r * 8);
  return std::clamp<std::size_t>((block + 7) / 8 * 8, 8, 512);
}

SweepFarmOutcome run_sweep_farm(const CommandEnv& env, const SweepFarmArgs& a) {
  const Session& s = env.session;
  SweepFarmOutcome res;
  ehs::SweepPlan& plan = res.plan;
  std::string& out = res.out;
  const int rc = agree_on_setup(env, [&] {
    plan = ehs::plan_sweep(a.config, a.options);
    if (s.rank() == 0) out = a.output();
  });
  if (rc) {
    res.exit_code = rc;
    return res;
  }
  const int threads = a.threads > 0 ? a.threads : threads_per_rank(s);
  const std::size_t n = plan.samples;
  const std::size_t block = sweep_block_size(n, s.size());
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::uint64_t> tasks;
  if (s.rank() == 0)
    for (std::size_t t = 0; t < blocks; ++t) tasks.push_back(t);
  std::vector<ehs::Metrics>& ms = res.metrics;
  ms.resize(s.rank() == 0 ? n : 0);
  std::size_t received = 0;
  const auto t0 = std::chrono::steady_clock::now();
  FarmHooks hooks;
  hooks.work = [&](std::uint64_t t) {
    const std::size_t begin = t * block, end = std::min(n, begin + block);
    SweepBlockMessage m;
    m.metrics.resize(end - begin);
    std::size_t done = 0;
    try {
      done = ehs::evaluate_sweep(plan, begin, end, threads, m.metrics.data(), [&](std::size_t) { return env.signal.load() == 0; });
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", s.rank(), e.what());
      done = 0;
    }
    m.metrics.resize(done);
    return m.encode();
  };
  hooks.on_result = [&](std::uint64_t t, int, std::string&& msg) {
    const std::size_t begin = t * block, want = std::min(n, begin + block) - begin;
    SweepBlockMessage m;
    try {
      m = SweepBlockMessage::decode(msg, want);
    } catch (const MessageError&) {
      return;  // a block that does not decode counts as not received: the sweep fails below
    }
    if (!m.metrics.empty()) std::copy(m.metrics.begin(), m.metrics.end(), ms.begin() + static_cast<std::ptrdiff_t>(begin));
    if (m.metrics.size() == want) received += want;
  };
  hooks.on_stop = [&] {  // at once: a dead rank never reports
    std::fprintf(stderr, "ehstune: error: %s: sweep stopped by %s after %zu of %zu samples; nothing written\n",
                 a.config.c_str(), stop_cause(env).c_str(), received, n);
    std::fflush(stderr);
  };
  const FarmReport fr = run_farm(env, tasks, hooks);
  if (s.rank() != 0) {
    res.exit_code = worker_exit_code(env);
    return res;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (fr.stopped || received < n) {
    if (!fr.stopped) {
      std::fprintf(stderr, "ehstune: error: %s: sweep got %zu of %zu samples (a rank failed: see above); nothing written\n",
                   a.config.c_str(), received, n);
    }
    res.exit_code = env.signal.load() ? 128 + env.signal.load() : 1;
    return res;
  }
  char head[160];
  std::snprintf(head, sizeof head, "%.2f s, %d MPI ranks x %d thread(s), %zu blocks of %zu samples", wall, s.size(), threads,
                blocks, block);
  res.how = std::string(head) + ", blocks per rank: " + per_rank_text(fr);
  res.judge = true;
  return res;
}

}  // namespace ehs::mpi
