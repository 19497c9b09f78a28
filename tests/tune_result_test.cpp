// TuneResult (to_json / from_json / brief_report / start set), is_tuned_result, TuneOptions::is_valid,
// the method registry's thread-safety answers and the lifetime of a type-erased problem.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "ehs/config/config.hpp"
#include "ehs/optimizers/nlopt_adapter.hpp"
#include "ehs/tune/tuner.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string src(const std::string& rel) { return std::string(EHS_SOURCE_DIR) + "/" + rel; }

ehs::TuneOptions quick(const std::string& method, int evals) {
  ehs::TuneOptions o;
  o.method = method;
  o.stop.max_evals = evals;
  return o;
}

}  // namespace

/// Reads every tuned result under `dir` back and writes it out as the same document, byte for
/// byte; returns how many there were.
static int round_trip_tuned_results(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    const json j = ehs::read_json_file(e.path().string());
    if (!ehs::is_tuned_result(j)) continue;
    const ehs::TuneResult r = ehs::tune_result_from_json(j, e.path().string());
    EXPECT_EQ(ehs::to_json(r).dump(2), j.dump(2)) << e.path();
    EXPECT_EQ(ehs::to_json(r), j) << e.path();
    EXPECT_EQ(json(j.get<ehs::TuneResult>()), j) << e.path();  // the nlohmann hooks
    ++n;
  }
  return n;
}

// The fixtures (copies of committed results that hold every member any committed result has:
// paper methods and rule bases, Ceres stages, robust validation, deploy constraints, replicas and
// continuation) round trip byte for byte.
TEST(TuneResult, RoundTripsTheFixtureResults) {
  EXPECT_EQ(round_trip_tuned_results(src("tests/data/results")), 10);
}

// So does whatever results/ holds now (it changes when scripts/paper-results.sh is rerun): a
// committed result must stay readable.
TEST(TuneResult, RoundTripsEveryCommittedResult) { EXPECT_GT(round_trip_tuned_results(src("results")), 0); }

TEST(TuneResult, FromJsonNamesWhatIsWrong) {
  json j = ehs::read_json_file(src("tests/data/results/paper/fl_equal.cobyla.json"));
  j["seed"] = "five";
  try {
    ehs::tune_result_from_json(j, "r.json");
    FAIL();
  } catch (const ehs::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "r.json: /seed: is a string, not an integer (expected the JSON that `ehstune tune` writes)");
  }
  EXPECT_THROW(ehs::tune_result_from_json(json::object(), "r.json"), ehs::ConfigError);
}

TEST(TuneResult, BriefReportHasTheFigures) {
  const ehs::TuneResult r =
      ehs::tune_result_from_json(ehs::read_json_file(src("tests/data/results/paper/fl_equal.cobyla.json")), "fl_equal.cobyla.json");
  const std::string s = r.brief_report();
  auto g = [](const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  EXPECT_EQ(s.rfind("cobyla: done, MSE ", 0), 0u) << s;
  EXPECT_NE(s.find(g("%.6g", r.start.metrics.mse) + " -> " + g("%.6g", r.tuned.metrics.mse)), std::string::npos) << s;
  EXPECT_NE(s.find(g("%.2f", 100.0 * *r.tuned.improvement_vs_start) + " % better"), std::string::npos) << s;
  EXPECT_NE(s.find(g("%.4g", r.start.metrics.chattering) + " -> " + g("%.4g", r.tuned.metrics.chattering) + " V/s"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find(std::to_string(r.evaluations) + " evaluations"), std::string::npos) << s;
  EXPECT_NE(s.find(g("%.2f", r.wall_time_s) + " s"), std::string::npos) << s;
  ehs::TuneResult stopped = r;
  stopped.complete = false;
  EXPECT_EQ(stopped.brief_report().rfind("cobyla: INTERRUPTED, ", 0), 0u);
}

TEST(TuneResult, IsTunedResult) {
  EXPECT_TRUE(ehs::is_tuned_result(ehs::read_json_file(src("tests/data/results/paper/fl_equal.cobyla.json"))));
  EXPECT_TRUE(ehs::is_tuned_result(ehs::read_json_file(src("tests/data/results/deploy/sm.cobyla.json"))));
  EXPECT_FALSE(ehs::is_tuned_result(ehs::read_json_file(src("configs/default.json"))));
  EXPECT_FALSE(ehs::is_tuned_result(ehs::read_json_file(src("configs/paper/fl_equal.json"))));
  EXPECT_FALSE(ehs::is_tuned_result(ehs::read_json_file(src("tests/data/results/deploy/sm.front/pareto.json"))));
  EXPECT_FALSE(ehs::is_tuned_result(ehs::read_json_file(src("tests/data/results/deploy/study/summary.json"))));
  // A sweep document: tool and config hash, but no tuned point.
  EXPECT_FALSE(ehs::is_tuned_result(
      json{{"tool", {{"name", "ehstune"}, {"version", "0.1.0"}}}, {"kind", "sweep"}, {"config_hash", "00"}}));
  for (const json& garbage : {json(nullptr), json(42), json("tuned"), json::array({1, 2}), json::object(),
                              json{{"tool", 1}, {"tuned", 1}}, json{{"tool", 1}, {"tuned", json::object()}},
                              json{{"tuned", {{"metrics", json::object()}}}}})
    EXPECT_FALSE(ehs::is_tuned_result(garbage)) << garbage.dump();
}

// A new result writes the start set; an old one (without "start.fuzzy") gets it rebuilt.
TEST(TuneResult, StartSet) {
  const ehs::Config c = ehs::load_config(src("configs/paper/sm_sat_equal_grid.json"));
  const ehs::TuneResult r = ehs::tune(c, quick("cobyla", 3));
  ASSERT_TRUE(r.start.fuzzy);
  EXPECT_EQ(ehs::to_json(*r.start.fuzzy), ehs::to_json(*c.fuzzy));
  EXPECT_EQ(ehs::to_json(r)["start"]["fuzzy"], ehs::to_json(*c.fuzzy));
  std::string how;
  ASSERT_TRUE(r.start_fuzzy("", &how));
  EXPECT_EQ(how, "the result's stored start set");

  // A result as written before the start set was stored: the committed one without "start.fuzzy".
  const std::string old = src("tests/data/results/paper/fl_equal.cobyla.json");
  nlohmann::json od = ehs::read_json_file(old);
  od["start"].erase("fuzzy");
  const ehs::TuneResult o = ehs::tune_result_from_json(od, old);
  ASSERT_FALSE(o.start.fuzzy);
  const auto s = o.start_fuzzy(old, &how);
  ASSERT_TRUE(s);
  EXPECT_EQ(ehs::to_json(*s), ehs::to_json(*ehs::load_config(src("configs/paper/fl_equal.json")).fuzzy)) << how;
  EXPECT_FALSE(how.empty());
}

TEST(TuneOptions, IsValid) {
  std::string why;
  EXPECT_TRUE(ehs::TuneOptions{}.is_valid(&why));
  EXPECT_EQ(why, "");
  auto check = [](auto edit, const std::string& expected) {
    ehs::TuneOptions o;
    edit(o);
    std::string e;
    EXPECT_FALSE(o.is_valid(&e)) << expected;
    EXPECT_EQ(e, expected);
    EXPECT_FALSE(o.is_valid(nullptr));
  };
  check([](auto& o) { o.method = "cobila"; }, ehs::unknown_method_message("cobila"));
  EXPECT_EQ(ehs::unknown_method_message("cobila"),
            "--method: is \"cobila\" (expected a method of `ehstune methods`); did you mean \"cobyla\"?");
  EXPECT_EQ(ehs::unknown_method_message("zzzzzzzz"),
            "--method: is \"zzzzzzzz\" (expected a method of `ehstune methods`)");
  check([](auto& o) { o.starts = 0; }, "--starts: is 0 (expected an integer >= 1)");
  check([](auto& o) { o.threads = -1; }, "--threads: is -1 (expected 0 for every core, or 1 to 256)");
  check([](auto& o) { o.threads = 257; }, "--threads: is 257 (expected 0 for every core, or 1 to 256)");
  check([](auto& o) { o.stop.max_evals = 0; }, "--max-evals: is 0 (expected an integer >= 1)");
  check([](auto& o) { o.stop.xtol_rel = -1; }, "--xtol: is -1 (expected a finite number >= 0)");
  check([](auto& o) { o.stop.ftol_rel = NAN; }, "--ftol: is nan (expected a finite number >= 0)");
  check([](auto& o) { o.stop.max_time_s = INFINITY; }, "--max-time: is inf (expected a finite number of seconds >= 0)");
  for (int t : {0, 1, 256}) {
    ehs::TuneOptions o;
    o.threads = t;
    EXPECT_TRUE(o.is_valid(nullptr)) << t;
  }
  for (const auto& m : ehs::all_methods()) {
    ehs::TuneOptions o;
    o.method = m.name;
    EXPECT_TRUE(o.is_valid(nullptr)) << m.name;
  }
}

// tune() checks the options before any work: no evaluation, no progress call.
TEST(TuneOptions, TuneRefusesInvalidOptionsBeforeAnyWork) {
  const ehs::Config c = ehs::load_config(src("configs/paper/sm_sat_equal_grid.json"));
  ehs::TuneOptions o = quick("cobyla", 5);
  int calls = 0;
  o.progress = [&](int, double) { return ++calls > 0; };
  o.starts = 0;
  EXPECT_THROW(ehs::tune(c, o), ehs::ConfigError);
  o.starts = 1;
  o.method = "nope";
  EXPECT_THROW(ehs::tune(c, o), ehs::ConfigError);
  EXPECT_EQ(calls, 0);
}

TEST(MethodRegistry, ThreadSafety) {
  using ehs::ThreadSafety;
  EXPECT_EQ(ehs::method_thread_safety("cobyla"), ThreadSafety::basic);
  EXPECT_EQ(ehs::method_thread_safety("bobyqa"), ThreadSafety::basic);
  EXPECT_EQ(ehs::method_thread_safety("neldermead"), ThreadSafety::basic);
  EXPECT_EQ(ehs::method_thread_safety("sbplx"), ThreadSafety::none);   // qsort_r fallback through a global
  EXPECT_EQ(ehs::method_thread_safety("isres"), ThreadSafety::none);   // NLopt's RNG
  EXPECT_EQ(ehs::method_thread_safety("praxis"), ThreadSafety::none);
  EXPECT_EQ(ehs::method_thread_safety("ceres-lm"), ThreadSafety::basic);
  EXPECT_EQ(ehs::method_thread_safety("ceres-lm-numeric"), ThreadSafety::basic);
  EXPECT_EQ(ehs::method_thread_safety("no-such-method"), ThreadSafety::none);
  EXPECT_STREQ(ehs::name_of(ThreadSafety::constant), "constant");
  // The registry agrees with the adapter, and every name is listed once.
  std::set<std::string> names;
  for (const auto& m : ehs::all_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_TRUE(ehs::is_method(m.name));
    if (const ehs::NloptMethod* n = ehs::find_nlopt_method(m.name)) {
      EXPECT_EQ(m.library, ehs::MethodLibrary::nlopt);
      EXPECT_EQ(m.thread_safety == ThreadSafety::basic, n->reentrant) << m.name;
      EXPECT_EQ(m.native_constraints, n->constraints) << m.name;
    } else {
      EXPECT_EQ(m.library, ehs::MethodLibrary::ceres) << m.name;
      EXPECT_FALSE(m.native_constraints) << m.name;
    }
  }
  EXPECT_EQ(names.size(), 14u);
  EXPECT_FALSE(ehs::is_method("Cobyla"));
}

namespace {

struct Quadratic {
  std::vector<double> centre;
  std::size_t dim() const { return centre.size(); }
  std::vector<double> lower() const { return std::vector<double>(centre.size(), -1.0); }
  std::vector<double> upper() const { return std::vector<double>(centre.size(), 1.0); }
  double fitness(std::span<const double> x) const {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - centre[i]) * (x[i] - centre[i]);
    return s;
  }
};

}  // namespace

// A problem made in a scope that has ended still answers through its AnyProblem: the erased
// form owns the problem, and the tuning problem owns (a share of) its evaluator.
TEST(ProblemLifetime, ErasedProblemOutlivesItsScope) {
  ehs::AnyProblem a;
  {
    const Quadratic q{{0.25, -0.5}};
    a = ehs::make_any(q);
  }
  const std::vector<double> x = {0.0, 0.0};
  EXPECT_DOUBLE_EQ(a.fitness(x), 0.25 * 0.25 + 0.5 * 0.5);

  const ehs::Config c = ehs::load_config(src("configs/paper/sm_sat_equal_grid.json"));
  ehs::AnyProblem t;
  std::vector<double> x0;
  double f0 = 0;
  {
    const ehs::Parameterization par(*c.fuzzy, c.tuning, c.file);
    const ehs::Evaluator ev(par, ehs::training_scenarios(c), ehs::objective_spec(c), 1);
    x0 = par.start();
    f0 = ev.evaluate(x0).objective;
    const ehs::TuningProblem prob(ev, true);  // a copy of ev, shared
    t = ehs::make_any(prob);
  }
  EXPECT_EQ(t.fitness(x0), f0);  // bit for bit
  std::vector<double> cons(t.num_constraints);
  t.constraints(x0, cons);
  for (double v : cons) EXPECT_LE(v, 0.0);

  // Sharing one evaluator between problems (what the multi-start does) keeps it alive too.
  ehs::AnyProblem s;
  {
    auto shared = std::make_shared<const ehs::Evaluator>(ehs::Parameterization(*c.fuzzy, c.tuning, c.file),
                                                         ehs::training_scenarios(c), ehs::objective_spec(c), 1);
    s = ehs::make_any(ehs::TuningProblem(shared, false));
  }
  EXPECT_EQ(s.fitness(x0), f0);
}
