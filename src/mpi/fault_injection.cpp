#include "ehs/mpi/fault_injection.hpp"

#include <csignal>
#include <cstdlib>

namespace ehs::mpi {

FaultInjection FaultInjection::from_environment() {
  auto fault_rank = [](const char* var) {
    const char* v = std::getenv(var);
    return v ? std::atoi(v) : -1;
  };
  FaultInjection f;
  f.kill_rank = fault_rank("EHSTUNE_FAULT_KILL_RANK");
  f.term_rank = fault_rank("EHSTUNE_FAULT_TERM_RANK");
  return f;
}

void FaultInjection::on_task(int rank) const {
  if (kill_rank > 0 && kill_rank == rank) std::raise(SIGKILL);
  if (term_rank > 0 && term_rank == rank) std::raise(SIGTERM);
}

}  // namespace ehs::mpi
