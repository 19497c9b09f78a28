// tuning.constraints: real inequality constraints on chattering, effort and max |e| (issue 12).
// Each constraint is checked where it matters: by re-simulating the returned point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/tuner.hpp"

namespace {

namespace fs = std::filesystem;

std::string paper(const std::string& f) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + f; }

ehs::TuneOptions quick(const std::string& method, int evals) {
  ehs::TuneOptions o;
  o.method = method;
  o.threads = 2;
  o.seed = 3;
  o.stop.max_evals = evals;
  return o;
}

/// The SM preset with `tuning` replaced.
ehs::Config sm_with(const nlohmann::json& tuning) {
  nlohmann::json j = ehs::read_json_file(paper("sm_sat_equal.json"));
  j["tuning"] = tuning;
  return ehs::parse_config(j, "sm_constrained.json");
}

/// The ConfigError message of `f()`, or "no error".
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ehs::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

double simulated_chattering(const ehs::Config& c, const ehs::FuzzySpec& f) {
  ehs::Config x = c;
  x.fuzzy = f;
  return ehs::run_config(x).chattering;
}

// COBYLA and ISRES natively, BOBYQA under AUGLAG. Unconstrained, each of them raises the
// chattering well above the heuristic set's within the same budget (COBYLA 297, ISRES 140,
// BOBYQA 106 V/s against 54.9 V/s), so the constraint is active.
class ConstraintHolds : public ::testing::TestWithParam<const char*> {};

TEST_P(ConstraintHolds, AtTheReturnedPointByReSimulation) {
  const std::string m = GetParam();
  const ehs::Config c = sm_with({{"constraints", {{"chattering_max", "reference"}}}});
  const ehs::Config plain = sm_with(nlohmann::json::object());
  const auto d = ehs::to_json(ehs::tune(c, quick(m, 60)));
  const auto u = ehs::to_json(ehs::tune(plain, quick(m, 60)));
  const double limit = simulated_chattering(c, *c.reference);
  ASSERT_TRUE(d["feasible"].get<bool>()) << m;
  const auto& it = d["constraints"]["items"][0];
  EXPECT_EQ(it["name"], "chattering_max");
  EXPECT_EQ(it["limit"].get<double>(), limit);  // "reference" = the heuristic set on the same scenario
  EXPECT_EQ(it["reference"]["margin"].get<double>(), 0.0);
  const ehs::Config back = ehs::parse_config(d, "tuned.json");
  const double ch = ehs::run_config(back).chattering;
  EXPECT_LE(ch, limit * (1 + 1e-9)) << m;
  EXPECT_EQ(it["tuned"]["value"].get<double>(), ch);
  EXPECT_DOUBLE_EQ(it["tuned"]["margin"].get<double>(), limit - ch);
  // The constraint is active: without it the same search ends far above the limit.
  EXPECT_GT(u["tuned"]["metrics"]["chattering"].get<double>(), 1.5 * limit) << m;
  // And it does no worse than the (feasible) start within the limit; the local methods improve
  // on it (60 evaluations are ISRES's first population only).
  if (m == "isres") {
    EXPECT_LE(d["tuned"]["metrics"]["mse"].get<double>(), d["start"]["metrics"]["mse"].get<double>());
  } else {
    EXPECT_LT(d["tuned"]["metrics"]["mse"].get<double>(), d["start"]["metrics"]["mse"].get<double>()) << m;
  }
  if (m == "bobyqa") {
    EXPECT_NE(d["stop_reason"].get<std::string>().find("auglag(bobyqa)"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ConstraintHolds, ::testing::Values("cobyla", "isres", "bobyqa"));

TEST(Constraints, EffortAndMaxErrorLimitsHold) {
  // Effort within +10 % of the heuristic's and max |e| below the start's, together with chattering.
  const ehs::Config c = sm_with({{"constraints",
                                  {{"chattering_max", "reference"}, {"effort_max", {{"reference", 1.1}}},
                                   {"max_abs_e_max", {{"start", 1.0}}}}}});
  const auto d = ehs::to_json(ehs::tune(c, quick("cobyla", 60)));
  ASSERT_TRUE(d["feasible"].get<bool>());
  const ehs::Metrics m = ehs::run_config(ehs::parse_config(d, "tuned.json"));
  ehs::Config ref = c;
  ref.fuzzy = c.reference;
  const ehs::Metrics mr = ehs::run_config(ref), ms = ehs::run_config(c);
  const auto& items = d["constraints"]["items"];
  ASSERT_EQ(items.size(), 3u);
  EXPECT_DOUBLE_EQ(items[1]["limit"].get<double>(), 1.1 * mr.effort);
  EXPECT_EQ(items[2]["limit"].get<double>(), ms.max_abs_e);
  EXPECT_LE(m.chattering, mr.chattering * (1 + 1e-9));
  EXPECT_LE(m.effort, 1.1 * mr.effort * (1 + 1e-9));
  EXPECT_LE(m.max_abs_e, ms.max_abs_e * (1 + 1e-9));
}

TEST(Constraints, InfeasibleProblemIsFlaggedNotReportedAsSuccess) {
  const ehs::Config c = sm_with({{"constraints", {{"chattering_max", 0.01}}}});  // below anything reachable
  const auto d = ehs::to_json(ehs::tune(c, quick("cobyla", 30)));
  EXPECT_FALSE(d["feasible"].get<bool>());
  EXPECT_FALSE(d["constraints"]["items"][0]["tuned"]["holds"].get<bool>());
  EXPECT_LT(d["constraints"]["items"][0]["tuned"]["margin"].get<double>(), 0.0);
  EXPECT_NE(ehs::infeasibility(d).find("no feasible point found (chattering_max 0.01 V/s"), std::string::npos)
      << ehs::infeasibility(d);
}

TEST(Constraints, CeresMethodsRefuseAConstrainedConfig) {
  const ehs::Config c = sm_with({{"constraints", {{"chattering_max", 60}}}});
  try {
    ehs::check_tunable(c, "ceres-lm");
    FAIL() << "no error";
  } catch (const ehs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/tuning/constraints: are not supported by ceres-lm"), std::string::npos) << e.what();
  }
}

TEST(Constraints, ConfigRoundTripsAndLeavesOtherConfigsHashesAlone) {
  const ehs::Config c = sm_with({{"constraints", {{"chattering_max", "reference"}, {"effort_max", {{"start", 1.1}}},
                                                  {"max_abs_e_max", 0.05}}},
                                 {"replicas", 8}, {"replica_aggregate", "max"}});
  const nlohmann::json j = ehs::to_json(c);
  EXPECT_EQ(j["tuning"]["constraints"]["chattering_max"], "reference");
  EXPECT_EQ(j["tuning"]["constraints"]["effort_max"]["start"], 1.1);
  EXPECT_EQ(j["tuning"]["constraints"]["max_abs_e_max"], 0.05);
  EXPECT_EQ(j["tuning"]["replicas"], 8);
  EXPECT_EQ(ehs::to_json(ehs::parse_config(j, "x.json")), j);
  // A config without the new keys resolves exactly as before (its config hash is unchanged).
  const ehs::Config plain = ehs::load_config(paper("sm_sat_equal.json"));
  EXPECT_FALSE(ehs::to_json(plain)["tuning"].contains("constraints"));
  EXPECT_FALSE(ehs::to_json(plain)["tuning"].contains("replicas"));
}

TEST(Constraints, BadLimitsAreOneLineErrors) {
  auto msg = [](const nlohmann::json& tuning, bool with_reference = true) {
    nlohmann::json j = ehs::read_json_file(paper("sm_sat_equal.json"));
    if (!with_reference) j.erase("reference");
    j["tuning"] = tuning;
    return error_of([&] { ehs::parse_config(j, "c.json"); });
  };
  EXPECT_NE(msg({{"constraints", {{"chattering_max", "heuristic"}}}})
                .find("c.json: /tuning/constraints/chattering_max: is \"heuristic\" (expected a number > 0 in V/s"),
            std::string::npos);
  EXPECT_NE(msg({{"constraints", {{"chattering_max", "reference"}}}}, false).find("but the config has no reference section"),
            std::string::npos);
  EXPECT_NE(msg({{"constraints", {{"effort_max", -1}}}}).find("/tuning/constraints/effort_max: "), std::string::npos);
  EXPECT_NE(msg({{"constraints", {{"effort_max", {{"reference", 0}}}}}}).find("/tuning/constraints/effort_max/reference: "),
            std::string::npos);
  EXPECT_NE(msg({{"constraints", {{"chatering_max", 1}}}}).find("did you mean \"chattering_max\""), std::string::npos);
  EXPECT_NE(msg({{"replicas", 0}}).find("/tuning/replicas: is 0 (expected an integer from 1 to 64)"), std::string::npos);
  EXPECT_NE(msg({{"replica_aggregate", "mode"}}).find("/tuning/replica_aggregate: "), std::string::npos);
}

TEST(Constraints, ContinuationClimbsFromTheUncompensatedLoopToTheLimit) {
  const ehs::Config c = sm_with({{"constraints", {{"chattering_max", "reference"}}}, {"continuation", 3}});
  const auto d = ehs::to_json(ehs::tune(c, quick("cobyla", 40)));
  const auto& steps = d["continuation"]["steps"];
  ASSERT_EQ(steps.size(), 2u);  // one intermediate level, then the limit
  ehs::Config none = c;
  none.fuzzy.reset();
  const double c0 = ehs::run_config(none).chattering, limit = simulated_chattering(c, *c.reference);
  EXPECT_EQ(d["continuation"]["uncompensated_chattering"].get<double>(), c0);
  EXPECT_DOUBLE_EQ(steps[0]["level"].get<double>(), c0 + 0.5 * (limit - c0));
  EXPECT_EQ(steps[1]["level"].get<double>(), limit);
  EXPECT_LE(steps[0]["chattering"].get<double>(), steps[0]["level"].get<double>() * (1 + 1e-9));
  // Each level starts from the one below: the last search's first evaluation is the previous
  // level's result (feasible for it), so the MSE only falls.
  ASSERT_GE(d["history"].size(), 1u);
  EXPECT_EQ(d["history"][0][0], 1);
  EXPECT_EQ(d["history"][0][1].get<double>(), steps[0]["mse"].get<double>());
  EXPECT_LE(steps[1]["mse"].get<double>(), steps[0]["mse"].get<double>());
  EXPECT_EQ(d["evaluations"].get<long>(), steps[0]["evaluations"].get<long>() + steps[1]["evaluations"].get<long>());
  ASSERT_TRUE(d["feasible"].get<bool>());
  EXPECT_LE(ehs::run_config(ehs::parse_config(d, "tuned.json")).chattering, limit * (1 + 1e-9));
  // The start reported is the config's own set, and the config as given (continuation included).
  EXPECT_EQ(d["start"]["metrics"]["mse"].get<double>(), ehs::run_config(c).mse);
  EXPECT_EQ(d["config"]["tuning"]["continuation"], 3);
  EXPECT_EQ(d["config_hash"], ehs::config_hash(c));
}

// tuning.profile "deploy": the measured settings of results/deploy/README.md, expanded at parse
// time per config (reference or start, paired or grid, FL or SM), each key overridable, and
// written back expanded, so that a resolved config means the same without the profile.
TEST(TuningProfile, DeployExpandsToTheMeasuredSettingsPerConfig) {
  auto with = [](const std::string& file, const nlohmann::json& tuning, bool drop_reference = false) {
    nlohmann::json j = ehs::read_json_file(paper(file));
    if (drop_reference) j.erase("reference");
    j["tuning"] = tuning;
    return ehs::parse_config(j, file);
  };
  using B = ehs::ConstraintLimit::Basis;
  const ehs::Config fl = with("fl_equal.json", {{"profile", "deploy"}});
  EXPECT_EQ(fl.tuning.profile, ehs::TuningProfile::deploy);
  EXPECT_FALSE(fl.tuning.odd);
  EXPECT_EQ(fl.tuning.chattering_max.basis, B::reference);
  EXPECT_EQ(fl.tuning.chattering_max.value, 1.0);
  EXPECT_EQ(fl.tuning.effort_max.basis, B::reference);
  EXPECT_EQ(fl.tuning.effort_max.value, 1.1);
  EXPECT_FALSE(fl.tuning.max_abs_e_max.set());
  EXPECT_EQ(fl.tuning.replicas, 8);
  EXPECT_EQ(fl.tuning.continuation, 6);
  const ehs::Config sm = with("sm_sat_equal.json", {{"profile", "deploy"}});
  EXPECT_EQ(sm.tuning.replicas, 8);
  EXPECT_EQ(sm.tuning.continuation, 0);  // SM: one search (its searches end on the effort limit)
  const ehs::Config grid = with("fl_equal_grid.json", {{"profile", "deploy"}});
  EXPECT_EQ(grid.tuning.replicas, 1);    // the grid loops are not chaotic
  EXPECT_EQ(grid.tuning.continuation, 0);
  const ehs::Config no_ref = with("fl_equal.json", {{"profile", "deploy"}}, true);
  EXPECT_EQ(no_ref.tuning.chattering_max.basis, B::start);
  EXPECT_EQ(no_ref.tuning.effort_max.basis, B::start);
  EXPECT_TRUE(fl.tuning.limits_from_profile);
  EXPECT_TRUE(fl.tuning.replicas_from_profile);
  // Explicit keys win; each limit given replaces the profile's and the others stay (so a batch's
  // merge patch of one limit keeps the rest); false removes one, "constraints": false all, and the
  // profile's continuation goes with the chattering limit.
  const ehs::Config own = with("fl_equal.json", {{"profile", "deploy"}, {"symmetry", "odd"}, {"replicas", 4},
                                                 {"constraints", {{"chattering_max", 100}}}});
  EXPECT_TRUE(own.tuning.odd);
  EXPECT_EQ(own.tuning.replicas, 4);
  EXPECT_FALSE(own.tuning.replicas_from_profile);
  EXPECT_EQ(own.tuning.chattering_max.basis, B::value);
  EXPECT_EQ(own.tuning.effort_max.basis, B::reference);
  EXPECT_EQ(own.tuning.effort_max.value, 1.1);
  EXPECT_TRUE(own.tuning.limits_from_profile);
  EXPECT_EQ(own.tuning.continuation, 6);
  const ehs::Config keep = with("fl_equal.json", {{"profile", "deploy"}, {"constraints", nlohmann::json::object()}});
  EXPECT_EQ(ehs::to_json(keep), ehs::to_json(fl));
  const ehs::Config one = with("fl_equal.json", {{"profile", "deploy"}, {"constraints", {{"effort_max", false}}}});
  EXPECT_TRUE(one.tuning.chattering_max.set());
  EXPECT_FALSE(one.tuning.effort_max.set());
  const ehs::Config none = with("fl_equal.json", {{"profile", "deploy"}, {"constraints", false}});
  EXPECT_FALSE(none.tuning.has_constraints());
  EXPECT_FALSE(none.tuning.limits_from_profile);
  EXPECT_EQ(none.tuning.continuation, 0);
  const ehs::Config mine = with("fl_equal.json", {{"profile", "deploy"},
                                                  {"constraints", {{"chattering_max", 90}, {"effort_max", 12}}}});
  EXPECT_FALSE(mine.tuning.limits_from_profile);
  // Keys set to the study's values beside the profile: written as the study defaults are (left
  // out), and read back to the same tuning and config hash.
  for (const nlohmann::json& t : {nlohmann::json{{"profile", "deploy"}, {"replicas", 1}},
                                  nlohmann::json{{"profile", "deploy"}, {"continuation", 0}},
                                  nlohmann::json{{"profile", "deploy"}, {"constraints", false}},
                                  nlohmann::json{{"profile", "deploy"}, {"symmetry", "odd"}}}) {
    const ehs::Config x = with("fl_equal.json", t);
    const nlohmann::json w = ehs::to_json(x);
    EXPECT_EQ(ehs::to_json(ehs::parse_config(w, "x.json")), w) << t.dump();
    EXPECT_EQ(ehs::config_hash(ehs::parse_config(w, "x.json")), ehs::config_hash(x)) << t.dump();
  }
  EXPECT_EQ(with("fl_equal.json", {{"profile", "deploy"}, {"replicas", 1}}).tuning.replicas, 1);
  EXPECT_EQ(with("fl_equal.json", {{"profile", "deploy"}, {"continuation", 0}}).tuning.continuation, 0);
  // Written back expanded: the resolved config reads the same without the profile key.
  const nlohmann::json j = ehs::to_json(fl);
  EXPECT_FALSE(j["tuning"].contains("profile"));
  EXPECT_EQ(j["tuning"]["symmetry"], "free");
  EXPECT_EQ(j["tuning"]["continuation"], 6);
  EXPECT_EQ(ehs::to_json(ehs::parse_config(j, "x.json")), j);
  EXPECT_EQ(ehs::config_hash(ehs::parse_config(j, "x.json")), ehs::config_hash(fl));
  // "study" is the default: the same resolved config as no tuning section at all.
  EXPECT_EQ(ehs::to_json(with("fl_equal.json", {{"profile", "study"}})), ehs::to_json(ehs::load_config(paper("fl_equal.json"))));
}

TEST(TuningProfile, BadProfileAndCeresWithTheDeployProfileAreOneLineErrors) {
  nlohmann::json j = ehs::read_json_file(paper("fl_equal.json"));
  j["tuning"] = {{"profile", "deplyo"}};
  const std::string bad = error_of([&] { ehs::parse_config(j, "c.json"); });
  EXPECT_NE(bad.find("c.json: /tuning/profile: is \"deplyo\""), std::string::npos) << bad;
  EXPECT_NE(bad.find("did you mean \"deploy\""), std::string::npos) << bad;
  auto ceres_error = [&](const nlohmann::json& tuning) {
    j["tuning"] = tuning;
    return error_of([&] { ehs::check_tunable(ehs::parse_config(j, "c.json"), "ceres-lm"); });
  };
  EXPECT_EQ(ceres_error({{"profile", "deploy"}}),
            "c.json: /tuning/constraints: are not supported by ceres-lm, and \"profile\": \"deploy\" sets them (expected "
            "no constraints with a Ceres method; use cobyla, isres or another NLopt method, or \"constraints\": false)");
  EXPECT_EQ(ceres_error({{"profile", "deploy"}, {"constraints", {{"chattering_max", 90}, {"effort_max", 12}}}}),
            "c.json: /tuning/constraints: are not supported by ceres-lm (expected no constraints with a Ceres method; "
            "use cobyla, isres or another NLopt method)");
  EXPECT_EQ(ceres_error({{"profile", "deploy"}, {"constraints", false}}),
            "c.json: /tuning/replicas: is 8 (the \"deploy\" profile's for paired rules), not supported by ceres-lm "
            "(expected 1 with a Ceres method; use an NLopt method, or \"replicas\": 1)");
  EXPECT_EQ(ceres_error({{"profile", "deploy"}, {"constraints", false}, {"replicas", 1}}), "no error");
  EXPECT_NE(ceres_error({{"profile", "deploy"}, {"constraints", true}}).find("c.json: /tuning/constraints: is a boolean (expected an object of chattering_max, effort_max, max_abs_e_max, or false"),
            std::string::npos);
}

// The bundled default config tunes with the deploy profile: what the README's first command runs.
TEST(TuningProfile, TheBundledDefaultConfigUsesTheDeployProfile) {
  const ehs::Config c = ehs::load_config(std::string(EHS_SOURCE_DIR) + "/configs/default.json");
  EXPECT_EQ(c.tuning.profile, ehs::TuningProfile::deploy);
  EXPECT_EQ(c.tuning.chattering_max.basis, ehs::ConstraintLimit::Basis::reference);
  EXPECT_EQ(c.tuning.replicas, 8);
}

// --- the CLI end to end ---

class ConstraintCli : public ::testing::Test {
 protected:
  void write(const std::string& name, const nlohmann::json& tuning) {
    nlohmann::json j = ehs::read_json_file(paper("sm_sat_equal.json"));
    j["tuning"] = tuning;
    ehs_test::spit(dir_ / name, j.dump(1));
  }
  ehs_test::TempDir tmp_{"ehs_constraint"};
  const fs::path& dir_ = tmp_.path();
};

TEST_F(ConstraintCli, ConstrainedTunedJsonReplaysToTheMetricsItReports) {
  write("c.json", {{"constraints", {{"chattering_max", "reference"}}}});
  const auto t = ehs_test::run_cli_line("--method cobyla c.json --out tuned.json --max-evals 40 --threads 2", dir_);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto doc = nlohmann::json::parse(ehs_test::slurp(dir_ / "tuned.json"));
  const auto s = ehs_test::run_cli_line("simulate tuned.json", dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto m = nlohmann::json::parse(s.out);
  for (const char* k : {"mse", "chattering", "effort", "max_abs_e"}) EXPECT_EQ(m[k], doc["tuned"]["metrics"][k]) << k;
  EXPECT_EQ(m["chattering"], doc["constraints"]["items"][0]["tuned"]["value"]);
  EXPECT_TRUE(doc["feasible"].get<bool>());
}

TEST_F(ConstraintCli, InfeasibleExitsOneWithOneLineAndACompleteJson) {
  write("inf.json", {{"constraints", {{"chattering_max", 0.01}}}});
  const auto t = ehs_test::run_cli_line("--method cobyla inf.json --out tuned.json --max-evals 20 --threads 2 --quiet", dir_);
  EXPECT_EQ(t.exit_code, 1);
  EXPECT_EQ(std::count(t.err.begin(), t.err.end(), '\n'), 1) << t.err;
  EXPECT_EQ(t.err.rfind("ehstune: error: inf.json: /tuning/constraints: no feasible point found (chattering_max 0.01 V/s", 0), 0u)
      << t.err;
  const auto doc = nlohmann::json::parse(ehs_test::slurp(dir_ / "tuned.json"));
  EXPECT_FALSE(doc["feasible"].get<bool>());
  EXPECT_TRUE(doc["complete"].get<bool>());
  for (const char* k : {"config", "start", "tuned", "reference", "constraints", "fresh_perturbations", "parameters", "history"})
    EXPECT_TRUE(doc.contains(k)) << k;
}

TEST_F(ConstraintCli, AnUnconstrainedTuneThatChattersSaysHowToBoundIt) {
  write("free.json", nlohmann::json::object());
  const auto t = ehs_test::run_cli_line("--method cobyla free.json --out tuned.json --max-evals 60 --threads 2", dir_);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto doc = nlohmann::json::parse(ehs_test::slurp(dir_ / "tuned.json"));
  const double tuned = doc["tuned"]["metrics"]["chattering"], ref = doc["reference"]["metrics"]["chattering"];
  ASSERT_GT(tuned, 1.1 * ref);  // the unconstrained SM search raises chattering well above the heuristic's
  EXPECT_NE(t.err.find("note: the tuned set chatters "), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("\"tuning\": {\"profile\": \"deploy\"} bounds chattering"), std::string::npos) << t.err;
  // Under the deploy profile the same config stays within the reference's chattering: no note.
  write("deploy.json", {{"profile", "deploy"}, {"replicas", 1}});
  const auto d = ehs_test::run_cli_line("--method cobyla deploy.json --out d.json --max-evals 60 --threads 2", dir_);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(d.err.find("note: "), std::string::npos) << d.err;
  const auto dd = nlohmann::json::parse(ehs_test::slurp(dir_ / "d.json"));
  EXPECT_LE(dd["tuned"]["metrics"]["chattering"].get<double>(), dd["reference"]["metrics"]["chattering"].get<double>());
  EXPECT_TRUE(dd["feasible"].get<bool>());
}

// The README's first command on the bundled config (deploy profile: FL + paired rules, 8
// replicas, 5 levels), on a small budget: feasible, the expanded keys in the tuned JSON's
// config (not the profile), and the result replays to what it reports.
TEST_F(ConstraintCli, TheBundledDefaultConfigTunesFeasiblyAndReplays) {
  fs::copy_file(std::string(EHS_SOURCE_DIR) + "/configs/default.json", dir_ / "default.json");
  const auto t = ehs_test::run_cli_line("--method cobyla default.json --out d.json --max-evals 8 --threads 2", dir_);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.err.find("note: "), std::string::npos) << t.err;
  const auto d = nlohmann::json::parse(ehs_test::slurp(dir_ / "d.json"));
  EXPECT_TRUE(d["feasible"].get<bool>());
  const auto& tuning = d["config"]["tuning"];
  EXPECT_FALSE(tuning.contains("profile"));
  EXPECT_EQ(tuning["symmetry"], "free");
  EXPECT_EQ(tuning["replicas"], 8);
  EXPECT_EQ(tuning["continuation"], 6);
  EXPECT_EQ(tuning["constraints"]["chattering_max"], "reference");
  EXPECT_EQ(d["continuation"]["steps"].size(), 5u);
  EXPECT_LE(d["tuned"]["metrics"]["chattering"].get<double>(), d["reference"]["metrics"]["chattering"].get<double>());
  // 8 evaluations a level leave the chain at the uncompensated loop (0.112 m²), above the start
  // set (0.0139 m², within the limits): the last level is searched again from the start set and
  // that result returned, so the chain is never worse than a feasible start.
  EXPECT_LT(d["tuned"]["metrics"]["mse"].get<double>(), d["start"]["metrics"]["mse"].get<double>());
  ASSERT_TRUE(d["continuation"].contains("from_start"));
  EXPECT_TRUE(d["continuation"]["from_start"]["returned"].get<bool>());
  EXPECT_EQ(d["continuation"]["from_start"]["mse"], d["tuned"]["metrics"]["mse"]);
  EXPECT_GT(d["continuation"]["steps"][4]["mse"].get<double>(), d["start"]["metrics"]["mse"].get<double>());
  EXPECT_EQ(ehs::to_json(ehs::tune_result_from_json(d, "d.json")), d);  // "from_start" reads back
  const auto s = ehs_test::run_cli_line("simulate d.json", dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out)["mse"], d["tuned"]["metrics"]["mse"]);
}

TEST_F(ConstraintCli, CeresRefusesAConstrainedConfigWithExitTwo) {
  write("c.json", {{"constraints", {{"chattering_max", 60}}}});
  const auto t = ehs_test::run_cli_line("--method ceres-lm c.json --out tuned.json --max-evals 20", dir_);
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_EQ(t.err,
            "ehstune: error: c.json: /tuning/constraints: are not supported by ceres-lm (expected no constraints with a "
            "Ceres method; use cobyla, isres or another NLopt method)\n");
  EXPECT_FALSE(fs::exists(dir_ / "tuned.json"));
}

}  // namespace
