// Hostile input, special files and resource limits (README "Limits"): every command, pointed at
// a FIFO with no writer, a character device (a /dev/null-like node made with mknod where the test
// may, else skipped with the reason), a symlink to one, a socket, a folder, /dev/zero,
// /proc/self/mem, a 300 MiB (sparse) file or a 70 000-deep JSON, exits 2 within 10 s with exactly
// one stderr line naming the cause, creates no file or folder and leaves the special file as it
// was. Option values that would overflow or make a NaN are refused with one line; a diverging
// run's trace holds no inf/NaN; a report on a full file system (a small tmpfs, where the test may
// mount one) is exit 3 and leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/io/input_file.hpp"

namespace fs = std::filesystem;

namespace {

using namespace ehs_test;

const fs::path kSource = EHS_SOURCE_DIR;
const fs::path kGood = kSource / "configs" / "paper" / "sm_sat_equal.json";  // has a fuzzy section
constexpr double kHangGuardS = 10.0;  // generous: the box is loaded; this is a hang guard

std::vector<std::string> listing(const fs::path& d) {
  std::vector<std::string> names;
  if (!fs::exists(d)) return names;
  for (const auto& e : fs::recursive_directory_iterator(d)) names.push_back(fs::relative(e.path(), d).string());
  std::sort(names.begin(), names.end());
  return names;
}

/// What a special file is, to see that a run left it alone.
struct Identity {
  bool exists = false;
  mode_t mode = 0;
  dev_t rdev = 0;
  ino_t ino = 0;
  bool operator==(const Identity&) const = default;
};
Identity identity(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return {};
  return {true, st.st_mode, st.st_rdev, st.st_ino};
}

/// A temp folder with the special files beside an empty work/ folder the CLI runs in.
class Hostile : public ::testing::Test {
 protected:
  TempDir tmp{"ehs_hostile"};
  fs::path work = tmp.subdir("work");
  fs::path fifo = tmp.path() / "fifo", dir = tmp.path() / "adir", sock = tmp.path() / "sock";
  fs::path chardev = tmp.path() / "null", link_dev = tmp.path() / "link_to_null", huge = tmp.path() / "huge.json";
  fs::path deep = tmp.path() / "deep.json", jobs = tmp.path() / "jobs.json", params = tmp.path() / "params.in";
  std::string no_chardev;  ///< why there is no character device ("" when there is one)
  int sock_fd = -1;

  void SetUp() override {
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
    fs::create_directories(dir);
    // A /dev/null-like node (major 1, minor 3) in the temp folder: needs CAP_MKNOD.
    if (::mknod(chardev.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0)
      no_chardev = std::string("mknod of a character device not permitted here: ") + std::strerror(errno);
    else
      fs::create_symlink(chardev, link_dev);
    sock_fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", sock.c_str());
    ASSERT_EQ(::bind(sock_fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << sock << ": " << std::strerror(errno);
    {  // 300 MiB, sparse: over the 64 MiB limit without using the disk
      spit(huge, "{}");
      fs::resize_file(huge, std::uintmax_t{300} << 20);
    }
    // 70 000 levels inside a comment of a valid config (this crashed in a recursive copy).
    spit(deep, "{\"controller\": {\"type\": \"fl\"}, \"scenarios\": {\"_comment\": " + std::string(70000, '[') +
                   std::string(70000, ']') + "}}");
    spit(jobs, "{\"configs\": [\"" + kGood.string() + "\"], \"methods\": [\"cobyla\"], \"seeds\": [0], \"max_evals\": 5}");
    spit(params, "1 variables\n3.0e-06 plant.kv\n1 functions\n1 ASV_1:mse\n0 derivative_variables\n0 analysis_components\n");
  }
  void TearDown() override {
    if (sock_fd >= 0) ::close(sock_fd);
  }

  /// Runs the CLI with a hang guard (SIGKILL after kHangGuardS); checks the time.
  Cli run(const std::vector<std::string>& args, double* seconds = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    bool killed = false;
    const Cli r = run_cli(args, work,
                          {.interrupt_when =
                               [&] { return std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(kHangGuardS); },
                           .signal = SIGKILL,
                           .interrupted = &killed});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (seconds) *seconds = s;
    EXPECT_FALSE(killed) << "hung: killed after " << kHangGuardS << " s: ehstune " << testing::PrintToString(args);
    return r;
  }

  /// Exit `code`, exactly one stderr line with the prefix and `fragment`, nothing on stdout, no
  /// file in work/ and the special files as they were.
  void expect_refused(const std::vector<std::string>& args, const std::string& fragment, int code = 2) {
    SCOPED_TRACE("ehstune " + testing::PrintToString(args));
    const std::vector<fs::path> specials{fifo, dir, sock, chardev, link_dev, huge};
    std::vector<Identity> before;
    for (const auto& p : specials) before.push_back(identity(p));
    const Cli r = run(args);
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
    EXPECT_EQ(r.err.rfind("ehstune: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "expected: " << fragment << "\nstderr: " << r.err;
    EXPECT_LT(r.err.size(), 600u) << "a diagnostic this long quotes too much: " << r.err.substr(0, 300);
    EXPECT_EQ(r.out, "") << r.out;
    EXPECT_EQ(listing(work), std::vector<std::string>{}) << "files appeared in the working folder";
    for (std::size_t i = 0; i < specials.size(); ++i) EXPECT_TRUE(identity(specials[i]) == before[i]) << specials[i] << " changed";
    EXPECT_TRUE(fs::is_empty(dir)) << dir << " got files";
  }
};

// --- inputs ---

TEST_F(Hostile, EveryCommandRefusesSpecialInputsAtOnce) {
  const std::string good = kGood.string();
  struct In {
    std::string path, json_fragment, params_fragment;
  };
  std::vector<In> ins{
      {fifo.string(), ": cannot be read: is a FIFO (expected a readable JSON file)", ": cannot be read: is a FIFO"},
      {dir.string(), ": cannot be read: is a directory (expected a readable JSON file)", ": cannot be read: is a directory"},
      {"/dev/zero", "/dev/zero: cannot be read: is a character device", "/dev/zero: cannot be read: is a character device"},
      {"/proc/self/mem", "/proc/self/mem: cannot be read: Input/output error", "/proc/self/mem: cannot be read: Input/output error"},
      {sock.string(), ": cannot be read: No such device or address", ": cannot be read: No such device or address"},
      {huge.string(), "cannot be read: is 314572800 bytes, over the limit of 64 MiB", "over the limit of 16 MiB"},
      {deep.string(), "/scenarios/_comment" , "is JSON"},
  };
  if (no_chardev.empty()) ins.push_back({chardev.string(), ": cannot be read: is a character device", ": cannot be read: is a character device"});
  for (const auto& in : ins) {
    const std::string& f = in.path;
    const std::string frag = in.json_fragment;
    expect_refused({"simulate", f}, frag);
    expect_refused({"simulate", f, "--trace", "t.csv"}, frag);
    expect_refused({f, "--out", "o.json"}, frag);
    expect_refused({"tune", f, "--method", "cobyla", "--out", "sub/o.json"}, frag);
    expect_refused({"table", good, f}, frag);
    expect_refused({"summary", f}, frag);
    expect_refused({"report", f, "--out", "rep"}, frag);
    expect_refused({"export", f, "--format", "fll", "--out", "o.fll"}, frag);
    expect_refused({"batch", f, "--out-dir", "bd"}, frag);
    expect_refused({"sweep", f, "--samples", "8", "--range", "plant.kv=\u00b15%", "--out", "s.json"}, frag);
    expect_refused({"pareto", f, "--method", "cobyla", "--weights", "2", "--out-dir", "pd"}, frag);
    expect_refused({"dakota-driver", "--config", f, "--list"}, frag);
    if (f != deep.string()) expect_refused({"dakota-driver", f, "results.out", "--config", good}, in.params_fragment);
  }
}

TEST_F(Hostile, DeepNestingIsRefusedBeforeTheDomAndDepth64IsFine) {
  // At the limit (64 levels: the root, "scenarios" and 62 arrays) the file parses; one more does not.
  const std::string at = "{\"scenarios\": {\"_c\": " + std::string(62, '[') + std::string(62, ']') + "}}";
  EXPECT_NO_THROW(ehs::parse_json_text(at, "at.json"));
  const std::string over = "{\"scenarios\": {\"_c\": " + std::string(63, '[') + std::string(63, ']') + "}}";
  try {
    ehs::parse_json_text(over, "over.json");
    ADD_FAILURE() << "65 levels accepted";
  } catch (const ehs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("over.json: /scenarios/_c/0/"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nests deeper than 64 arrays and objects"), std::string::npos) << e.what();
  }
  double s = 0;
  const Cli r = run({"simulate", deep.string()}, &s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nests deeper than 64"), std::string::npos) << r.err;
  EXPECT_LT(s, kHangGuardS);
}

TEST_F(Hostile, StrictJsonInLibrary) {
  auto what = [](const std::string& text) {
    try {
      ehs::parse_json_text(text, "x.json");
    } catch (const ehs::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(what(R"({"a": 1, "b": {"c": 1, "c": 2}})"), "x.json: /b/c: duplicate key (expected each key at most once in an object)");
  EXPECT_EQ(what(std::string("{\"a\": 1}\n\0{}", 11)), "x.json:2: /: not valid JSON: a NUL byte at offset 9 (expected UTF-8 text without NUL bytes)");
  EXPECT_NE(what(R"({"a": 0x10})").find("x.json: /a: not valid JSON"), std::string::npos);
  EXPECT_NE(what(R"({"a": 1} {"b": 2})").find("expected end of input"), std::string::npos);
  EXPECT_EQ(what(R"({"a": [1, {"a": 1}], "b": {"a": 2}})"), "accepted") << "the same key in different objects is fine";
}

TEST_F(Hostile, JobsFilesAreStrictToo) {
  const std::string cfg = kGood.string();
  const fs::path j = tmp.path() / "j.json";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{\"configs\": [\"" + cfg + "\"], \"methods\": [\"cobyla\"], \"seeds\": [-1]}", "j.json: /seeds/0: is -1 (expected a non-negative integer)"},
      {"{\"configs\": [\"" + cfg + "\"], \"methods\": [\"cobyla\"], \"max_evals\": null}", "j.json: /max_evals: is null (expected a non-negative integer)"},
      {"{\"configs\": [\"" + cfg + "\"], \"methods\": [\"cobyla\"], \"methods\": [\"bobyqa\"]}", "j.json: /methods: duplicate key"},
      {"{\"configs\": [\"" + fifo.string() + "\"], \"methods\": [\"cobyla\"]}", "fifo is not a file (expected a config file)"},
  };
  for (const auto& [text, fragment] : cases) {
    spit(j, text);
    expect_refused({"batch", j.string(), "--out-dir", "bd"}, fragment);
  }
}

// --- outputs ---

TEST_F(Hostile, BatchOutputNamesThatAreSpecialFilesAreRefusedBeforeAnyWork) {
  // A job output (or the summary) inside --out-dir that is a FIFO is refused at once: no job
  // runs, nothing is written, the FIFO stays.
  const fs::path out = tmp.path() / "batchout";
  fs::create_directories(out);
  const std::string jobs = (kSource / "configs" / "batch" / "smoke.json").string();
  for (const std::string name : {"sm_sat_equal.cobyla.s0.json", "summary.md"}) {
    const fs::path f = out / name;
    ASSERT_EQ(::mkfifo(f.c_str(), 0644), 0) << std::strerror(errno);
    const Cli r = run({"batch", jobs, "--out-dir", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--out-dir: " + f.string() + ": is a FIFO"), std::string::npos) << r.err;
    EXPECT_EQ(listing(out), std::vector<std::string>{name}) << "a job ran or wrote";
    EXPECT_TRUE(fs::is_fifo(f));
    fs::remove(f);
  }
}

TEST_F(Hostile, OutputsNeverReplaceSpecialFilesAndAreCheckedBeforeAnyWork) {
  const std::string good = kGood.string();
  struct Out {
    std::string path, fragment;
  };
  std::vector<Out> outs{
      {fifo.string(), ": is a FIFO (expected a regular file or a new file name"},
      {sock.string(), ": is a socket (expected a regular file or a new file name"},
      {dir.string(), ": is a directory (expected a file name, not a folder)"},
      {"newdir/", ": ends in '/' (expected a file name, not a folder)"},
  };
  if (no_chardev.empty()) {
    outs.push_back({chardev.string(), ": is a character device (expected a regular file or a new file name"});
    outs.push_back({link_dev.string(), ": is a character device (expected a regular file or a new file name"});
  }
  for (const auto& o : outs) {
    expect_refused({"simulate", good, "--trace", o.path}, "--trace: " + o.path + o.fragment);
    expect_refused({"tune", good, "--method", "cobyla", "--max-evals", "5", "--out", o.path}, "--out: " + o.path + o.fragment);
    expect_refused({good, "--max-evals", "5", "--out", o.path}, "--out: " + o.path + o.fragment);
    expect_refused({"sweep", good, "--samples", "8", "--range", "plant.kv=\u00b15%", "--out", o.path}, "--out: " + o.path + o.fragment);
    expect_refused({"export", good, "--format", "fis", "--out", o.path}, "--out: " + o.path + o.fragment);
    expect_refused({"dakota-driver", params.string(), o.path, "--config", good}, "RESULTS: " + o.path + o.fragment);
  }
  // Folders: a regular file, a FIFO or a device is not one.
  const std::string file = (tmp.path() / "plain").string();
  spit(file, "x");
  std::vector<Out> dirs{{file, ": is a regular file (expected a folder or a new folder name)"},
                        {fifo.string(), ": is a FIFO (expected a folder or a new folder name)"}};
  if (no_chardev.empty()) dirs.push_back({link_dev.string(), ": is a character device (expected a folder"});
  for (const auto& d : dirs) {
    expect_refused({"report", good, "--out", d.path}, "--out: " + d.path + d.fragment);
    expect_refused({"batch", jobs.string(), "--out-dir", d.path}, "--out-dir: " + d.path + d.fragment);
    expect_refused({"pareto", good, "--method", "cobyla", "--weights", "2", "--out-dir", d.path}, "--out-dir: " + d.path + d.fragment);
    expect_refused({"tune", good, "--max-evals", "5", "--out", "o.json", "--report", d.path}, "--report: " + d.path + d.fragment);
  }
  EXPECT_EQ(slurp(file), "x");
  if (!no_chardev.empty()) std::cout << "[  SKIPPED ] character-device cases: " << no_chardev << "\n";
}

TEST_F(Hostile, SymlinkToARegularFileIsFollowed) {
  const fs::path target = tmp.path() / "target.csv", link = tmp.path() / "link.csv";
  spit(target, "old");
  fs::create_symlink(target, link);
  const Cli r = run({"simulate", kGood.string(), "--trace", link.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link)) << "the symlink was replaced";
  EXPECT_EQ(slurp(target).rfind("t,x,x_d,e,de,u,v,Ps,", 0), 0u);
}

TEST_F(Hostile, ErrorAtTuningStartLeavesNoFolderBehind) {
  // The bound is below the outermost centre: found when the tuner starts, after --out was checked.
  auto j = read_json(kGood);
  j["tuning"]["bounds"]["max_center_e"] = 1e-9;
  const fs::path cfg = tmp.path() / "tight.json";
  spit(cfg, j.dump());
  expect_refused({"tune", cfg.string(), "--method", "cobyla", "--out", "a/b/o.json"}, "lies beyond the tuning bound");
  // A bound that overflows the search interval names its path, not "NLopt: invalid arguments".
  j["tuning"]["bounds"]["max_center_e"] = 1e308;
  j["tuning"]["symmetry"] = "free";  // the first centre's interval is [-B, 2B - ...]: 2B overflows
  spit(cfg, j.dump());
  expect_refused({"tune", cfg.string(), "--method", "cobyla", "--out", "a/o.json"},
                 "/fuzzy/centers_e: the tuning bound 1e+308 overflows the search interval");
  // Too many centres for the bound: the interval is printed lower bound first.
  j["tuning"]["symmetry"] = "odd";
  j["tuning"]["bounds"]["max_center_e"] = 0.006;
  j["tuning"]["bounds"]["min_gap_fraction"] = 0.49;
  spit(cfg, j.dump());
  const Cli r = run({"tune", cfg.string(), "--method", "cobyla", "--out", "a/o.json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("too many for the tuning bound 0.006"), std::string::npos) << r.err;
  EXPECT_EQ(listing(work), std::vector<std::string>{});
}

// --- options ---

TEST_F(Hostile, OptionValuesAreCheckedWithOneLine) {
  const std::string good = kGood.string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"tune", good, "--threads", "100000"}, "--threads: is 100000 (expected a whole number from 0 to 256)"},
      {{"sweep", good, "--threads", "257"}, "--threads: is 257 (expected a whole number from 0 to 256)"},
      {{"batch", jobs.string(), "--threads", "-1"}, "--threads: is -1 (expected a whole number from 0 to 256)"},
      {{"pareto", good, "-m", "cobyla", "--weights", "2", "--threads", "1e9"}, "--threads: is 1e9 (expected a whole number"},
      {{"dakota-driver", "--config", good, "--threads", "0", "--list"}, "--threads: is 0 (expected a whole number from 1 to 256)"},
      {{"tune", good, "--xtol", "nan"}, "--xtol: is nan (expected a finite number >= 0)"},
      {{"tune", good, "--ftol", "inf"}, "--ftol: is inf (expected a finite number >= 0)"},
      {{"tune", good, "--max-time", "nan"}, "--max-time: is nan (expected a finite number >= 0)"},
      {{good, "--max-time", "-1"}, "--max-time: is -1 (expected a finite number >= 0)"},
      {{"tune", good, "--max-evals", "0"}, "--max-evals: is 0 (expected a whole number from 1 to 2147483647)"},
      {{"tune", good, "--starts", "99999999999"}, "--starts: is 99999999999 (expected a whole number from 1 to 2147483647)"},
      {{"tune", good, "--seed", "-1"}, "--seed: is -1 (expected a whole number from 0 to 18446744073709551615)"},
      {{"sweep", good, "--seed", "18446744073709551616"}, "--seed: is 18446744073709551616 (expected a whole number"},
      {{"sweep", good, "--samples", "0x10"}, "--samples: is 0x10 (expected a whole number from 1 to 1000000)"},
      {{"pareto", good, "-m", "cobyla", "--weights", "1"}, "--weights: is 1 (expected a whole number from 2 to 1000)"},
      {{"pareto", good, "-m", "cobyla", "--weights", "2", "--w-max", "inf"}, "--w-max: is inf (expected a finite number > 0)"},
      {{"tune", good, "--threads", std::string(5000, '9')}, "--threads: is 9999999999"},
      {{"tune", good, "--bogus"}, "The following argument was not expected: --bogus"},
      {{"sweep", good, "--range", "plant.kv=" + std::string(60000, '[') + std::string(60000, ']')}, ": is not [lo, hi] (expected two numbers"},
      {{"sweep", good, "--range", "plant.kv=" + std::string(300, 'x')}, "... (309 bytes): is \"" + std::string(80, 'x') + "... (300 bytes)\""},
      {{"export", good}, "--format is required"},
      {{"sweep", good, "--range", "plant.kv=\u00b10x5%"}, "--range plant.kv=\u00b10x5%: is \"\u00b10x5%\" (expected [lo, hi] or \"\u00b1P%\")"},
  };
  for (const auto& [args, fragment] : cases) expect_refused(args, fragment);
}

// --- numbers: derived quantities, NaN/Inf never in an output ---

TEST_F(Hostile, DivergingTraceEndsAtTheLastFiniteRow) {
  // A huge dead-zone slope makes v infinite before x leaves x_limit: flagged as divergence.
  auto j = read_json(kSource / "configs" / "paper" / "fl.json");
  j["plant"]["dead_zone"] = {{"delta_l", -0.1}, {"delta_r", 1.5}, {"m_l", 1e300}, {"m_r", 1e300}};
  const fs::path cfg = tmp.path() / "dz.json";
  spit(cfg, j.dump());
  const Cli r = run({"simulate", cfg.string(), "--trace", "t.csv"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto m = nlohmann::json::parse(r.out);
  EXPECT_EQ(m.at("diverged"), true);
  const std::string csv = slurp(work / "t.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  std::size_t rows = 0;
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream cells(line);
    std::string c;
    while (std::getline(cells, c, ',')) EXPECT_TRUE(std::isfinite(std::stod(c))) << line;
  }
  EXPECT_GE(rows, 1u);
  EXPECT_LE(static_cast<double>(rows - 1) * 0.002, m.at("diverged_at_s").get<double>() + 1e-12);
  for (const auto& [k, v] : m.items())
    if (v.is_number()) EXPECT_TRUE(std::isfinite(v.get<double>())) << k;
    else EXPECT_FALSE(v.is_null()) << k << " is null (a NaN)";
}

TEST_F(Hostile, TraceLengthIsBoundedBeforeTheRun) {
  auto j = read_json(kSource / "configs" / "paper" / "fl.json");
  j["simulation"]["horizon_s"] = 1e5;  // 5e7 rows of 8 doubles: 3.2 GB
  const fs::path cfg = tmp.path() / "long.json";
  spit(cfg, j.dump());
  double s = 0;
  expect_refused({"simulate", cfg.string(), "--trace", "t.csv"},
                 "long.json: /simulation/horizon_s: is 100000 s, so --trace would write 50000001 rows, over the limit of 1000000", 2);
  expect_refused({"report", cfg.string(), "--out", "rep"},
                 "long.json: /simulation/horizon_s: is 100000 s, so the report's traces would hold 50000001 rows, over the limit of 1000000");
  expect_refused({"tune", cfg.string(), "--out", "o.json", "--report", "rep"},
                 "long.json: /simulation/horizon_s: is 100000 s, so the --report traces would hold 50000001 rows");
  (void)s;
}

TEST_F(Hostile, SupplyFrequencyOverflowIsRefusedByEveryCommand) {
  auto j = read_json(kGood);
  j["plant"]["supply_fluctuation"]["frequency_hz"] = 1e308;
  const fs::path cfg = tmp.path() / "f.json";
  spit(cfg, j.dump());
  const std::string frag = "f.json: /plant/supply_fluctuation/frequency_hz: is 1e+308 Hz, so 2*pi*f*t overflows";
  expect_refused({"simulate", cfg.string()}, frag);
  expect_refused({"tune", cfg.string(), "--out", "o.json"}, frag);
  expect_refused({"sweep", cfg.string(), "--samples", "8", "--range", "plant.kv=\u00b15%", "--out", "s.json"}, frag);
}

TEST_F(Hostile, DakotaValuesAreDecimalAndErrorsCarryTheirLine) {
  const std::string good = kGood.string();
  spit(params, "1 variables\n0x10 plant.kv\n1 functions\n1 ASV_1:mse\n0 derivative_variables\n0 analysis_components\n");
  expect_refused({"dakota-driver", params.string(), "r.out", "--config", good}, "params.in:2: variable \"plant.kv\" is \"0x10\" (expected a finite number)");
  spit(params, "1 variables\ninf plant.kv\n1 functions\n1 ASV_1:mse\n0 derivative_variables\n0 analysis_components\n");
  expect_refused({"dakota-driver", params.string(), "r.out", "--config", good}, "params.in:2: variable \"plant.kv\" is \"inf\"");
  // A value that breaks a derived check (the plant coefficients) is reported at its line.
  spit(params, "2 variables\n7e6 plant.Ps\n1e-320 plant.Mt\n1 functions\n1 ASV_1:mse\n0 derivative_variables\n0 analysis_components\n");
  expect_refused({"dakota-driver", params.string(), "r.out", "--config", good}, "params.in:2: variables \"plant.Ps\" (line 2), \"plant.Mt\" (line 3) give /plant: the derived model coefficients are not all finite");
  spit(params, "1 variables\n-1 plant.supply_fluctuation.seed\n1 functions\n1 ASV_1:mse\n0 derivative_variables\n0 analysis_components\n");
  expect_refused({"dakota-driver", params.string(), "r.out", "--config", good}, "params.in:2: variable \"plant.supply_fluctuation.seed\" is -1 (expected a whole number >= 0");
}

// --- disk full ---

/// A 192 KiB tmpfs under the temp folder, unmounted on destruction ("" reason when mounted).
struct SmallFs {
  fs::path dir;
  std::string why_not;
  explicit SmallFs(const fs::path& d) : dir(d) {
    fs::create_directories(dir);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=192k") != 0)
      why_not = std::string("mounting a small tmpfs is not permitted here: ") + std::strerror(errno);
  }
  ~SmallFs() {
    if (why_not.empty()) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

TEST_F(Hostile, ReportOnAFullDiskIsExit3AndLeavesNothing) {
  SmallFs small(tmp.path() / "small");
  if (!small.why_not.empty()) GTEST_SKIP() << small.why_not;
  const fs::path out = small.dir / "rep";
  const Cli r = run({"report", kGood.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("rep: cannot be written: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(listing(small.dir), std::vector<std::string>{}) << "a partial report was left behind";
  // The trace too: exit 3, nothing left (not even the folders made for it).
  const Cli t = run({"simulate", kGood.string(), "--trace", (small.dir / "a" / "b" / "t.csv").string()});
  EXPECT_EQ(t.exit_code, 3) << t.err;
  EXPECT_NE(t.err.find("No space left on device"), std::string::npos) << t.err;
  EXPECT_EQ(listing(small.dir), std::vector<std::string>{});
}

}  // namespace
