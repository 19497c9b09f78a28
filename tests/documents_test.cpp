// The typed batch, Pareto and sweep documents (BatchSummary, ParetoDocument, SweepResult): the
// documents `ehstune batch`, `pareto` and `sweep` write read back and write out byte for byte,
// from_json refuses malformed documents with a one-line message naming the JSON path, and the
// brief reports hold the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"
#include "ehs/batch/batch.hpp"
#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/sweep/sweep.hpp"
#include "ehs/tune/result.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace ehs_test;

const fs::path kSource = EHS_SOURCE_DIR;

/// The one-line ConfigError of `f`, or "" when it does not throw one.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ehs::ConfigError& e) {
    return e.what();
  }
  return "";
}

/// One smoke batch (4 jobs, 15 evaluations), one Pareto sweep and one sweep, run once for all tests.
class Documents : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("ehs_documents");
    const fs::path d = dir_->path();
    const Cli b = run_cli({"batch", (kSource / "configs" / "batch" / "smoke.json").string(), "--out-dir", "b", "--quiet"}, d);
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const Cli p = run_cli({"pareto", (kSource / "configs" / "paper" / "sm_sat_equal.json").string(), "--method", "cobyla",
                           "--weights", "3", "--max-evals", "8", "--out-dir", "p", "--quiet"},
                          d);
    ASSERT_EQ(p.exit_code, 0) << p.err;
    json cfg = read_json(kSource / "configs" / "paper" / "fl_heuristic.json");
    cfg["simulation"]["horizon_s"] = 2.0;
    spit(d / "fl.json", cfg.dump(2));
    // x_limit drawn below 0.099 m diverges: the document has diverged samples and a worst one.
    const Cli s = run_cli({"sweep", "fl.json", "-n", "12", "--range", "simulation.x_limit=[0.02,0.2]", "--range",
                           "plant.kv=±5%", "--out", "s.json", "--threads", "2"},
                          d);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    sweep_out_ = new std::string(s.out);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete sweep_out_;
  }
  static fs::path path(const std::string& rel) { return dir_->path() / rel; }
  static TempDir* dir_;
  static std::string* sweep_out_;
};
TempDir* Documents::dir_ = nullptr;
std::string* Documents::sweep_out_ = nullptr;

}  // namespace

// ---- batch summary ---------------------------------------------------------------------------

TEST_F(Documents, BatchSummaryRoundTripsByteForByte) {
  const std::string text = slurp(path("b/summary.json"));
  const json j = json::parse(text);
  const ehs::BatchSummary s = ehs::batch_summary_from_json(j, "summary.json");
  ASSERT_EQ(s.jobs.size(), 4u);
  EXPECT_EQ(ehs::to_json(s).dump(2) + "\n", text);
  EXPECT_EQ(json(j.get<ehs::BatchSummary>()), j);  // the nlohmann hooks
  for (const auto& e : s.jobs) {
    EXPECT_EQ(e.status, ehs::JobStatus::done) << e.job;
    EXPECT_TRUE(e.complete);
    ASSERT_TRUE(e.mse && e.evaluations && e.file) << e.job;
    EXPECT_FALSE(e.error);
    // The entry restates its tuned result.
    const ehs::TuneResult r = ehs::tune_result_from_json(read_json(path("b") / *e.file), *e.file);
    EXPECT_EQ(*e.mse, r.tuned.metrics.mse);
    EXPECT_EQ(*e.evaluations, r.evaluations);
    EXPECT_EQ(e.method, r.method);
  }
}

TEST_F(Documents, CommittedBatchSummariesRoundTrip) {
  int n = 0;
  for (const char* f : {"tests/data/results/deploy/study/summary.json", "tests/data/results/deploy/study_zero/summary.json"}) {
    const std::string text = slurp(kSource / f);
    const ehs::BatchSummary s = ehs::batch_summary_from_json(json::parse(text), f);
    EXPECT_EQ(ehs::to_json(s).dump(2) + "\n", text) << f;
    n += static_cast<int>(s.jobs.size());
  }
  EXPECT_GE(n, 20);
}

TEST_F(Documents, BatchSummaryFromJsonNamesWhatIsWrong) {
  const json good = read_json(path("b/summary.json"));
  auto err = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    return error_of([&] { ehs::batch_summary_from_json(j, "s.json"); });
  };
  EXPECT_EQ(err([](json& j) { j[1]["seed"] = "five"; }), "s.json: /1/seed: is a string (expected a non-negative integer)");
  EXPECT_EQ(err([](json& j) { j[2].erase("method"); }),
            "s.json: /2/method: missing (expected a string, as `ehstune batch` writes it)");
  EXPECT_EQ(err([](json& j) { j[0]["status"] = "dne"; }),
            "s.json: /0/status: is \"dne\" (expected one of \"pending\", \"skipped\", \"done\", \"interrupted\", "
            "\"failed\"); did you mean \"done\"?");
  EXPECT_EQ(err([](json& j) { j[0]["mse"] = "small"; }), "s.json: /0/mse: is a string (expected a number or null)");
  EXPECT_EQ(err([](json& j) { j[3]["starts"] = 0; }), "s.json: /3/starts: is 0 (expected an integer >= 1)");
  EXPECT_EQ(err([](json& j) { j[0]["status"] = "failed"; }),
            "s.json: /0/error: missing (expected a string, as `ehstune batch` writes it)");
  EXPECT_EQ(err([](json& j) { j[0]["error"] = "boom"; }),
            "s.json: /0/error: is there, but the status is \"done\" (expected an error for failed jobs only)");
  EXPECT_EQ(err([](json& j) { j[0]["msee"] = 1.0; }).rfind("s.json: /0/msee: unknown key", 0), 0u);
  EXPECT_EQ(err([](json& j) { j = json::object(); }),
            "s.json: /: is an object (expected an array of jobs, the summary.json that `ehstune batch` writes)");
  EXPECT_EQ(err([](json& j) { j[1] = 3; }),
            "s.json: /1: is a number (expected the summary.json that `ehstune batch` writes)");
  for (const auto& edit : {std::function<void(json&)>([](json& j) { j[1]["seed"] = "five"; }),
                           std::function<void(json&)>([](json& j) { j[0]["status"] = "dne"; })})
    EXPECT_EQ(err(edit).find('\n'), std::string::npos);
  EXPECT_EQ(err([](json&) {}), "");  // the unedited document reads
}

TEST_F(Documents, BatchSummaryBriefReport) {
  ehs::BatchSummary s = ehs::batch_summary_from_json(read_json(path("b/summary.json")), "summary.json");
  const auto best = std::min_element(s.jobs.begin(), s.jobs.end(), [](const auto& a, const auto& b) { return *a.mse < *b.mse; });
  long evals = 0;
  for (const auto& e : s.jobs) evals += *e.evaluations;
  const std::string r = s.brief_report();
  EXPECT_EQ(r.rfind("batch: 4 jobs: 4 done, 0 skipped, 0 interrupted, 0 not run, 0 failed\n", 0), 0u) << r;
  EXPECT_NE(r.find("best MSE " + ehs::format_g(*best->mse, 6) + " m² (" + best->job + ", " + best->method + ")\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find(std::to_string(evals) + " evaluations, "), std::string::npos) << r;
  s.jobs[0].status = ehs::JobStatus::failed;
  s.jobs[1].status = ehs::JobStatus::pending;
  for (auto& e : s.jobs) e.mse.reset();
  const std::string r2 = s.brief_report();
  EXPECT_EQ(r2.rfind("batch: 4 jobs: 2 done, 0 skipped, 0 interrupted, 1 not run, 1 failed\n", 0), 0u) << r2;
  EXPECT_NE(r2.find("best MSE: none"), std::string::npos) << r2;
}

// ---- Pareto ----------------------------------------------------------------------------------

TEST_F(Documents, ParetoDocumentRoundTripsByteForByte) {
  const std::string text = slurp(path("p/pareto.json"));
  const json j = json::parse(text);
  const ehs::ParetoDocument d = ehs::pareto_document_from_json(j, "pareto.json");
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_EQ(ehs::to_json(d).dump(2) + "\n", text);
  EXPECT_EQ(json(j.get<ehs::ParetoDocument>()), j);
  EXPECT_EQ(ehs::pareto_markdown(d), slurp(path("p/pareto.md")));  // the Markdown from the document alone
  EXPECT_EQ(d.points[0].w, 0.0);
  const std::string r = d.brief_report();
  std::size_t on = 0;
  for (const auto& p : d.points) on += p.on_front;
  EXPECT_EQ(r.rfind("pareto: " + d.config + ", cobyla: 3 weights, " + std::to_string(on) + " on the front, complete\n", 0),
            0u)
      << r;
  EXPECT_NE(r.find("front: MSE "), std::string::npos) << r;
}

TEST_F(Documents, ParetoFromJsonNamesWhatIsWrong) {
  json j = read_json(path("p/pareto.json"));
  j["points"][1]["on_front"] = "yes";
  EXPECT_EQ(error_of([&] { ehs::pareto_document_from_json(j, "p.json"); }),
            "p.json: /points/1/on_front: is a string (expected true or false)");
  j = read_json(path("p/pareto.json"));
  j["start"].erase("mse");
  EXPECT_EQ(error_of([&] { ehs::pareto_document_from_json(j, "p.json"); }),
            "p.json: /start/mse: missing (expected a number, as `ehstune pareto` writes it)");
}

// ---- sweep -----------------------------------------------------------------------------------

TEST_F(Documents, SweepResultRoundTripsByteForByte) {
  const std::string text = slurp(path("s.json"));
  const json j = json::parse(text);
  const ehs::SweepResult s = ehs::sweep_result_from_json(j, "s.json");
  ASSERT_EQ(s.samples, 12u);
  ASSERT_EQ(s.per_sample.size(), 12u);
  ASSERT_GT(s.diverged.size(), 0u);
  ASSERT_LT(s.diverged.size(), 12u);
  ASSERT_TRUE(s.worst);
  ASSERT_EQ(s.ranges.size(), 2u);
  EXPECT_EQ(ehs::to_json(s), j);
  EXPECT_EQ(json(j.get<ehs::SweepResult>()), j);
  ehs::write_sweep(path("again.json").string(), s);
  EXPECT_EQ(slurp(path("again.json")), text);
  // What `ehstune sweep` printed is the summary of the document it wrote.
  EXPECT_EQ(sweep_out_->rfind(ehs::sweep_summary(s), 0), 0u) << *sweep_out_;
  for (const auto& p : s.per_sample) EXPECT_EQ(std::isnan(p.mse), p.diverged) << p.index;
}

TEST_F(Documents, SweepResultFromJsonNamesWhatIsWrong) {
  const json good = read_json(path("s.json"));
  auto err = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    return error_of([&] { ehs::sweep_result_from_json(j, "s.json"); });
  };
  const std::string tail = " (expected the JSON that `ehstune sweep` writes)";
  EXPECT_EQ(err([](json& j) { j["per_sample"][3]["mse"] = "x"; }), "s.json: /per_sample/3/mse: is a string, not a number" + tail);
  EXPECT_EQ(err([](json& j) { j["per_sample"][3]["values"].push_back(1.0); }),
            "s.json: /per_sample/3/values: has 3 values, not one per range (2)" + tail);
  EXPECT_EQ(err([](json& j) { j["kind"] = "batch"; }), "s.json: /kind: is \"batch\", not \"sweep\"" + tail);
  EXPECT_EQ(err([](json& j) { j.erase("statistics"); }), "s.json: /statistics: missing" + tail);
  EXPECT_EQ(err([](json& j) { j["diverged"]["count"] = 0; }).rfind("s.json: /diverged/count: is 0, not the number of samples listed (", 0),
            0u);
  EXPECT_EQ(err([](json& j) { j["worst"]["values"].erase("plant.kv"); }), "s.json: /worst/values/plant.kv: missing" + tail);
  EXPECT_EQ(err([](json& j) { j["per_sample"].erase(0); }), "s.json: /per_sample: has 11 samples, not \"samples\" (12)" + tail);
  EXPECT_EQ(err([](json& j) { j["statistics"]["mse"]["n"] = -1; }), "s.json: /statistics/mse/n: is a number, not a whole number" + tail);
  EXPECT_EQ(err([](json& j) { j = json::array(); }), "s.json: /: is an array, not an object" + tail);
  EXPECT_EQ(err([](json&) {}), "");
}

TEST_F(Documents, SweepBriefReport) {
  const ehs::SweepResult s = ehs::sweep_result_from_json(read_json(path("s.json")), "s.json");
  const std::string r = s.brief_report();
  auto g = [](double v) { return ehs::format_g(v, 4); };
  EXPECT_EQ(r, "sweep: " + s.name + ": 12 samples, " + std::to_string(s.diverged.size()) + " diverged; mse p50 " +
                   g(s.statistics.mse.p50) + " m², p95 " + g(s.statistics.mse.p95) + " m², max " + g(s.statistics.mse.max) +
                   " m²\nworst MSE: sample " + std::to_string(s.worst->index) + " (simulation.x_limit = " +
                   g(s.worst->values[0].get<double>()) + ", plant.kv = " + g(s.worst->values[1].get<double>()) + ")\n");
  EXPECT_EQ(s.statistics.mse.max, s.worst->metrics.mse);
  ehs::SweepResult none = s;
  none.worst.reset();
  EXPECT_NE(none.brief_report().find("worst MSE: none (every sample diverged)"), std::string::npos);
}
