#include "ehs/mpi/command.hpp"

#include <cstdio>

namespace ehs::mpi {

int agree(const CommandEnv& env, int code, const std::string& err) {
  const Session& s = env.session;
  const int rank0 = s.broadcast(code);
  const int worst = s.max_over_ranks(code);
  if (code && (s.rank() == 0 || rank0 == 0)) {
    if (s.rank() == 0) std::fprintf(stderr, "ehstune: error: %s\n", err.c_str());
    else std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", s.rank(), err.c_str());
  }
  return worst;
}

FarmReport run_farm(const CommandEnv& env, const std::vector<std::uint64_t>& tasks, FarmHooks hooks) {
  const Session& s = env.session;
  const std::atomic<int>& signal = env.signal;
  hooks.stop = [&signal] { return signal.load() != 0; };
  try {
    return farm(s, tasks, hooks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ehstune: error: [rank %d] %s\n", s.rank(), e.what());
    s.abort(1);
  }
}

int worker_exit_code(const CommandEnv& env) { return env.signal.load() ? 128 + env.signal.load() : 0; }

std::string stop_cause(const CommandEnv& env) {
  return env.signal.load() ? "signal " + std::to_string(env.signal.load()) : "a signal to another rank";
}

std::string per_rank_text(const FarmReport& fr) {
  std::string t;
  for (std::size_t r = 0; r < fr.tasks_per_rank.size(); ++r) t += (r ? ", " : "") + std::to_string(fr.tasks_per_rank[r]);
  return t;
}

}  // namespace ehs::mpi
