// The Dakota analysis driver: parameters files in Dakota's formats (tests/data/dakota/, written
// the way Dakota writes them), the variables/responses mapping, and `ehstune dakota-driver` end
// to end (exit codes, one-line errors, no results file on bad input, FAIL on divergence).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/dakota/driver.hpp"
#include "ehs/dakota/params.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/tuner.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ehs_test;
using ehs::dakota::EvalResults;
using ehs::dakota::ParamsFile;
using ehs::dakota::ParamsFormat;

const std::string kData = std::string(EHS_SOURCE_DIR) + "/tests/data/dakota/";
const std::string kFlEqual = std::string(EHS_SOURCE_DIR) + "/configs/paper/fl_equal.json";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) v.push_back(l);
  return v;
}

std::string message_of(const std::string& text, const std::string& file) {
  try {
    ehs::dakota::parse_params(text, file);
  } catch (const ehs::ConfigError& e) {
    return e.what();
  }
  return "";
}

// ---- the file formats ----

TEST(DakotaParams, StandardAndApreproFormatsParseToTheSameSet) {
  const ParamsFile s = ehs::dakota::read_params(kData + "fl_start.in");
  const ParamsFile a = ehs::dakota::read_params(kData + "fl_start.aprepro.in");
  EXPECT_EQ(s.format, ParamsFormat::standard);
  EXPECT_EQ(a.format, ParamsFormat::aprepro);
  ASSERT_EQ(s.sets.size(), 1u);
  ASSERT_EQ(a.sets.size(), 1u);
  const auto& x = s.sets[0];
  const auto& y = a.sets[0];
  ASSERT_EQ(x.variables.size(), 9u);
  ASSERT_EQ(y.variables.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(x.variables[i].descriptor, y.variables[i].descriptor);
    EXPECT_EQ(x.variables[i].value, y.variables[i].value);
    EXPECT_EQ(x.variables[i].line, i + 2);
  }
  EXPECT_EQ(x.variables[0].descriptor, "centers_e_4_3");
  EXPECT_EQ(x.variables[8].value, "1.5000000000000000e+01");
  ASSERT_EQ(x.functions.size(), 5u);
  ASSERT_EQ(y.functions.size(), 5u);
  const char* names[] = {"objective", "mse", "chattering", "effort", "diverged"};
  const int asv[] = {1, 1, 0, 1, 1};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(x.functions[i].descriptor, names[i]);
    EXPECT_EQ(y.functions[i].descriptor, names[i]);
    EXPECT_EQ(x.functions[i].asv, asv[i]);
    EXPECT_EQ(y.functions[i].asv, asv[i]);
  }
  EXPECT_EQ(x.derivative_variables, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(y.derivative_variables, x.derivative_variables);
  EXPECT_TRUE(x.analysis_components.empty());
  EXPECT_EQ(x.eval_id, "1");
  EXPECT_EQ(y.eval_id, "1");
  EXPECT_EQ(x.metadata, 0u);
}

TEST(DakotaParams, StringValuesAnalysisComponentsAndMetadata) {
  // As Dakota 6.16 writes them (the dakota.interfacing test files): a string variable with a
  // space, two analysis components, one metadata field.
  const std::string standard =
      "                                          3 variables\n"
      "                      7.488318331306800e-01 x1\n"
      "                      2.188638686202466e-01 x2\n"
      "                                    foo bar dussv_1\n"
      "                                          1 functions\n"
      "                                          1 ASV_1:response_fn_1\n"
      "                                          2 derivative_variables\n"
      "                                          1 DVV_1:x1\n"
      "                                          2 DVV_2:x2\n"
      "                                          2 analysis_components\n"
      "                                        a b AC_1:first.sh\n"
      "                                          b AC_2:first.sh\n"
      "                                          1 eval_id\n"
      "                                          1 metadata\n"
      "                                    seconds MD_1\n";
  const std::string aprepro =
      "                    { DAKOTA_VARS     =                      3 }\n"
      "                    { x1              =  7.488318331306800e-01 }\n"
      "                    { x2              =  2.188638686202466e-01 }\n"
      "                    { dussv_1         =                      \"foo bar\" }\n"
      "                    { DAKOTA_FNS      =                      1 }\n"
      "                    { ASV_1:response_fn_1 =                      1 }\n"
      "                    { DAKOTA_DER_VARS =                      2 }\n"
      "                    { DVV_1:x1        =                      1 }\n"
      "                    { DVV_2:x2        =                      2 }\n"
      "                    { DAKOTA_AN_COMPS =                      2 }\n"
      "                    { AC_1:first.sh   =                      \"a b\" }\n"
      "                    { AC_2:first.sh   =                      \"b\" }\n"
      "                    { DAKOTA_EVAL_ID  =                      1 }\n"
      "                    { DAKOTA_METADATA =                      1 }\n"
      "                    { MD_1            =                      \"seconds\" }\n";
  for (const std::string* text : {&standard, &aprepro}) {
    const ParamsFile p = ehs::dakota::parse_params(*text, "params.in");
    ASSERT_EQ(p.sets.size(), 1u);
    const auto& s = p.sets[0];
    ASSERT_EQ(s.variables.size(), 3u);
    EXPECT_EQ(s.variables[0].descriptor, "x1");
    EXPECT_EQ(s.variables[0].value, "7.488318331306800e-01");
    EXPECT_EQ(s.variables[2].descriptor, "dussv_1");
    EXPECT_EQ(s.variables[2].value, "foo bar");
    EXPECT_EQ(s.functions.at(0).descriptor, "response_fn_1");
    EXPECT_EQ(s.analysis_components, (std::vector<std::string>{"a b", "b"}));
    EXPECT_EQ(s.eval_id, "1");
    EXPECT_EQ(s.metadata, 1u);
  }
}

TEST(DakotaParams, OlderFilesWithoutTagsEvalIdOrMetadata) {
  // Dakota 5 style (the manual's mapping example): ASV tags without response labels, no
  // eval_id, no metadata. It parses; the driver then asks for descriptors.
  const std::string text =
      "                    2 variables\n"
      "1.500000000000000e+00 cdv_1\n"
      "1.500000000000000e+00 cdv_2\n"
      "                    3 functions\n"
      "                    1 ASV_1\n"
      "                    0 ASV_2\n"
      "                    1 ASV_3\n"
      "                    2 derivative_variables\n"
      "                    1 DVV_1\n"
      "                    2 DVV_2\n"
      "                    0 analysis_components\n";
  const ParamsFile p = ehs::dakota::parse_params(text, "params.in");
  ASSERT_EQ(p.sets.size(), 1u);
  EXPECT_EQ(p.sets[0].functions.size(), 3u);
  EXPECT_EQ(p.sets[0].functions[1].asv, 0);
  EXPECT_EQ(p.sets[0].functions[0].descriptor, "");
  EXPECT_EQ(p.sets[0].eval_id, "");
  // Dakota 6.15: eval_id, no metadata block.
  const ParamsFile q = ehs::dakota::read_params(kData + "fl_plant.in");
  ASSERT_EQ(q.sets.size(), 1u);
  EXPECT_EQ(q.sets[0].eval_id, "7");
  EXPECT_EQ(q.sets[0].variables.at(1).descriptor, "plant.Ps");
}

TEST(DakotaParams, BatchFileHoldsSeveralSets) {
  const ParamsFile p = ehs::dakota::read_params(kData + "fl_batch.in");
  ASSERT_EQ(p.sets.size(), 2u);
  EXPECT_EQ(p.sets[0].eval_id, "1:1");
  EXPECT_EQ(p.sets[1].eval_id, "1:2");
  EXPECT_EQ(p.sets[1].variables.at(0).descriptor, "outputs_6");
  EXPECT_EQ(p.sets[1].line, 26u);
}

TEST(DakotaParams, MalformedFilesAreOneLineErrorsWithTheLine) {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"", "p.in:1: is empty (expected a Dakota parameters file"},
      {"2 variables\n1.0 x\n", "p.in:3: the file ends here (expected \"value descriptor\" for variable 2 of 2; truncated file?)"},
      {"1 variables\n1.0 x\n1 functions\n9 ASV_1:mse\n", "p.in:4: has the active set code \"9\" (expected 0 to 7)"},
      {"1 variables\n1.0 x\n1 functions\n1 ASV_2:mse\n", "p.in:4: has the tag \"ASV_2:mse\" (expected ASV_1:descriptor)"},
      {"1 variables\n1.0 x\n0 functions\n1 derivative_variables\n2 DVV_1:x\n",
       "p.in:5: has the derivative variable \"2\" (expected an index 1 to 1)"},
      {"one variables\n", "p.in:1: is \"one variables\" (expected \"N variables\" with N a whole number)"},
      {"1 variables\n1.0 x\n0 functions\n0 derivative_variables\n0 analysis_components\n1 eval_id\nstray\n",
       "p.in:7: is \"stray\" after a complete parameter set"},
      {"{ DAKOTA_VARS = 1 }\n{ x 1.0 }\n", "p.in:2: is \"{ x 1.0 }\" (expected \"{ descriptor = value }\" for variable 1 of 1)"},
      {"{ \"variables\": [] }\n", "p.in:1: is JSON (expected the standard or APREPRO parameters format"},
  };
  for (const auto& c : cases) {
    const std::string m = message_of(c.text, "p.in");
    EXPECT_EQ(m.rfind(c.message, 0), 0u) << "got: " << m << "\nexpected: " << c.message;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(DakotaParams, ResultsFileFormat) {
  EvalResults a;
  a.values = {{"mse", 0.013865466762651029}, {"samples", 31416}, {"diverged", 0}};
  EvalResults f;
  f.failed = true;
  EXPECT_EQ(ehs::dakota::format_results({a}, false), "0.013865466762651029 mse\n31416 samples\n0 diverged\n");
  EXPECT_EQ(ehs::dakota::format_results({f}, false), "FAIL\n");
  EXPECT_EQ(ehs::dakota::format_results({a, f}, true),
            "#\n0.013865466762651029 mse\n31416 samples\n0 diverged\n#\nFAIL\n");
}

TEST(DakotaParams, ParameterNamesBecomeDakotaIdentifiers) {
  EXPECT_EQ(ehs::dakota::dakota_identifier("centers_e[4]-[3]"), "centers_e_4_3");
  EXPECT_EQ(ehs::dakota::dakota_identifier("centers_de[1]-[0]"), "centers_de_1_0");
  EXPECT_EQ(ehs::dakota::dakota_identifier("centers_e[0]"), "centers_e_0");
  EXPECT_EQ(ehs::dakota::dakota_identifier("outputs[6]"), "outputs_6");
}

// ---- the mapping, through the library ----

ehs::Config modified(const std::string& file, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = ehs::to_json(ehs::load_config(file));
  edit(j);
  return ehs::parse_config(j, file);
}

double value_of(const EvalResults& r, const std::string& name) {
  for (const auto& [n, v] : r.values)
    if (n == name) return v;
  ADD_FAILURE() << "no response " << name;
  return NAN;
}

TEST(DakotaDriver, BaseValuesReproduceSimulateAndTheEvaluatorBitForBit) {
  const ehs::Config c = ehs::load_config(kFlEqual);
  const ehs::dakota::Driver d(c, {});
  const auto r = d.evaluate(ehs::dakota::read_params(kData + "fl_start.in"));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_FALSE(r[0].failed);
  // Only the requested (ASV != 0) responses, in the file's order: chattering (ASV 0) is omitted.
  ASSERT_EQ(r[0].values.size(), 4u);
  EXPECT_EQ(r[0].values[0].first, "objective");
  EXPECT_EQ(r[0].values[1].first, "mse");
  EXPECT_EQ(r[0].values[2].first, "effort");
  EXPECT_EQ(r[0].values[3].first, "diverged");
  const ehs::Metrics m = ehs::run_config(c);  // what `ehstune simulate` prints
  EXPECT_EQ(value_of(r[0], "mse"), m.mse);
  EXPECT_EQ(value_of(r[0], "effort"), m.effort);
  EXPECT_EQ(value_of(r[0], "objective"), m.mse);  // no weights, no scenarios: objective = MSE
  EXPECT_EQ(value_of(r[0], "diverged"), 0.0);
  // The tuner's Evaluator at the same free values gives the same number.
  const ehs::Parameterization par(*c.fuzzy, c.tuning, c.file);
  const ehs::Evaluator ev(par, ehs::training_scenarios(c), ehs::objective_spec(c), 1);
  const ehs::Evaluation e = ev.evaluate(par.start());
  EXPECT_EQ(value_of(r[0], "objective"), e.objective);
  EXPECT_EQ(value_of(r[0], "mse"), e.scenarios.at(0).mse);
  // The APREPRO file holds the same values: the same results.
  const auto ra = d.evaluate(ehs::dakota::read_params(kData + "fl_start.aprepro.in"));
  EXPECT_EQ(ehs::dakota::format_results(ra, false), ehs::dakota::format_results(r, false));
}

TEST(DakotaDriver, TheInitialPointAsDakotaWritesItGivesSimulatesMse) {
  // Dakota writes 16 significant digits: 0.039999999999999994 (the third e increment) arrives
  // as 3.999999999999999e-02, one unit in the last place away; the MSE is still the config's.
  const ehs::Config c = ehs::load_config(kFlEqual);
  const auto r = ehs::dakota::Driver(c, {}).evaluate(ehs::dakota::read_params(kData + "fl_start.dakota16.in"));
  EXPECT_EQ(value_of(r.at(0), "mse"), ehs::run_config(c).mse);
  EXPECT_EQ(value_of(r.at(0), "mse"), 0.013865466762651029);
}

TEST(DakotaExamples, InputsMatchTheDriverAndTheBaseConfig) {
  const std::string dir = std::string(EHS_SOURCE_DIR) + "/configs/dakota/";
  EXPECT_EQ(nlohmann::json::parse(slurp(dir + "fl_equal.json")), nlohmann::json::parse(slurp(kFlEqual)))
      << "configs/dakota/fl_equal.json is a copy of configs/paper/fl_equal.json";
  const ehs::dakota::Driver d(ehs::load_config(dir + "fl_equal.json"), {});
  // fl_coliny.in holds the --list block verbatim.
  const std::string coliny = slurp(dir + "fl_coliny.in");
  const auto listed = lines_of(d.variables_block("fl_equal.json"));
  int pasted = 0;
  for (const auto& l : listed)
    if (l.rfind("    ", 0) == 0) {
      EXPECT_NE(coliny.find(l + "\n"), std::string::npos) << l;
      ++pasted;
    }
  EXPECT_EQ(pasted, 4);
  EXPECT_NE(coliny.find("analysis_drivers = 'ehstune dakota-driver --config fl_equal.json'"), std::string::npos);
  // fl_uq_lhs.in: its variables are config keys the driver takes, its responses ehstune's.
  const std::string uq = slurp(dir + "fl_uq_lhs.in");
  for (const char* key : {"'plant.kv'", "'plant.Ps'"}) EXPECT_NE(uq.find(key), std::string::npos) << key;
  ehs::dakota::ParameterSet s;
  s.variables = {{"plant.kv", "2.7e-06", 1}, {"plant.Ps", "7.7e+06", 2}};
  EXPECT_EQ(d.config_for(s, "uq.in").spec.plant.kv, 2.7e-6);
  const auto names = d.response_names();
  for (const char* r : {"mse", "chattering", "effort", "max_abs_e", "objective"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), r), names.end()) << r;
    EXPECT_NE((uq + coliny).find("'" + std::string(r) + "'"), std::string::npos) << r;
  }
}

TEST(DakotaDriver, PlantValuesEqualSimulatingTheConfigWithThem) {
  const ehs::dakota::Driver d(ehs::load_config(kFlEqual), {});
  const auto r = d.evaluate(ehs::dakota::read_params(kData + "fl_plant.in"));
  ASSERT_FALSE(r.at(0).failed);
  const ehs::Config want = modified(kFlEqual, [](nlohmann::json& j) {
    j["plant"]["kv"] = 3.3e-6;
    j["plant"]["Ps"] = 6.5e6;
  });
  const ehs::Metrics m = ehs::run_config(want);
  EXPECT_EQ(value_of(r[0], "mse"), m.mse);
  EXPECT_EQ(value_of(r[0], "chattering"), m.chattering);
  EXPECT_NE(m.mse, ehs::run_config(ehs::load_config(kFlEqual)).mse);
  // The controller's nominal model follows the plant (as for a config with these values).
  const ehs::Config got = d.config_for(ehs::dakota::read_params(kData + "fl_plant.in").sets[0], "fl_plant.in");
  EXPECT_EQ(got.spec.model.params.Ps, 6.5e6);
  EXPECT_EQ(got.spec.model.params.kv, 3.3e-6);
}

TEST(DakotaDriver, OneFreeValueChangesOnlyItsGroup) {
  const ehs::Config base = ehs::load_config(kFlEqual);
  const ehs::dakota::Driver d(base, {});
  const ParamsFile p = ehs::dakota::read_params(kData + "fl_batch.in");
  const ehs::Config c = d.config_for(p.sets[1], p.file);  // outputs_6 = 20 only
  EXPECT_EQ(c.fuzzy->centers_e, base.fuzzy->centers_e);
  EXPECT_EQ(c.fuzzy->centers_de, base.fuzzy->centers_de);
  EXPECT_EQ(c.fuzzy->outputs, (std::vector<double>{-20, -3, -0.75, 0, 0.75, 3, 20}));
  const auto r = d.evaluate(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(value_of(r[1], "mse"), ehs::run_config(c).mse);
  EXPECT_NE(value_of(r[1], "mse"), value_of(r[0], "mse"));
  // A batch on two threads gives the same numbers as on one.
  ehs::dakota::DriverOptions two;
  two.threads = 2;
  EXPECT_EQ(ehs::dakota::format_results(ehs::dakota::Driver(base, two).evaluate(p), true),
            ehs::dakota::format_results(r, true));
}

TEST(DakotaDriver, DivergedRunIsFailOrItsValues) {
  const ehs::Config base = ehs::load_config(kFlEqual);
  const ParamsFile p = ehs::dakota::read_params(kData + "fl_diverge.in");
  std::vector<std::string> notes;
  const auto r = ehs::dakota::Driver(base, {}).evaluate(p, &notes);
  EXPECT_TRUE(r.at(0).failed);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("diverged"), std::string::npos) << notes[0];
  ehs::dakota::DriverOptions values;
  values.fail_on_divergence = false;
  const auto v = ehs::dakota::Driver(base, values).evaluate(p);
  ASSERT_FALSE(v.at(0).failed);
  EXPECT_EQ(value_of(v[0], "diverged"), 1.0);
  EXPECT_TRUE(std::isfinite(value_of(v[0], "mse")));
}

// ---- `ehstune dakota-driver` end to end ----

class DakotaCli : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(kFlEqual, dir_ / "fl_equal.json");
    for (const auto& e : fs::directory_iterator(kData)) fs::copy_file(e.path(), dir_ / e.path().filename());
  }
  TempDir tmp_{"ehs_dakota"};
  const fs::path& dir_ = tmp_.path();
};

TEST_F(DakotaCli, WritesTheResultsFileWithSimulatesMse) {
  const Cli r = run_cli_line("dakota-driver --config fl_equal.json fl_start.in results.out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  const auto lines = lines_of(slurp(dir_ / "results.out"));
  ASSERT_EQ(lines.size(), 4u);
  const Cli s = run_cli_line("simulate fl_equal.json", dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto m = nlohmann::json::parse(s.out);
  char want[64];
  std::snprintf(want, sizeof want, "%.17g", m["mse"].get<double>());
  EXPECT_EQ(lines[0], std::string(want) + " objective");
  EXPECT_EQ(lines[1], std::string(want) + " mse");
  EXPECT_EQ(std::strtod(lines[1].c_str(), nullptr), m["mse"].get<double>());  // %.17g: the exact double
  EXPECT_EQ(lines[2].substr(lines[2].find(' ')), " effort");
  EXPECT_EQ(lines[3], "0 diverged");
  // Nothing else left in the folder (the atomic write's temporary is gone).
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_NE(e.path().filename().string().rfind(".results.out", 0), 0u);
}

TEST_F(DakotaCli, ConfigFromTheEnvironmentAndApreproFiles) {
  const Cli a = run_cli_line("dakota-driver fl_start.aprepro.in a.out", dir_, {.env = {{"EHSTUNE_CONFIG", "fl_equal.json"}}});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Cli b = run_cli_line("dakota-driver --config fl_equal.json fl_start.in b.out", dir_);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(slurp(dir_ / "a.out"), slurp(dir_ / "b.out"));
  const Cli none = run_cli_line("dakota-driver fl_start.in c.out", dir_, {.env = {{"EHSTUNE_CONFIG", std::nullopt}}});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no base config (expected --config BASE.json, or the EHSTUNE_CONFIG"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir_ / "c.out"));
}

TEST_F(DakotaCli, BatchWritesOneBlockPerEvaluation) {
  const Cli r = run_cli_line("dakota-driver --config fl_equal.json --threads 2 fl_batch.in results.out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(slurp(dir_ / "results.out"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "#");
  EXPECT_EQ(lines[2], "#");
  EXPECT_EQ(lines[1].substr(lines[1].find(' ')), " mse");
  EXPECT_NE(lines[1], lines[3]);
}

TEST_F(DakotaCli, DivergedSimulationWritesFailAndExitsZero) {
  const Cli r = run_cli_line("dakota-driver --config fl_equal.json fl_diverge.in results.out", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "results.out"), "FAIL\n");
  EXPECT_NE(r.err.find("fl_diverge.in (evaluation 3): a training scenario diverged at"), std::string::npos) << r.err;
  const Cli v = run_cli_line("dakota-driver --config fl_equal.json --on-divergence penalty fl_diverge.in values.out", dir_);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const auto lines = lines_of(slurp(dir_ / "values.out"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "1 diverged");
}

TEST_F(DakotaCli, BadParametersFilesAreOneLineErrorsAndWriteNothing) {
  struct Case {
    std::string file, message;
  };
  const std::vector<Case> cases = {
      {"bad_truncated.in", "bad_truncated.in:14: the file ends here (expected \"code ASV_3:descriptor\" for response 3 of 5; truncated file?)"},
      {"bad_unknown_variable.in", "bad_unknown_variable.in:3: variable descriptor \"centres_e_5_4\" is neither a free parameter of fl_equal.json nor a numeric config key (expected a free parameter (centers_e_4_3, centers_e_5_4, centers_e_6_5, centers_de_4_3, centers_de_5_4, centers_de_6_5, outputs_4, outputs_5, outputs_6) or a dotted config key such as plant.kv; `ehstune dakota-driver --config fl_equal.json --list` prints them); did you mean \"centers_e_5_4\"?"},
      {"bad_value.in", "bad_value.in:8: variable \"outputs_4\" is \"0.75volts\" (expected a finite number)"},
      {"bad_gradient.in", "bad_gradient.in:13: response \"mse\" requests a gradient (ASV 3) (expected numerical_gradients or no_gradients in the Dakota responses block: ehstune returns values only)"},
      {"bad_hessian.in", "bad_hessian.in:15: response \"effort\" requests a Hessian (ASV 5) (expected no_hessians in the Dakota responses block: ehstune returns values only)"},
      {"bad_response.in", "bad_response.in:16: response descriptor \"diverge\" is not an ehstune response (expected one of objective, mse, rmse, std_x, max_abs_e, iae, effort, chattering, max_abs_u, samples, diverged, diverged_at_s); did you mean \"diverged\"?"},
      {"bad_aprepro.in", "bad_aprepro.in:5: is \"{ centers_de_4_3  = 1.0000000000000000e-02\" (expected \"{ descriptor = value }\" for variable 4 of 9)"},
  };
  for (const auto& c : cases) {
    const Cli r = run_cli_line("dakota-driver --config fl_equal.json " + c.file + " results.out", dir_);
    EXPECT_EQ(r.exit_code, 2) << c.file;
    EXPECT_EQ(r.err, "ehstune: error: " + c.message + "\n") << c.file;
    EXPECT_FALSE(fs::exists(dir_ / "results.out")) << c.file;
    EXPECT_EQ(r.out, "");
  }
  // A value the config rejects names the variable's line and the config's expectation.
  std::string text = slurp(dir_ / "fl_plant.in");
  text.replace(text.find("3.300000000000000e-06"), 21, "-3.30000000000000e-06");
  std::ofstream(dir_ / "neg_kv.in") << text;
  const Cli k = run_cli_line("dakota-driver --config fl_equal.json neg_kv.in results.out", dir_);
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_EQ(k.err, "ehstune: error: neg_kv.in:2: variable \"plant.kv\": is -3.3e-06 (expected a number > 0)\n");
  EXPECT_FALSE(fs::exists(dir_ / "results.out"));
  // Missing arguments and unwritable results.
  EXPECT_EQ(run_cli_line("dakota-driver --config fl_equal.json fl_start.in", dir_).exit_code, 2);
  const Cli w = run_cli_line("dakota-driver --config fl_equal.json fl_start.in fl_equal.json/results.out", dir_);
  EXPECT_EQ(w.exit_code, 3) << w.err;
  EXPECT_EQ(w.err.rfind("ehstune: error: fl_equal.json/results.out: cannot be written", 0), 0u) << w.err;
}

TEST_F(DakotaCli, ListPrintsVariableSpecLinesThatRoundTrip) {
  const Cli r = run_cli_line("dakota-driver --config fl_equal.json --list", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The block between `variables` and the next comment: `continuous_design = N` then four lists.
  std::map<std::string, std::vector<std::string>> spec;
  std::size_t n = 0;
  bool in_block = false;
  for (const auto& l : lines_of(r.out)) {
    if (l == "variables") {
      in_block = true;
      continue;
    }
    if (!in_block || l.empty()) continue;
    if (l[0] == '#') break;
    std::istringstream is(l);
    std::string key;
    is >> key;
    if (key == "continuous_design") {
      std::string eq;
      is >> eq >> n;
      EXPECT_EQ(eq, "=");
      continue;
    }
    for (std::string w; is >> w;) spec[key].push_back(w);
  }
  ASSERT_EQ(n, 9u);
  for (const char* k : {"descriptors", "initial_point", "lower_bounds", "upper_bounds"}) ASSERT_EQ(spec[k].size(), n) << k;
  const ehs::Config c = ehs::load_config(kFlEqual);
  const ehs::Parameterization par(*c.fuzzy, c.tuning, c.file);
  std::string params = std::to_string(n) + " variables\n";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& d = spec["descriptors"][i];
    ASSERT_GE(d.size(), 3u);
    EXPECT_EQ(d.front(), '\'');
    EXPECT_EQ(d.back(), '\'');
    const double x0 = std::strtod(spec["initial_point"][i].c_str(), nullptr);
    const double lo = std::strtod(spec["lower_bounds"][i].c_str(), nullptr);
    const double hi = std::strtod(spec["upper_bounds"][i].c_str(), nullptr);
    EXPECT_EQ(x0, par.start()[i]);  // %.17g: exact
    EXPECT_EQ(lo, par.lower()[i]);
    EXPECT_EQ(hi, par.upper()[i]);
    EXPECT_LE(lo, x0);
    EXPECT_LE(x0, hi);
    params += spec["initial_point"][i] + " " + d.substr(1, d.size() - 2) + "\n";
  }
  params += "1 functions\n1 ASV_1:objective\n0 derivative_variables\n0 analysis_components\n1 eval_id\n";
  std::ofstream(dir_ / "listed.in") << params;
  const Cli e = run_cli_line("dakota-driver --config fl_equal.json listed.in listed.out", dir_);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const ehs::Evaluator ev(par, ehs::training_scenarios(c), ehs::objective_spec(c), 1);
  char want[64];
  std::snprintf(want, sizeof want, "%.17g objective\n", ev.evaluate(par.start()).objective);
  EXPECT_EQ(slurp(dir_ / "listed.out"), want);
  EXPECT_NE(r.out.find("# Responses (descriptors): objective mse rmse"), std::string::npos);
}

}  // namespace
