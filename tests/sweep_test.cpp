// Monte-Carlo sweep: percentiles, plan validation, determinism across threads and chunking,
// equality with `simulate`, the document, and `ehstune sweep` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ehs_test;

// ---- statistics ------------------------------------------------------------------------------

TEST(SweepStats, PercentilesAreRType7) {
  // Hand-computed: x = 1..10, h = 9p, Q = x[floor h] + frac(h)·(x[floor h + 1] − x[floor h]).
  const ehs::SampleStats s = ehs::describe({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
  EXPECT_EQ(s.n, 10u);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(82.5 / 9.0));  // sample std: sum of squared deviations 82.5, n − 1 = 9
  EXPECT_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.p5, 1.45);   // h = 0.45
  EXPECT_DOUBLE_EQ(s.p25, 3.25);  // h = 2.25
  EXPECT_DOUBLE_EQ(s.p50, 5.5);   // h = 4.5
  EXPECT_DOUBLE_EQ(s.p75, 7.75);  // h = 6.75
  EXPECT_DOUBLE_EQ(s.p95, 9.55);  // h = 8.55
  EXPECT_DOUBLE_EQ(s.p99, 9.91);  // h = 8.91
  EXPECT_EQ(s.max, 10.0);
  // Uneven gaps (R: quantile(c(1, 2, 3, 10), c(.05, .5, .95)) = 1.15, 2.5, 8.95).
  const ehs::SampleStats u = ehs::describe({3, 10, 1, 2});
  EXPECT_DOUBLE_EQ(u.p5, 1.15);
  EXPECT_DOUBLE_EQ(u.p50, 2.5);
  EXPECT_DOUBLE_EQ(u.p95, 8.95);
  const std::vector<double> one{4.0};
  EXPECT_EQ(ehs::percentile_sorted(one, 0.0), 4.0);
  EXPECT_EQ(ehs::percentile_sorted(one, 1.0), 4.0);
  const ehs::SampleStats o = ehs::describe({4.0});
  EXPECT_EQ(o.std, 0.0);
  EXPECT_EQ(o.p99, 4.0);
  const nlohmann::json none = ehs::to_json(ehs::describe({}));
  EXPECT_EQ(none["n"], 0);
  EXPECT_TRUE(none["p50"].is_null());
  EXPECT_TRUE(none["mean"].is_null());
}

// ---- plans -----------------------------------------------------------------------------------

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    // The study's FL + heuristic preset on a 2 s horizon: the whole loop, 1000 samples per run.
    std::ifstream in(std::string(EHS_SOURCE_DIR) + "/configs/paper/fl_heuristic.json");
    nlohmann::json j = nlohmann::json::parse(in);
    j["simulation"]["horizon_s"] = 2.0;
    std::ofstream(dir_ / "fl.json") << j.dump(2);
    cfg_ = (dir_ / "fl.json").string();
  }

  ehs::SweepPlan plan(std::vector<std::string> ranges, std::int64_t n = 8, std::uint64_t seed = 0) const {
    ehs::SweepOptions o;
    o.samples = n;
    o.seed = seed;
    o.ranges = std::move(ranges);
    return ehs::plan_sweep(cfg_, o);
  }
  std::string error_of(std::vector<std::string> ranges, std::int64_t n = 8) const {
    try {
      plan(std::move(ranges), n);
    } catch (const ehs::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static std::vector<ehs::Metrics> run_all(const ehs::SweepPlan& p, int threads) {
    std::vector<ehs::Metrics> m(p.samples);
    EXPECT_EQ(ehs::evaluate_sweep(p, 0, p.samples, threads, m.data()), p.samples);
    return m;
  }

  TempDir tmp_{"ehs_sweep"};
  const fs::path& dir_ = tmp_.path();
  std::string cfg_;
};

void expect_same(const ehs::Metrics& a, const ehs::Metrics& b, std::size_t i) {
  EXPECT_EQ(a.mse, b.mse) << "sample " << i;
  EXPECT_EQ(a.max_abs_e, b.max_abs_e) << "sample " << i;
  EXPECT_EQ(a.chattering, b.chattering) << "sample " << i;
  EXPECT_EQ(a.effort, b.effort) << "sample " << i;
  EXPECT_EQ(a.std_x, b.std_x) << "sample " << i;
  EXPECT_EQ(a.samples, b.samples) << "sample " << i;
  EXPECT_EQ(a.diverged, b.diverged) << "sample " << i;
}

TEST_F(Sweep, ZeroWidthRangeIsTheNominalRunBitForBit) {
  const ehs::Config c = ehs::load_config(cfg_);
  const ehs::Metrics nominal = ehs::run_config(c);
  ASSERT_FALSE(nominal.diverged);
  for (const char* r : {"plant.kv=±0%", "plant.Ps=[7e6,7e6]", "/plant/Mt=+-0%"}) {
    const ehs::SweepPlan p = plan({r}, 3);
    const auto m = run_all(p, 2);
    for (std::size_t i = 0; i < m.size(); ++i) expect_same(m[i], nominal, i);
  }
}

TEST_F(Sweep, ZeroWidthSweepOfATunedResultReproducesItsTunedMse) {
  const std::string file = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/sm_sat_equal.cobyla.json";
  std::ifstream in(file);
  const auto doc = nlohmann::json::parse(in);
  ehs::SweepOptions o;
  o.samples = 2;
  o.ranges = {"plant.Ps=±0%"};
  const ehs::SweepPlan p = ehs::plan_sweep(file, o);
  const auto m = run_all(p, 2);
  for (const auto& x : m) EXPECT_EQ(x.mse, doc["tuned"]["metrics"]["mse"].get<double>());
}

TEST_F(Sweep, EverySampleIsItsOwnSpecSimulatedAlone) {
  // Ps and the supply phase vary: no table is shared, lanes of 8 over 2 threads.
  const ehs::SweepPlan p = plan({"plant.Ps=[6.2e6,7.8e6]", "plant.supply_fluctuation.phase=[0,6.283]", "plant.kv=±5%"}, 11);
  const auto m = run_all(p, 2);
  const ehs::Config c = ehs::load_config(cfg_);
  const auto comp = c.fuzzy->make();
  for (std::size_t i = 0; i < p.samples; ++i) {
    const ehs::SimSpec s = p.spec(i);
    EXPECT_GE(s.plant.Ps, 6.2e6);
    EXPECT_LE(s.plant.Ps, 7.8e6);
    EXPECT_EQ(s.model.params.Ps, s.plant.Ps);  // the controller's model sees the sampled value too
    EXPECT_EQ(s.plant.kv, p.value(i, 2).get<double>());
    expect_same(m[i], ehs::simulate_metrics(s, &comp), i);
  }
}

TEST_F(Sweep, BitIdenticalForAnyChunkingAndThreadCount) {
  const ehs::SweepPlan p = plan({"plant.kv=±5%", "plant.Ps=[6.2e6,7.8e6]"}, 21);
  const auto whole1 = run_all(p, 1);
  const auto whole2 = run_all(p, 2);
  std::vector<ehs::Metrics> chunked(p.samples);
  const std::size_t cuts[] = {0, 1, 8, 13, 21};
  for (std::size_t k = 0; k + 1 < std::size(cuts); ++k)
    EXPECT_EQ(ehs::evaluate_sweep(p, cuts[k], cuts[k + 1], k % 2 ? 1 : 2, chunked.data() + cuts[k]), cuts[k + 1] - cuts[k]);
  for (std::size_t i = 0; i < p.samples; ++i) {
    expect_same(whole1[i], whole2[i], i);
    expect_same(whole1[i], chunked[i], i);
  }
  // The whole document, too.
  EXPECT_EQ(ehs::sweep_json(p, whole1).dump(), ehs::sweep_json(p, chunked).dump());
  // A second plan of the same options draws the same samples.
  EXPECT_EQ(plan({"plant.kv=±5%", "plant.Ps=[6.2e6,7.8e6]"}, 21).points, p.points);
  EXPECT_THROW(ehs::evaluate_sweep(p, 5, 22, 1, chunked.data()), std::out_of_range);
}

TEST_F(Sweep, SeedChangesTheSamplesAndTheyStayInTheirRanges) {
  const auto a = plan({"plant.kv=±5%", "plant.Ps=[6.2e6,7.8e6]"}, 16, 1);
  const auto b = plan({"plant.kv=±5%", "plant.Ps=[6.2e6,7.8e6]"}, 16, 2);
  EXPECT_NE(a.points, b.points);
  EXPECT_EQ(a.points, plan({"plant.kv=±5%", "plant.Ps=[6.2e6,7.8e6]"}, 16, 1).points);
  ASSERT_EQ(a.ranges.size(), 2u);
  EXPECT_DOUBLE_EQ(a.ranges[0].lo, 2.85e-6);
  EXPECT_DOUBLE_EQ(a.ranges[0].hi, 3.15e-6);
  EXPECT_EQ(a.ranges[0].nominal, 3e-6);
  for (std::size_t i = 0; i < a.samples; ++i) {
    EXPECT_GE(a.value(i, 0).get<double>(), a.ranges[0].lo);
    EXPECT_LE(a.value(i, 0).get<double>(), a.ranges[0].hi);
    EXPECT_GE(a.value(i, 1).get<double>(), 6.2e6);
    EXPECT_LE(a.value(i, 1).get<double>(), 7.8e6);
  }
}

TEST_F(Sweep, RangesDefaultToTheConfigsScenarioSamples) {
  // A tuned robust result: its config's validation ranges (8 keys), located under /config.
  ehs::SweepOptions o;
  o.samples = 4;
  const std::string file = std::string(EHS_SOURCE_DIR) + "/tests/data/results/robust/fl_robust.cobyla.json";
  const ehs::SweepPlan p = ehs::plan_sweep(file, o);
  EXPECT_EQ(p.ranges.size(), 8u);
  EXPECT_EQ(p.ranges_source, file + ": /config/scenarios/validation/sample/ranges");
  EXPECT_TRUE(p.config.fuzzy.has_value());
  // The tuned compensator is what runs: the plan's fuzzy section is the result's tuned one.
  std::ifstream in(file);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(ehs::to_json(*p.config.fuzzy), doc["config"]["fuzzy"]);
  // Only a training sample section: that one.
  nlohmann::json j = nlohmann::json::parse(std::ifstream(cfg_));
  j["scenarios"] = {{"train", {{"sample", {{"count", 2}, {"ranges", {{"plant.Mt", "±10%"}}}}}}}};
  std::ofstream(dir_ / "train.json") << j.dump();
  const ehs::SweepPlan t = ehs::plan_sweep((dir_ / "train.json").string(), o);
  ASSERT_EQ(t.ranges.size(), 1u);
  EXPECT_EQ(t.ranges[0].key, "plant.Mt");
  EXPECT_EQ(t.ranges_source, (dir_ / "train.json").string() + ": /scenarios/train/sample/ranges");
}

TEST_F(Sweep, BadInputsAreOneLineErrors) {
  EXPECT_EQ(error_of({"plant.kvv=±5%"}),
            "--range plant.kvv=±5%: names no numeric config key; did you mean \"plant.kv\"? (expected e.g. \"plant.kv\")");
  EXPECT_EQ(error_of({"plnt.kv=±5%"}),
            "--range plnt.kv=±5%: cannot vary per scenario; did you mean \"plant.kv\"? (expected a plant, trajectory or simulation key)");
  EXPECT_EQ(error_of({"/plant/dead_zone/delta_rr=[1,2]"}),
            "--range /plant/dead_zone/delta_rr=[1,2]: names no numeric config key; did you mean \"/plant/dead_zone/delta_r\"? "
            "(expected e.g. \"plant.kv\")");
  EXPECT_EQ(error_of({"controller.lambda=±5%"}),
            "--range controller.lambda=±5%: cannot vary per scenario (expected a plant, trajectory or simulation key)");
  EXPECT_EQ(error_of({"plant.kv=5%"}), "--range plant.kv=5%: is \"5%\" (expected [lo, hi] or \"±P%\")");
  EXPECT_EQ(error_of({"plant.kv=±x%"}), "--range plant.kv=±x%: is \"±x%\" (expected [lo, hi] or \"±P%\")");
  EXPECT_EQ(error_of({"plant.kv"}),
            "--range plant.kv: is not KEY=RANGE (expected e.g. --range plant.kv=±5% or --range plant.Ps=[6.2e6,7.8e6])");
  EXPECT_EQ(error_of({"plant.Ps=[6e6,"}), "--range plant.Ps=[6e6,: is not [lo, hi] (expected two numbers, e.g. [6.2e6,7.8e6])");
  EXPECT_EQ(error_of({"plant.Ps=[7e6,6e6]"}), "--range plant.Ps=[7e6,6e6]: has lo = 7e+06 > hi = 6e+06 (expected lo <= hi)");
  EXPECT_EQ(error_of({"plant.Ps=[1,2,3]"}), "--range plant.Ps=[1,2,3]: is an array (expected [lo, hi] or \"±P%\")");
  EXPECT_EQ(error_of({"plant.kv=±5%", "/plant/kv=[1e-6,2e-6]"}),
            "--range /plant/kv=[1e-6,2e-6]: repeats the key of --range plant.kv=±5% (expected each key once)");
  EXPECT_EQ(error_of({"plant.kv=±5%"}, 0), "--samples: is 0 (expected a whole number from 1 to 1000000)");
  EXPECT_EQ(error_of({"plant.kv=±5%"}, 1000001), "--samples: is 1000001 (expected a whole number from 1 to 1000000)");
  EXPECT_EQ(error_of({"plant.kv=±5%"}, -3), "--samples: is -3 (expected a whole number from 1 to 1000000)");
  EXPECT_EQ(error_of({}).rfind("--range: none given, and " + cfg_ + " has no scenarios sample ranges (expected --range KEY=RANGE", 0), 0u)
      << error_of({});
  // A draw that makes an invalid config fails in the plan, naming the (lowest) sample and key.
  const std::string neg = error_of({"plant.Mt=[-500,500]"}, 8);
  EXPECT_EQ(neg.rfind(cfg_ + ": sweep sample ", 0), 0u) << neg;
  EXPECT_NE(neg.find(": /plant/Mt: is -"), std::string::npos) << neg;
  EXPECT_EQ(neg.find('\n'), std::string::npos);
}

TEST_F(Sweep, DocumentCountsDivergenceApartAndHoldsNoNonFiniteNumber) {
  // |x| > x_limit ends a run as diverged: x_d reaches 0.5·sin(0.2) ≈ 0.099 m within 2 s, so a
  // limit drawn below that diverges and one above it does not.
  const ehs::SweepPlan p = plan({"simulation.x_limit=[0.02,0.2]"}, 12);
  const auto m = run_all(p, 2);
  const nlohmann::json d = ehs::sweep_json(p, m);
  std::size_t div = 0;
  double worst = -1;
  for (std::size_t i = 0; i < m.size(); ++i) {
    div += m[i].diverged;
    if (!m[i].diverged) worst = std::max(worst, m[i].mse);
    EXPECT_EQ(d["per_sample"][i]["index"], i);
    EXPECT_EQ(d["per_sample"][i]["diverged"], m[i].diverged);
    if (m[i].diverged) EXPECT_TRUE(d["per_sample"][i]["mse"].is_null());
    else EXPECT_EQ(d["per_sample"][i]["mse"].get<double>(), m[i].mse);
    EXPECT_EQ(d["per_sample"][i]["values"][0].get<double>(), p.value(i, 0).get<double>());
  }
  ASSERT_GT(div, 0u);
  ASSERT_LT(div, m.size());
  EXPECT_EQ(d["diverged"]["count"], div);
  EXPECT_EQ(d["diverged"]["samples"].size(), div);
  EXPECT_EQ(d["statistics"]["mse"]["n"], m.size() - div);
  EXPECT_EQ(d["statistics"]["mse"]["max"].get<double>(), worst);
  EXPECT_EQ(m[d["worst"]["index"].get<std::size_t>()].mse, worst);
  EXPECT_EQ(d["worst"]["values"].begin().key(), "simulation.x_limit");
  EXPECT_EQ(d["samples"], 12);
  EXPECT_EQ(d["seed"], 0);
  EXPECT_EQ(d["config_file"], cfg_);
  EXPECT_EQ(d["ranges"][0]["key"], "simulation.x_limit");
  EXPECT_EQ(d["ranges"][0]["range"], nlohmann::json::parse("[0.02,0.2]"));
  const std::string text = d.dump();
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  // Every sample diverged: no statistics (nulls), no worst sample.
  const ehs::SweepPlan all = plan({"simulation.x_limit=[0.001,0.002]"}, 3);
  const nlohmann::json da = ehs::sweep_json(all, run_all(all, 1));
  EXPECT_EQ(da["diverged"]["count"], 3);
  EXPECT_TRUE(da["worst"].is_null());
  EXPECT_TRUE(da["statistics"]["mse"]["p50"].is_null());
  EXPECT_NE(ehs::sweep_summary(da).find("every sample diverged"), std::string::npos);
}

TEST_F(Sweep, ProgressCanStopBetweenBlocks) {
  const ehs::SweepPlan p = plan({"plant.kv=±1%"}, 600);
  std::vector<ehs::Metrics> m(p.samples);
  std::vector<std::size_t> seen;
  const std::size_t done = ehs::evaluate_sweep(p, 0, p.samples, 2, m.data(), [&](std::size_t n) {
    seen.push_back(n);
    return false;
  });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(done, seen[0]);
  EXPECT_LT(done, p.samples);
}

// ---- the command line ------------------------------------------------------------------------

TEST_F(Sweep, CliWritesTheDocumentAndMatchesSimulate) {
  const Cli s = run_cli_line("simulate fl.json", dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const double mse = nlohmann::json::parse(s.out)["mse"].get<double>();

  const Cli a = run_cli_line("sweep fl.json --samples 4 --range 'plant.kv=±0%' --threads 2", dir_);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const fs::path out = dir_ / "results" / "sweep" / "fl.json";
  const auto doc = nlohmann::json::parse(slurp(out));
  for (const auto& ps : doc["per_sample"]) EXPECT_EQ(ps["mse"].get<double>(), mse);  // bit for bit
  EXPECT_EQ(doc["statistics"]["mse"]["p50"].get<double>(), mse);
  EXPECT_EQ(doc["statistics"]["mse"]["std"].get<double>(), 0.0);
  // The human summary: percentile table and worst sample on stdout.
  EXPECT_NE(a.out.find("p95"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("worst MSE: sample 0"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("wrote results/sweep/fl.json"), std::string::npos) << a.out;

  // The default output is not overwritten without --force (exit 3, before any work).
  const Cli again = run_cli_line("sweep fl.json --samples 4 --range 'plant.kv=±0%'", dir_);
  EXPECT_EQ(again.exit_code, 3);
  EXPECT_EQ(again.err, "ehstune: error: results/sweep/fl.json: exists (expected --force to overwrite it, or --out FILE)\n");
  const Cli forced = run_cli_line("sweep fl.json --samples 6 --range 'plant.kv=±2%' --range 'plant.Ps=[6.2e6,7.8e6]' --force --quiet --threads 1", dir_);
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(forced.out, "");
  EXPECT_EQ(forced.err, "");
  EXPECT_EQ(nlohmann::json::parse(slurp(out))["samples"], 6);
  // Same file for 2 threads (an explicit --out is overwritten).
  const Cli two = run_cli_line("sweep fl.json -n 6 --range 'plant.kv=±2%' --range 'plant.Ps=[6.2e6,7.8e6]' --quiet --threads 2 --out two.json", dir_);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(slurp(dir_ / "two.json"), slurp(out));
  // No temporary file left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(Sweep, CliBadInputExitsTwoAndWritesNothing) {
  const char* cases[] = {
      "sweep fl.json --range 'plant.kvv=±5%'", "sweep fl.json --range 'plant.kv=5 %'", "sweep fl.json --samples 0 --range 'plant.kv=±5%'",
      "sweep fl.json", "sweep missing.json --range 'plant.kv=±5%'", "sweep fl.json --range 'plant.Mt=[-500,500]'"};
  for (const char* c : cases) {
    const Cli r = run_cli_line(c, dir_);
    EXPECT_EQ(r.exit_code, 2) << c;
    EXPECT_EQ(r.err.rfind("ehstune: error: ", 0), 0u) << c << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "results")) << c;
  }
  EXPECT_EQ(run_cli_line("sweep fl.json --range plant.kvv=±5%", dir_).err,
            "ehstune: error: --range plant.kvv=±5%: names no numeric config key; did you mean \"plant.kv\"? (expected e.g. \"plant.kv\")\n");
  // An unwritable output: exit 3 before any work.
  const Cli w = run_cli_line("sweep fl.json --range 'plant.kv=±5%' --out /proc/nope/sweep.json", dir_);
  EXPECT_EQ(w.exit_code, 3) << w.err;
  // Every sample diverged: the document is written, exit 1.
  const Cli d = run_cli_line("sweep fl.json -n 3 --range 'simulation.x_limit=[0.001,0.002]' --out d.json --quiet", dir_);
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_EQ(d.err, "ehstune: error: fl.json: every sweep sample diverged\n");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "d.json"))["diverged"]["count"], 3);
}

}  // namespace
