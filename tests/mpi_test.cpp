// `mpirun -n 2 ehstune batch` (the optional MPI build, -DEHS_WITH_MPI=ON): the outputs equal the
// single-process batch byte for byte (timing fields aside); a rank that dies fails the run
// loudly with the list of unfinished jobs, and a rerun finishes them. Skipped, with the reason,
// when this build's ehstune has no MPI or mpirun is not installed (.ci/run builds it with MPI).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_util.hpp"

namespace {

using namespace ehs_test;
namespace fs = std::filesystem;

const fs::path kSource = EHS_SOURCE_DIR;

/// mpirun's path, or "" with `why` set: a build without MPI skips (a failure when EHS_REQUIRE_MPI
/// is set, as .ci/run sets it for its MPI build); a missing mpirun fails under CI in any build,
/// since the install step puts it there (EHS_REQUIRE_CLIENT's rule).
std::string mpi_launcher(std::string* why) {
  const bool required = std::getenv("EHS_REQUIRE_MPI") != nullptr;
  if (in_ci() && find_in_path("mpirun").empty())
    ADD_FAILURE() << "mpirun is not installed (scripts/install-deps.sh: Debian openmpi-bin), and CI is set";
  TempDir t("ehs_mpi");
  const Cli v = run_cli({"--version"}, t.path());
  if (v.out.find("(MPI: ") == std::string::npos) {
    *why = "this ehstune is built without MPI (" + v.out.substr(0, v.out.find('\n')) +
           "); configure with -DEHS_WITH_MPI=ON (Debian libopenmpi-dev openmpi-bin) to run this test";
    if (required) ADD_FAILURE() << "EHS_REQUIRE_MPI is set: " << *why;
    return "";
  }
  const std::string mpirun = find_in_path("mpirun");
  if (mpirun.empty()) *why = "mpirun is not in PATH (Debian openmpi-bin)";
  if (required && mpirun.empty()) ADD_FAILURE() << "EHS_REQUIRE_MPI is set: " << *why;
  return mpirun;
}

/// mpirun -n 2 ehstune ARGS, allowed as root (CI containers) and on a 2-core machine.
Cli mpirun2(const std::string& mpirun, const std::vector<std::string>& args, const fs::path& cwd) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  ::setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
  std::vector<std::string> all{"-n", "2", "--oversubscribe", EHS_CLI};
  all.insert(all.end(), args.begin(), args.end());
  return run_program(mpirun, all, cwd);
}

TEST(Mpi, BatchOnTwoRanksEqualsTheSingleProcessBatch) {
  std::string why;
  const std::string mpirun = mpi_launcher(&why);
  if (mpirun.empty()) GTEST_SKIP() << why;
  TempDir t("ehs_mpi");
  const std::string jobs = (kSource / "configs" / "batch" / "smoke.json").string();
  const Cli single = run_cli({"batch", jobs, "--out-dir", "single", "--quiet"}, t.path());
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const Cli m = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("to run on 2 MPI ranks"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("batch: 4 jobs over 2 ranks"), std::string::npos) << m.err;
  EXPECT_EQ(m.out, "summary: mpi/summary.json\nsummary: mpi/summary.md\n");  // rank 0 alone prints
  const auto a = job_outputs(t.path() / "single"), b = job_outputs(t.path() / "mpi");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (const auto& [name, f] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(bytes_without_timing(f), bytes_without_timing(b.at(name))) << name;
  }
  EXPECT_EQ(bytes_without_timing(t.path() / "single" / "summary.json"), bytes_without_timing(t.path() / "mpi" / "summary.json"));

  // Resume: a second run on 2 ranks skips every job and leaves the outputs as they are.
  const std::string before = slurp(b.begin()->second);
  const Cli again = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 jobs, 0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(b.begin()->second), before);
}

TEST(Mpi, ARankThatDiesFailsLoudlyAndARerunFinishes) {
  std::string why;
  const std::string mpirun = mpi_launcher(&why);
  if (mpirun.empty()) GTEST_SKIP() << why;
  TempDir t("ehs_mpi");
  const std::string jobs = (kSource / "configs" / "batch" / "smoke.json").string();
  ::setenv("EHSTUNE_FAULT_KILL_RANK", "1", 1);  // rank 1 SIGKILLs itself on its first job
  const Cli dead = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ::unsetenv("EHSTUNE_FAULT_KILL_RANK");
  EXPECT_NE(dead.exit_code, 0) << dead.err;
  // Rank 0 names what is left before Open MPI kills it; how far rank 0 itself got varies.
  const auto at = dead.err.find("ehstune: error: " + jobs + ": stopped by signal 15 with ");
  ASSERT_NE(at, std::string::npos) << dead.err;
  EXPECT_NE(dead.err.find("unfinished jobs: ", at), std::string::npos) << dead.err;
  EXPECT_NE(dead.err.find("run the same command again to finish them", at), std::string::npos) << dead.err;
  EXPECT_LT(job_outputs(t.path() / "mpi").size(), 4u);  // rank 1's job never arrived

  const Cli rerun = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const Cli single = run_cli({"batch", jobs, "--out-dir", "single", "--quiet"}, t.path());
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto a = job_outputs(t.path() / "single"), b = job_outputs(t.path() / "mpi");
  ASSERT_EQ(b.size(), 4u);
  for (const auto& [name, f] : a) EXPECT_EQ(bytes_without_timing(f), bytes_without_timing(b.at(name))) << name;
}

TEST(Mpi, SweepOnTwoRanksEqualsTheSingleProcessSweep) {
  std::string why;
  const std::string mpirun = mpi_launcher(&why);
  if (mpirun.empty()) GTEST_SKIP() << why;
  TempDir t("ehs_mpi");
  const std::string cfg = (kSource / "configs" / "paper" / "sm_sat_equal.json").string();
  // 50 samples: blocks of 8 (the smallest), so both ranks get several and the last is partial.
  const std::vector<std::string> args{"sweep", cfg, "--samples", "50", "--range", "plant.kv=±5%", "--range",
                                      "plant.Ps=[6.5e6,7.5e6]", "--seed", "3", "--threads", "1"};
  std::vector<std::string> a1 = args, a2 = args;
  a1.insert(a1.end(), {"--out", "single.json", "--quiet"});
  a2.insert(a2.end(), {"--out", "mpi.json"});
  const Cli single = run_cli(a1, t.path());
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const Cli m = mpirun2(mpirun, a2, t.path());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("2 MPI ranks x 1 thread(s), 7 blocks of 8 samples"), std::string::npos) << m.out;
  const std::string a = slurp(t.path() / "single.json"), b = slurp(t.path() / "mpi.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);  // the sweep document has no timing fields: byte for byte
  EXPECT_EQ(read_json(t.path() / "mpi.json")["samples"], 50);
}

TEST(Mpi, ASignalToOneRankStopsTheRunAndARerunFinishes) {
  std::string why;
  const std::string mpirun = mpi_launcher(&why);
  if (mpirun.empty()) GTEST_SKIP() << why;
  TempDir t("ehs_mpi");
  const std::string jobs = (kSource / "configs" / "batch" / "smoke.json").string();
  ::setenv("EHSTUNE_FAULT_TERM_RANK", "1", 1);  // rank 1 gets a SIGTERM of its own on its first job
  const Cli stopped = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ::unsetenv("EHSTUNE_FAULT_TERM_RANK");
  EXPECT_NE(stopped.exit_code, 0) << stopped.err;
  // As a single-process batch on a signal: no further job starts; rank 1's job is written
  // with "complete": false; rank 0 says what is left.
  EXPECT_NE(stopped.err.find("ehstune: error: " + jobs + ": stopped by a signal to another rank with "), std::string::npos)
      << stopped.err;
  EXPECT_NE(stopped.err.find("(interrupted)"), std::string::npos) << stopped.err;
  const auto st = read_json(t.path() / "mpi" / "summary.json");
  int interrupted = 0, finished = 0;
  for (const auto& e : st) {
    interrupted += e["status"] == "interrupted";
    finished += e["status"] == "done";
  }
  // Rank 1's job, and rank 0's own if it was still running (it stops too, as in one process).
  EXPECT_GE(interrupted, 1) << st.dump(1);
  EXPECT_LE(interrupted, 2) << st.dump(1);
  EXPECT_LT(finished, 4) << st.dump(1);

  const Cli rerun = mpirun2(mpirun, {"batch", jobs, "--out-dir", "mpi"}, t.path());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find("redo "), std::string::npos) << rerun.err;
  const Cli single = run_cli({"batch", jobs, "--out-dir", "single", "--quiet"}, t.path());
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto a = job_outputs(t.path() / "single"), b = job_outputs(t.path() / "mpi");
  ASSERT_EQ(b.size(), 4u);
  for (const auto& [name, f] : a) EXPECT_EQ(bytes_without_timing(f), bytes_without_timing(b.at(name))) << name;
}

TEST(Mpi, OtherCommandsRunAsPlainProcessesUnderALauncher) {
  // Only batch and sweep start MPI: any other command (here under mpirun itself; in practice a
  // dakota-driver forked by Dakota's MPI evaluation servers, which inherits the launcher's
  // environment) runs as one plain process per copy.
  std::string why;
  const std::string mpirun = mpi_launcher(&why);
  if (mpirun.empty()) GTEST_SKIP() << why;
  TempDir t("ehs_mpi");
  const Cli r = mpirun2(mpirun, {"simulate", (kSource / "configs" / "paper" / "sm_sat_equal.json").string()}, t.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::size_t copies = 0;
  for (std::size_t at = r.out.find("\"mse\":0.0015952"); at != std::string::npos; at = r.out.find("\"mse\":0.0015952", at + 1))
    ++copies;
  EXPECT_EQ(copies, 2u) << r.out;
  const Cli merge = mpirun2(mpirun, {"batch", (kSource / "configs" / "batch" / "smoke.json").string(), "--out-dir", "m", "--merge", "--quiet"}, t.path());
  EXPECT_EQ(merge.exit_code, 1) << merge.err;  // nothing to merge yet: each copy lists the 4 jobs
  EXPECT_NE(merge.err.find("4 of 4 jobs are not finished"), std::string::npos) << merge.err;
}

}  // namespace
