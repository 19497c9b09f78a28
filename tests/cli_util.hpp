#pragma once
// Shared by the tests that run programs (the ehstune CLI, mpirun): temporary folders, file
// helpers, and a fork/exec runner that captures stdout and stderr. Header-only.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;  // the process environment (POSIX), copied for the child by run_program

namespace ehs_test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

/// A fresh folder under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "ehs_test") {
    std::string tmpl = (fs::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error(std::string("mkdtemp: ") + std::strerror(errno));
    root_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return root_; }
  /// `path() / name`, created if missing: a working folder for run_program, whose captured
  /// stdout/stderr then land beside it (in `path()`), not in it.
  fs::path subdir(const std::string& name) const {
    fs::create_directories(root_ / name);
    return root_ / name;
  }

 private:
  fs::path root_;
};

struct Cli {
  int exit_code = -1;  ///< exit status, or -signal
  std::string out, err;
};

/// What run_program can do besides running the program plainly (all off by default). Every
/// member has a default, so designated initializers may name any of them: {.signal = SIGTERM}.
struct RunOptions {
  /// The child's environment: the test's, with each of these set to its value, or removed
  /// where the value is std::nullopt.
  std::map<std::string, std::optional<std::string>> env = {};
  /// When set, polled every 5 ms while the program runs; once it returns true, `signal` is sent
  /// (once).
  std::function<bool()> interrupt_when = {};
  int signal = SIGINT;
  bool* interrupted = nullptr;  ///< when set, receives whether the signal was sent
};

/// fork/exec `exe args...` in `cwd` (no shell), stdout/stderr to files beside `cwd`, read back
/// and removed when the program has ended.
inline Cli run_program(const std::string& exe, const std::vector<std::string>& args, const fs::path& cwd,
                       const RunOptions& options = {}) {
  const std::string out_file = (cwd.parent_path() / (cwd.filename().string() + ".stdout")).string();
  const std::string err_file = (cwd.parent_path() / (cwd.filename().string() + ".stderr")).string();
  const std::string dir = cwd.string();
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The environment is built here: the child calls only async-signal-safe functions until exec.
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string var = *e;
    if (!options.env.count(var.substr(0, var.find('=')))) env.push_back(var);
  }
  for (const auto& [name, value] : options.env)
    if (value) env.push_back(name + "=" + *value);
  std::vector<char*> envp;
  for (auto& v : env) envp.push_back(v.data());
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || ::chdir(dir.c_str()) != 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0) ::_exit(126);
    ::close(o);
    ::close(e);
    ::execve(exe.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  bool sent = false;
  if (options.interrupt_when) {
    for (;;) {
      const pid_t w = ::waitpid(pid, &status, WNOHANG);
      if (w == pid) break;
      if (!sent && options.interrupt_when()) {
        ::kill(pid, options.signal);
        sent = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  } else {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (options.interrupted) *options.interrupted = sent;
  Cli r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return r;
}

/// A command line split into words the way sh splits a simple one: blanks separate words, and
/// '...' quotes blanks (and anything else but ') into a word. No other shell syntax.
inline std::vector<std::string> split_args(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false, quoted = false;
  for (const char ch : line) {
    if (quoted) {
      if (ch == '\'') quoted = false;
      else word += ch;
    } else if (ch == '\'') {
      quoted = in_word = true;
    } else if (ch == ' ' || ch == '\t') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += ch;
      in_word = true;
    }
  }
  if (quoted) throw std::invalid_argument("split_args: unclosed quote in " + line);
  if (in_word) words.push_back(word);
  return words;
}

#ifdef EHS_CLI
/// Runs the ehstune binary of this build.
inline Cli run_cli(const std::vector<std::string>& args, const fs::path& cwd, const RunOptions& options = {}) {
  return run_program(EHS_CLI, args, cwd, options);
}

/// run_cli with the arguments written as one command line (split_args: "sweep fl.json --range 'plant.kv=±5%'").
inline Cli run_cli_line(const std::string& args, const fs::path& cwd, const RunOptions& options = {}) {
  return run_cli(split_args(args), cwd, options);
}
#endif

/// `name` looked up in PATH ("" when absent).
inline std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

/// Job outputs (not summaries/pareto, not hidden) in `dir`, by name.
inline std::map<std::string, fs::path> job_outputs(const fs::path& dir) {
  std::map<std::string, fs::path> m;
  if (!fs::exists(dir)) return m;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.empty() || n[0] == '.' || e.path().extension() != ".json") continue;
    if (n.rfind("summary", 0) == 0 || n == "pareto.json") continue;
    m[e.path().stem().string()] = e.path();
  }
  return m;
}

/// The document without its timing fields ("wall_time_s", and "threads", which follows the schedule).
inline nlohmann::json without_timing(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("wall_time_s");
    j.erase("threads");
    for (auto& [k, v] : j.items()) v = without_timing(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_timing(v);
  }
  return j;
}

/// The file's bytes without the lines that carry a timing field (for byte-for-byte comparisons
/// of pretty-printed JSON, where every member is on its own line).
inline std::string bytes_without_timing(const fs::path& p) {
  std::stringstream in(slurp(p));
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find("\"wall_time_s\":") != std::string::npos || line.find("\"threads\":") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

/// True when the CI variable is set (and not "false" or "0"): a missing client is then a
/// failure, not a skip.
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && *ci && std::string(ci) != "false" && std::string(ci) != "0";
}

/// In a test body: when `found` is false, the client program `what` is missing; outside CI the
/// test is skipped with the reason, under CI it fails, so that a broken install step cannot pass
/// as a skipped test (docs/testing.md). Every test that runs a client (cc, octave, fuzzylite,
/// mpirun) checks it this way.
#define EHS_REQUIRE_CLIENT(found, what)                                                               \
  do {                                                                                                \
    if (!(found)) {                                                                                   \
      if (::ehs_test::in_ci()) FAIL() << (what) << " is not installed (scripts/install-deps.sh), and CI is set"; \
      GTEST_SKIP() << (what) << " is not installed (scripts/install-deps.sh installs it)";            \
    }                                                                                                 \
  } while (0)

/// The strict C flags every generated C file is compiled with in the tests.
inline const std::vector<std::string> kCFlags = {"-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic",
                                                 "-ffp-contract=off", "-O2"};

}  // namespace ehs_test
