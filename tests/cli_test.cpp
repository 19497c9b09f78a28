// The ehstune command line end to end: tune -> tuned JSON -> simulate, output rules, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using CliRun = ehs_test::Cli;  // (`Cli` is the fixture here)
using ehs_test::run_cli_line;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(std::string(EHS_SOURCE_DIR) + "/configs/paper/sm_sat_equal.json", dir_ / "sm.json");
  }
  ehs_test::TempDir tmp_{"ehs_cli"};
  const fs::path& dir_ = tmp_.path();
};

TEST_F(Cli, TunedJsonReplaysBitForBit) {
  const CliRun t = run_cli_line("--method cobyla sm.json --out tuned.json --max-evals 25", dir_);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.err.find("cobyla: done"), std::string::npos) << t.err;  // the final summary line
  std::ifstream in(dir_ / "tuned.json");
  const auto doc = nlohmann::json::parse(in);
  const CliRun s = run_cli_line("simulate tuned.json", dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto m = nlohmann::json::parse(s.out);
  EXPECT_EQ(m["mse"].get<double>(), doc["tuned"]["metrics"]["mse"].get<double>());
  EXPECT_EQ(m["chattering"].get<double>(), doc["tuned"]["metrics"]["chattering"].get<double>());
  EXPECT_EQ(doc["config"]["fuzzy"]["rules"], "paired");
  EXPECT_TRUE(doc["complete"].get<bool>());
  EXPECT_EQ(doc["evaluations"].get<int>(), 25);
  // Nothing but the result in the folder: no temporary files left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST_F(Cli, TuneIsTheDefaultCommandAndTuneSubcommandIsTheSame) {
  const CliRun a = run_cli_line("--method neldermead sm.json --out a.json --max-evals 10 --quiet", dir_);
  const CliRun b = run_cli_line("tune --method neldermead sm.json --out b.json --max-evals 10 --quiet", dir_);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.err, "");  // --quiet: not even the summary
  std::ifstream ia(dir_ / "a.json"), ib(dir_ / "b.json");
  auto ja = nlohmann::json::parse(ia), jb = nlohmann::json::parse(ib);
  EXPECT_EQ(ja["config"], jb["config"]);
  EXPECT_EQ(ja["history"], jb["history"]);
}

TEST_F(Cli, DefaultOutputIsNotOverwrittenWithoutForce) {
  ASSERT_EQ(run_cli_line("--method cobyla sm.json --max-evals 5 --quiet", dir_).exit_code, 0);
  const fs::path out = dir_ / "results" / "sm.cobyla.json";
  ASSERT_TRUE(fs::exists(out));
  const auto before = fs::last_write_time(out);
  const CliRun again = run_cli_line("--method cobyla sm.json --max-evals 5 --quiet", dir_);
  EXPECT_EQ(again.exit_code, 3);
  EXPECT_NE(again.err.find("results/sm.cobyla.json: exists"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(out), before);
  EXPECT_EQ(run_cli_line("--method cobyla sm.json --max-evals 5 --quiet --force", dir_).exit_code, 0);
}

TEST_F(Cli, UnknownMethodIsOneLineWithSuggestionAndNoOutput) {
  const CliRun r = run_cli_line("--method cobila sm.json --out x.json", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "ehstune: error: --method: is \"cobila\" (expected a method of `ehstune methods`); did you mean \"cobyla\"?\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.json"));
}

TEST_F(Cli, MethodsListsEveryMethodOnOneLine) {
  const CliRun r = run_cli_line("methods", dir_);
  ASSERT_EQ(r.exit_code, 0);
  for (const char* m : {"cobyla", "bobyqa", "newuoa", "neldermead", "sbplx", "praxis", "direct-l", "crs2", "isres", "esch",
                        "mlsl", "ceres-lm", "ceres-dogleg", "ceres-lm-numeric"})
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + m + " "), std::string::npos) << m;
}

TEST_F(Cli, UnwritableOutputIsAnErrorBeforeAnyWorkAndLeavesNothing) {
  // The parent of the output is a regular file: no folder can be made there.
  const CliRun r = run_cli_line("--method cobyla sm.json --out sm.json/out.json --max-evals 5", dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("ehstune: error: sm.json/out.json: cannot be written"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // only sm.json, untouched
  const CliRun t = run_cli_line("simulate sm.json --trace sm.json/trace.csv", dir_);
  EXPECT_EQ(t.exit_code, 3);
}

class CliSignal : public Cli, public ::testing::WithParamInterface<int> {};

TEST_P(CliSignal, WritesTheBestSoFarFlaggedIncomplete) {
  // Long budget; interrupt after the first second.
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = run_cli_line("--method cobyla sm.json --out i.json --max-evals 100000 --xtol 0 --ftol 0 --quiet", dir_,
                                {.interrupt_when = [&] { return std::chrono::steady_clock::now() - start >= std::chrono::seconds(1); },
                                 .signal = GetParam()});
  ASSERT_GE(r.exit_code, 0) << "ended by signal " << -r.exit_code;  // exited, not killed
  EXPECT_EQ(r.exit_code, 128 + GetParam());  // 130 for SIGINT, 143 for SIGTERM
  std::ifstream in(dir_ / "i.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_FALSE(doc["complete"].get<bool>());
  EXPECT_GT(doc["evaluations"].get<int>(), 0);
  EXPECT_TRUE(doc["tuned"]["metrics"]["mse"].is_number());
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, CliSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return info.param == SIGINT ? std::string("SIGINT") : std::string("SIGTERM"); });

}  // namespace
