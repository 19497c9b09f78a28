#include "cli_common.hpp"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/config/run_config.hpp"

namespace ehs::cli {

using ehs::Config;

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

CLI::Validator threads_check(bool zero_ok) { return whole_in(zero_ok ? 0 : 1, ehs::kMaxThreads); }

const CLI::Validator& seed_check() {
  static const CLI::Validator check = whole_in(0, std::numeric_limits<std::uint64_t>::max());
  return check;
}

std::atomic<int> g_signal{0};

namespace {
extern "C" void on_signal(int sig) { g_signal.store(sig); }
}  // namespace

void stop_on_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void probe_writable(const std::string& path, const std::string& option) { ehs::check_output_file(path, option); }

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
    throw ehs::ConfigError(file + ": " + (is_result ? "/config" : "") + "/simulation/horizon_s: is " + ehs::format_g(c.spec.sim.horizon_s, 12) +
                           " s, so " + what + " would hold " + std::to_string(rows) + " rows, over the limit of " +
                           std::to_string(ehs::kMaxTraceRows) + " (expected a shorter horizon_s)");
}

#ifdef EHS_WITH_MPI
std::unique_ptr<ehs::mpi::Session> g_mpi;

bool mpi_parallel() { return g_mpi && g_mpi->size() > 1; }

ehs::mpi::CommandEnv mpi_env() { return {*g_mpi, g_signal, stop_on_signals}; }
#endif

}  // namespace ehs::cli
