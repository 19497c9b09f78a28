#include "ehs/mpi/farm.hpp"

#include <mpi.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include "ehs/mpi/message.hpp"

namespace ehs::mpi {

namespace {

/// Every farm message travels with this tag; its first byte says what it is (ehs/mpi/message.hpp).
constexpr int kFarmTag = 1;

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char msg[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, msg, &len);
  throw std::runtime_error(std::string("MPI: ") + what + ": " + std::string(msg, static_cast<std::size_t>(len)));
}

void send_bytes(const std::string& buf, int dest) {
  if (buf.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a message of " + std::to_string(buf.size()) + " bytes is over 2 GiB");
  check(MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, dest, kFarmTag, MPI_COMM_WORLD), "MPI_Send");
}

/// Receives the message `st` describes (from MPI_Probe/Iprobe).
std::string recv_bytes(MPI_Status st) {
  int n = 0;
  check(MPI_Get_count(&st, MPI_BYTE, &n), "MPI_Get_count");
  std::string buf(static_cast<std::size_t>(n), '\0');
  check(MPI_Recv(buf.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return buf;
}

/// Runs hooks.work without letting an exception escape (rank 0's thread would std::terminate).
std::string run_work(const FarmHooks& hooks, std::uint64_t t) {
  try {
    return hooks.work(t);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ehstune: error: task %llu: %s\n", static_cast<unsigned long long>(t), e.what());
  } catch (...) {
    std::fprintf(stderr, "ehstune: error: task %llu: unknown error\n", static_cast<unsigned long long>(t));
  }
  return std::string();
}

void worker_loop(const FarmHooks& hooks) {
  send_bytes(ReadyMessage{}.encode(), 0);
  for (;;) {
    MPI_Status st;
    check(MPI_Probe(0, kFarmTag, MPI_COMM_WORLD, &st), "MPI_Probe");
    const std::string msg = recv_bytes(st);
    if (kind_of(msg) == MessageKind::stop) {
      StopMessage::decode(msg);
      return;
    }
    ResultMessage out;
    out.task = TaskMessage::decode(msg).task;
    out.payload = run_work(hooks, out.task);
    // A rank that got a signal itself says so with its result: the whole run stops, as a
    // single-process batch stops on a signal (no further task starts anywhere).
    out.leaving = hooks.stop && hooks.stop();
    send_bytes(out.encode(), 0);
  }
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

Session::Session(int* argc, char*** argv) {
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: the library offers no MPI_THREAD_FUNNELED (rank 0 runs jobs in a second thread)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node) == MPI_SUCCESS) {
    MPI_Comm_size(node, &local_size_);
    MPI_Comm_free(&node);
  }
}

Session::~Session() { MPI_Finalize(); }

std::string Session::library_version() {
  char v[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(v, &len);
  std::string s(v, static_cast<std::size_t>(len));
  if (const auto nl = s.find_first_of(",\n"); nl != std::string::npos) s.resize(nl);
  return s;
}

void Session::barrier() const { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

int Session::max_over_ranks(int v) const {
  int out = v;
  check(MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

int Session::broadcast(int v) const {
  check(MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return v;
}

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

int threads_per_rank(const Session& s) {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int share = std::max(1, hw / std::max(1, s.local_size()));  // this rank's share of the node
  int mask = hw;
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) mask = CPU_COUNT(&set);
  // Bound to a core or to PE=k cores: the mask. Bound to a socket that several ranks share, or
  // not bound: no more than the node's cores divided among its ranks.
  return std::max(1, std::min(mask, share));
}

FarmReport farm(const Session& s, const std::vector<std::uint64_t>& tasks, const FarmHooks& hooks) {
  FarmReport rep;
  if (s.rank() != 0) {
    worker_loop(hooks);
    return rep;
  }
  rep.tasks_per_rank.assign(static_cast<std::size_t>(s.size()), 0);

  // Shared with rank 0's worker thread; held by a shared_ptr so that a thread left running when
  // rank 0 gives up (an exception, then MPI_Abort) never touches a dead stack frame.
  struct Shared {
    std::mutex mu;  // guards queue and inbox
    std::deque<std::uint64_t> queue;
    std::deque<std::pair<std::uint64_t, std::string>> inbox;
    std::atomic<bool> local_running{true};
  };
  const auto sh = std::make_shared<Shared>();
  sh->queue.assign(tasks.begin(), tasks.end());
  std::mutex& mu = sh->mu;
  auto& queue = sh->queue;
  auto& inbox = sh->inbox;
  auto& local_running = sh->local_running;
  auto take = [&](std::uint64_t* t) {
    std::lock_guard<std::mutex> lk(mu);
    if (queue.empty()) return false;
    *t = queue.front();
    queue.pop_front();
    return true;
  };
  // Rank 0's own worker: takes from the same queue as the other ranks.
  std::thread local([sh, &hooks] {
    for (;;) {
      std::uint64_t t;
      {
        std::lock_guard<std::mutex> lk(sh->mu);
        if (sh->queue.empty()) break;
        t = sh->queue.front();
        sh->queue.pop_front();
      }
      std::string p = run_work(hooks, t);
      std::lock_guard<std::mutex> lk(sh->mu);
      sh->inbox.emplace_back(t, std::move(p));
    }
    sh->local_running.store(false);
  });

  std::set<std::uint64_t> reported;
  int active = s.size() - 1;  // ranks not yet told to stop
  auto inbox_empty = [&] {
    std::lock_guard<std::mutex> lk(mu);
    return inbox.empty();
  };
  auto stop_all = [&] {
    if (rep.stopped) return;
    rep.stopped = true;
    {
      std::lock_guard<std::mutex> lk(mu);
      queue.clear();
    }
    if (hooks.on_stop) hooks.on_stop();
  };
  try {
    // After a stop this goes on until every running task has reported: a rank that died never
    // does, and then the launcher ends the job (Open MPI: SIGTERM, SIGKILL 1 s later), after
    // on_stop has told the user what is left.
    while (active > 0 || local_running.load() || !inbox_empty()) {
      bool did = false;
      if (!rep.stopped && hooks.stop && hooks.stop()) stop_all();
      if (active > 0) {
        int flag = 0;
        MPI_Status st;
        check(MPI_Iprobe(MPI_ANY_SOURCE, kFarmTag, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
        if (flag) {
          did = true;
          const int src = st.MPI_SOURCE;
          const std::string msg = recv_bytes(st);
          try {
            if (kind_of(msg) == MessageKind::ready) {
              ReadyMessage::decode(msg);
            } else {
              ResultMessage r = ResultMessage::decode(msg);
              reported.insert(r.task);
              ++rep.tasks_per_rank[static_cast<std::size_t>(src)];
              if (hooks.on_result) hooks.on_result(r.task, src, std::move(r.payload));
              if (r.leaving) stop_all();
            }
          } catch (const MessageError& e) {
            throw std::runtime_error(std::string(e.what()) + " from rank " + std::to_string(src));
          }
          std::uint64_t t;
          if (take(&t)) {
            send_bytes(TaskMessage{t}.encode(), src);
          } else {
            send_bytes(StopMessage{}.encode(), src);
            --active;
          }
        }
      }
      std::deque<std::pair<std::uint64_t, std::string>> mine;
      {
        std::lock_guard<std::mutex> lk(mu);
        mine.swap(inbox);
      }
      for (auto& [t, p] : mine) {
        did = true;
        reported.insert(t);
        ++rep.tasks_per_rank[0];
        if (hooks.on_result) hooks.on_result(t, 0, std::move(p));
      }
      if (!did) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  } catch (...) {
    // Rank 0 cannot go on (an MPI error, on_result throwing): the caller aborts the job; the
    // worker thread's task would only delay that, so it is left to MPI_Abort.
    {
      std::lock_guard<std::mutex> lk(mu);
      queue.clear();
    }
    local.detach();
    throw;
  }
  local.join();
  for (const auto t : tasks)
    if (!reported.count(t)) rep.unfinished.push_back(t);
  return rep;
}

}  // namespace ehs::mpi
