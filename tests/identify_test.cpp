// Plant identification (ehstune identify): data checks, the replay against the simulator, the
// Jacobian against central differences, recovery of known parameters from noisy data generated
// by the simulator, identifiability, and the identify -> tune -> true-plant round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cmath>
#include <cstring>
#include <random>

#include <sys/stat.h>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/core/format.hpp"
#include "ehs/identify/identify.hpp"
#include "ehs/report/report.hpp"
#include "ehs/sim/simulator.hpp"

namespace {

using namespace ehs;
using ehs_test::Cli;
using ehs_test::TempDir;

/// The study's SM (sat) loop with the heuristic compensator, tracking a faster, smaller sine so
/// the record excites the hydraulic mode; the controller at 1 kHz so every plant step is a sample.
nlohmann::json rig_json(double horizon_s) {
  nlohmann::json j = read_json_file(std::string(EHS_SOURCE_DIR) + "/configs/paper/sm_sat_heuristic.json");
  j["simulation"] = {{"horizon_s", horizon_s}, {"controller_rate_hz", 1000.0}};
  j["trajectory"] = {{"amplitude", 0.05}, {"omega", 2.0}};
  j["plant"]["valve_time_constant_s"] = 0.005;
  j["plant"]["coulomb_friction_N"] = 200.0;
  return j;
}

/// Standard normal draws that do not depend on the standard library's distribution code.
struct Gauss {
  std::mt19937_64 g;
  explicit Gauss(std::uint64_t seed) : g(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(g() >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = static_cast<double>(g() >> 11) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

/// A record of the closed loop of `c` (the simulator's trace), position noise sigma_x.
Record record_of(const Config& c, double sigma_x, std::uint64_t seed, const std::string& name = "rig.csv") {
  std::vector<TraceRow> rows;
  const Metrics mt = simulate_trace(c.spec, nullptr, rows);
  (void)mt;
  Record r;
  r.file = name;
  Gauss n(seed);
  for (const auto& row : rows) {
    r.t.push_back(row.t);
    r.u.push_back(row.u);
    r.x.push_back(row.x + sigma_x * n());
    r.Ps.push_back(row.Ps);
  }
  return r;
}

Config config_of(const nlohmann::json& j) { return parse_config(j, "rig.json"); }

/// The start of a fit: every free parameter off its true value.
nlohmann::json start_json(nlohmann::json j) {
  j["plant"]["kv"] = 3.9e-6;
  j["plant"]["beta"] = 9.8e8;
  j["plant"]["valve_time_constant_s"] = 0.008;
  j["plant"]["coulomb_friction_N"] = 100.0;
  j["plant"]["dead_zone"]["delta_r"] = 1.2;
  return j;
}

const std::vector<std::string> kFree = {"kv", "beta", "valve_time_constant_s", "coulomb_friction_N",
                                        "dead_zone.delta_r"};

double true_value(const std::string& name) {
  if (name == "kv") return 3e-6;
  if (name == "beta") return 7e8;
  if (name == "valve_time_constant_s") return 0.005;
  if (name == "coulomb_friction_N") return 200.0;
  if (name == "dead_zone.delta_r") return 1.5;
  if (name == "Ctp") return 2e-12;
  if (name == "Bt") return 100.0;
  return NAN;
}

TEST(IdentifyData, ReadsSimulateTraceAndRejectsBadFiles) {
  TempDir tmp;
  const auto good = tmp.path() / "good.csv";
  std::string text = "t,x,x_d,e,de,u,v,Ps\n";
  for (int i = 0; i < 200; ++i)
    text += std::to_string(i * 0.002) + ",0.001,0,0,0,0.5,0,7000000\n";
  ehs_test::spit(good, text);
  const Record r = read_record(good.string());
  EXPECT_TRUE(r.from_trace);
  EXPECT_EQ(r.size(), 200u);
  EXPECT_TRUE(r.v.empty()) << "the trace's v is the valve command, not a velocity";
  EXPECT_EQ(r.Ps.size(), 200u);

  struct Bad {
    std::string text, expect;
  };
  auto rows = [](int n, const std::string& row) {
    std::string s;
    for (int i = 0; i < n; ++i) s += std::to_string(i * 0.001) + row + "\n";
    return s;
  };
  const std::vector<Bad> bad = {
      {"t,x\n" + rows(200, ",0"), "no column \"u\""},
      {"t,u,x\n0,0,0\n0.001,0,0\n0.001,0,0\n", ":4: t: is 0.001 after 0.001 (expected strictly increasing times)"},
      {"t,u,x\n" + rows(150, ",0,0") + "0.5,0,nan\n", ":152: x: is \"nan\" (expected a finite decimal number)"},
      {"t,u,x\n" + rows(20, ",0,0"), "has 20 data rows (expected at least 100)"},
      {"t,u,x\n" + rows(200, ",0,250"), ":2: x: is 250 (expected metres, |x| <= 10; is it in mm?)"},
      {"t,u,x\n" + rows(200, ",0,0") + "0.5,0,0\n", ":202: t: jumps 0.301 s from the previous row"},
      {"t,u,x\n0,0,0\n0,1,2\n", ":3: t: is 0 after 0"},
      {"t,u,x\n" + rows(200, ",0,0,9"), ":2: has 4 cells (expected 3, as in the header)"},
      {"t,u,x,Ps\n" + rows(200, ",0,0,70"), ":2: Ps: is 70 (expected a supply pressure in pascals"},
      {"", "no header row"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const auto f = tmp.path() / ("bad" + std::to_string(i) + ".csv");
    ehs_test::spit(f, bad[i].text);
    try {
      read_record(f.string());
      ADD_FAILURE() << "case " << i << " accepted";
    } catch (const DataError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(bad[i].expect), std::string::npos) << "case " << i << ": " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos);
    }
  }
}

TEST(Identify, ReplayOfTheTrueRigReproducesTheSimulator) {
  // The identification replays the recorded u through plant.hpp's step with valve dynamics and
  // friction on: from the simulator's own trace, the true plant gives back its positions.
  const Config c = config_of(rig_json(5.0));
  const Record r = record_of(c, 0.0, 1);
  const std::vector<double> x = replay_positions(c.spec.plant, r, InputHold::zero_order, c.spec.sim.dt, {0, 0, 0});
  ASSERT_EQ(x.size(), r.size());
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::fabs(x[i] - r.x[i]));
  EXPECT_LT(worst, 1e-9) << "m (the supply pressure is interpolated linearly between samples)";
  EXPECT_GT(std::fabs(r.x.back()), 1e-3);
  // And a plant without the terms does not.
  PlantParams plain = c.spec.plant;
  plain.valve_time_constant_s = 0;
  plain.coulomb_friction_N = 0;
  const std::vector<double> y = replay_positions(plain, r, InputHold::zero_order, c.spec.sim.dt, {0, 0, 0});
  double diff = 0;
  for (std::size_t i = 0; i < y.size(); ++i) diff = std::max(diff, std::fabs(y[i] - r.x[i]));
  EXPECT_GT(diff, 1e-4);
}

TEST(Identify, JacobianMatchesCentralDifferences) {
  const Config c = config_of(start_json(rig_json(4.0)));
  const Record r = record_of(config_of(rig_json(4.0)), 1e-6, 2);
  IdentifyOptions o;
  o.free = kFree;
  o.free.push_back("Ctp");
  o.free.push_back("Bt");
  for (double where : {0.1, 0.6}) {
    const double err = jacobian_check(c, r, o, where);
    EXPECT_LT(err, 2e-4) << "segment at " << where;
  }
  o.hold = InputHold::linear;
  EXPECT_LT(jacobian_check(c, r, o, 0.5), 2e-4) << "linear input hold";
}


/// Fits `free` from the true plant's values to a record with position noise sigma_x.
IdentifyResult fit_from_truth(double horizon_s, double sigma_x, std::uint64_t seed, const std::vector<std::string>& free) {
  const Config truth = config_of(rig_json(horizon_s));
  const Record r = record_of(truth, sigma_x, seed);
  IdentifyOptions o;
  o.free = free;
  o.starts = 1;
  o.threads = 2;
  return identify(truth, {r}, {}, o);
}

TEST(Identify, EstimatesAreWithinThreeStandardErrorsOfTheTruth) {
  // Standard errors that are right: from the true values, on records with 1 um and 10 um of
  // position noise, every estimate lies within 3 standard errors of the value that made the data
  // (a standard error too small by 3x or more fails this for most parameters), and the fit
  // residual is the noise.
  for (double sigma : {1e-6, 1e-5}) {
    const IdentifyResult r = fit_from_truth(20.0, sigma, 7, kFree);
    ASSERT_EQ(r.parameters.size(), kFree.size());
    for (const auto& p : r.parameters) {
      EXPECT_TRUE(p.identifiable) << p.name << ": " << p.note;
      ASSERT_TRUE(std::isfinite(p.std_error)) << p.name;
      EXPECT_GT(p.std_error, 0.0) << p.name;
      EXPECT_LE(std::fabs(p.estimate - true_value(p.name)), 3.0 * p.std_error)
          << p.name << " at noise " << sigma << ": " << p.estimate << " +- " << p.std_error;
      EXPECT_LT(p.std_error, 0.05 * std::fabs(true_value(p.name))) << p.name;
    }
    ASSERT_FALSE(r.fit.empty());
    EXPECT_NEAR(r.fit[0].rms, sigma, 0.05 * sigma) << "the residual is the noise";
    ASSERT_FALSE(r.validation.empty());
    EXPECT_NEAR(r.validation[0].rms, sigma, 0.1 * sigma) << "held-out last 20 %";
    // The correlation matrix: unit diagonal, symmetric, entries in [-1, 1].
    for (std::size_t i = 0; i < r.correlation.size(); ++i)
      for (std::size_t j = 0; j < r.correlation.size(); ++j) {
        EXPECT_NEAR(r.correlation[i][j], r.correlation[j][i], 1e-12);
        EXPECT_LE(std::fabs(r.correlation[i][j]), 1.0 + 1e-12);
        if (i == j) {
          EXPECT_NEAR(r.correlation[i][j], 1.0, 1e-12);
        }
      }
  }
}

TEST(Identify, StandardErrorsShrinkWithMoreData) {
  // Three times the record: every standard error smaller, most by about 1/sqrt(3) (the valve's
  // time constant less so: much of its information is in the first seconds' transient).
  const IdentifyResult a = fit_from_truth(8.0, 1e-5, 11, kFree);
  const IdentifyResult b = fit_from_truth(24.0, 1e-5, 11, kFree);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  std::vector<double> ratio;
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    ratio.push_back(b.parameters[i].std_error / a.parameters[i].std_error);
    EXPECT_LT(ratio.back(), 0.97) << a.parameters[i].name << ": 8 s " << a.parameters[i].std_error << ", 24 s "
                                  << b.parameters[i].std_error;
  }
  std::sort(ratio.begin(), ratio.end());
  EXPECT_LT(ratio[ratio.size() / 2], 0.8) << "median ratio of the standard errors";
}

TEST(Identify, ConfoundedParametersAreReportedNotGivenConfidentValues) {
  // kv and Cd enter the plant only as the product Cd*w*kv: the data fix the product, not each.
  const IdentifyResult r = fit_from_truth(10.0, 1e-6, 5, {"kv", "Cd", "beta"});
  ASSERT_EQ(r.parameters.size(), 3u);
  int flagged = 0;
  for (const auto& p : r.parameters) {
    if (p.identifiable) continue;
    ++flagged;
    EXPECT_TRUE(p.name == "kv" || p.name == "Cd") << p.name;
    EXPECT_NE(p.note.find("confounded with"), std::string::npos) << p.note;
    EXPECT_TRUE(std::isnan(p.std_error));
    EXPECT_EQ(p.estimate, p.start) << "held at its start value";
  }
  EXPECT_EQ(flagged, 1);
  const auto& beta = r.parameters[2];
  EXPECT_TRUE(beta.identifiable);
  EXPECT_LE(std::fabs(beta.estimate - 7e8), 3 * beta.std_error);
  // The document says so too.
  const nlohmann::json j = to_json(r, IdentifyOptions{});
  int notes = 0;
  for (const auto& p : j["identification"]["parameters"])
    if (!p["identifiable"].get<bool>()) {
      EXPECT_TRUE(p["std_error"].is_null());
      EXPECT_TRUE(p.contains("note"));
      ++notes;
    }
  EXPECT_EQ(notes, 1);
}

TEST(Identify, RecoversTheTruthFromFarStarts) {
  // Every free parameter 30 % off its true value, signs alternating (and the other way round on
  // the second record), one start, 0.3 s segments: the fit reaches the true basin (issue 16).
  // Before the joint solve refitted the segment states from the data between rounds, both ended
  // 19-41 SE off in beta and tau (beta 4.1e8 and 5.1e8 Pa, tau 3.8 and 3.5 ms; residual 1.03-1.16
  // sigma): the solve crawled with segment states it had dragged into poor local fits and
  // stopped on its iteration cap.
  const Config truth = config_of(rig_json(10.0));
  struct Case {
    std::uint64_t seed;
    double sign;  ///< +1: kv, tau and the dead zone 30 % high, beta and Fc 30 % low; -1: the reverse
  };
  for (const Case& c : {Case{1, 1.0}, Case{2, -1.0}}) {
    nlohmann::json far = rig_json(10.0);
    far["plant"]["kv"] = 3e-6 * (1 + 0.3 * c.sign);
    far["plant"]["beta"] = 7e8 * (1 - 0.3 * c.sign);
    far["plant"]["valve_time_constant_s"] = 0.005 * (1 + 0.3 * c.sign);
    far["plant"]["coulomb_friction_N"] = 200.0 * (1 - 0.3 * c.sign);
    far["plant"]["dead_zone"]["delta_r"] = 1.5 * (1 + 0.3 * c.sign);
    const Record r = record_of(truth, 1e-5, c.seed);
    IdentifyOptions o;
    o.free = kFree;
    o.segment_s = 0.3;
    o.starts = 1;
    o.threads = 2;
    const IdentifyResult res = identify(config_of(far), {r}, {}, o);
    ASSERT_EQ(res.parameters.size(), kFree.size());
    for (const auto& p : res.parameters) {
      EXPECT_TRUE(p.identifiable) << p.name << ": " << p.note;
      EXPECT_LE(std::fabs(p.estimate - true_value(p.name)), 3.0 * p.std_error)
          << p.name << " (seed " << c.seed << "): " << p.estimate << " +- " << p.std_error << ", start " << p.start;
    }
    ASSERT_FALSE(res.fit.empty());
    EXPECT_NEAR(res.fit[0].rms, 1e-5, 0.03e-5) << "the residual is the noise (seed " << c.seed << ")";
  }
}

TEST(IdentifyCli, TraceInFittedConfigOutThenTuneAndCheckOnTheTruePlant) {
  // The workflow: a record (here the simulator's own trace, written by `simulate --trace`),
  // `identify` writes a result document that every command takes as the fitted config; tuning on
  // it gives a compensator whose MSE on the true plant matches its MSE on the fitted one.
  TempDir tmp;
  nlohmann::json truth = rig_json(12.0);
  ehs_test::spit(tmp.path() / "truth.json", truth.dump(1));
  ASSERT_EQ(ehs_test::run_cli({"simulate", "truth.json", "--trace", "rig.csv"}, tmp.path()).exit_code, 0);
  const Cli id = ehs_test::run_cli({"identify", "truth.json", "--data", "rig.csv", "--free", "kv,beta,coulomb_friction_N",
                                    "--starts", "1", "--scenarios", "4", "--out", "fitted.json"},
                                   tmp.path());
  ASSERT_EQ(id.exit_code, 0) << id.err;
  EXPECT_NE(id.err.find("identify: 3 free, 3 identifiable"), std::string::npos) << id.err;
  const nlohmann::json doc = ehs_test::read_json(tmp.path() / "fitted.json");
  EXPECT_EQ(doc["config"]["plant"]["valve_time_constant_s"], 0.005);
  EXPECT_NEAR(doc["config"]["plant"]["kv"].get<double>(), 3e-6, 1e-12);
  ASSERT_TRUE(doc["config"].contains("scenarios"));
  EXPECT_TRUE(doc["config"]["scenarios"]["train"]["sample"]["ranges"].contains("plant.kv"));
  ASSERT_FALSE(doc["identification"]["traces"].empty());
  // Tune on the fitted plant (a short budget: the round trip is what is checked).
  nlohmann::json fitted = doc["config"];
  fitted.erase("scenarios");
  fitted["simulation"]["horizon_s"] = 6.0;
  ehs_test::spit(tmp.path() / "fit_only.json", fitted.dump(1));
  const Cli tu = ehs_test::run_cli({"--method", "cobyla", "fit_only.json", "--max-evals", "40", "--out", "tuned.json", "--quiet"}, tmp.path());
  ASSERT_EQ(tu.exit_code, 0) << tu.err;
  nlohmann::json tuned = ehs_test::read_json(tmp.path() / "tuned.json")["config"];
  const Cli on_fit = ehs_test::run_cli({"simulate", "tuned.json"}, tmp.path());
  ASSERT_EQ(on_fit.exit_code, 0) << on_fit.err;
  tuned["plant"] = truth["plant"];
  ehs_test::spit(tmp.path() / "tuned_on_truth.json", tuned.dump(1));
  const Cli on_truth = ehs_test::run_cli({"simulate", "tuned_on_truth.json"}, tmp.path());
  ASSERT_EQ(on_truth.exit_code, 0) << on_truth.err;
  const double mse_fit = nlohmann::json::parse(on_fit.out)["mse"].get<double>();
  const double mse_true = nlohmann::json::parse(on_truth.out)["mse"].get<double>();
  EXPECT_NEAR(mse_true, mse_fit, 0.1 * mse_fit);
}

TEST(IdentifyCli, BadDataIsOneLineExitTwoAndNoOutput) {
  TempDir tmp;
  ehs_test::spit(tmp.path() / "rig.json", rig_json(2.0).dump(1));
  ehs_test::spit(tmp.path() / "bad.csv", "t,u\n0,0\n");
  const Cli a = ehs_test::run_cli({"identify", "rig.json", "--data", "bad.csv", "--out", "fit.json"}, tmp.path());
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "ehstune: error: bad.csv:1: no column \"x\" in the header (expected columns t (s), u (V) and x (m); "
                   "v (m/s), PL (Pa), Ps (Pa) optional)\n");
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "fit.json"));
  const Cli b = ehs_test::run_cli({"identify", "rig.json", "--data", "bad.csv", "--free", "kv,rho"}, tmp.path());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("--free: \"rho\" is not a parameter identify can fit"), std::string::npos) << b.err;
}

TEST(IdentifyCli, SpecialFilesAreRefusedAtOnceAndLeftAlone) {
  TempDir tmp;
  ehs_test::spit(tmp.path() / "rig.json", rig_json(2.0).dump(1));
  std::string csv = "t,u,x\n";
  for (int i = 0; i < 200; ++i) csv += std::to_string(i * 0.001) + ",0.5,0\n";
  ehs_test::spit(tmp.path() / "ok.csv", csv);
  const auto fifo = tmp.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const Cli a = ehs_test::run_cli({"identify", "rig.json", "--data", "fifo"}, tmp.path());
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "ehstune: error: fifo: cannot be read: is a FIFO (expected a CSV file)\n");
  const Cli b = ehs_test::run_cli({"identify", "rig.json", "--data", "ok.csv", "--out", "fifo"}, tmp.path());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("--out: fifo: is a FIFO"), std::string::npos) << b.err;
  EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

TEST(Identify, ResultIsBitIdenticalForAnyThreadCount) {
  // The segments are evaluated in parallel (an EvaluationCallback) and Ceres sums them on one
  // thread: 1 and 2 threads give the same estimates, standard errors and residuals to the bit.
  // (Small, so it also runs under the sanitizers, where the parallel path matters most.)
  const Config start = config_of(start_json(rig_json(3.0)));
  const Record r = record_of(config_of(rig_json(3.0)), 1e-5, 21);
  IdentifyOptions o;
  o.free = {"kv", "beta"};
  o.starts = 2;
  o.threads = 1;
  const IdentifyResult a = identify(start, {r}, {}, o);
  o.threads = 2;
  const IdentifyResult b = identify(start, {r}, {}, o);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  auto same_bits = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_TRUE(same_bits(a.parameters[i].estimate, b.parameters[i].estimate)) << a.parameters[i].name;
    EXPECT_TRUE(same_bits(a.parameters[i].std_error, b.parameters[i].std_error)) << a.parameters[i].name;  // NaN when not identifiable
  }
  EXPECT_EQ(a.fit[0].rms, b.fit[0].rms);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.start_costs, b.start_costs);
  EXPECT_GT(std::fabs(a.parameters[0].estimate - 3.9e-6), 1e-7) << "the fit moved from its start";
}

std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(IdentifyReport, ShowsEstimatesResidualsCorrelationAndMeasuredAgainstFitted) {
  // `ehstune report` on an identify result: the estimates with their standard errors as stored,
  // the fit and held-out residuals, the correlation matrix, and figures of measured against
  // fitted position and velocity (the record has a velocity channel) with the residual.
  TempDir tmp;
  const Config truth = config_of(rig_json(6.0));
  Record r = record_of(truth, 1e-5, 4);
  {
    std::vector<TraceRow> rows;
    simulate_trace(truth.spec, nullptr, rows);
    Gauss n(99);
    for (const auto& row : rows) r.v.push_back(row.dx + 1e-4 * n());
  }
  IdentifyOptions o;
  o.free = {"kv", "beta", "coulomb_friction_N"};
  o.starts = 1;
  o.threads = 2;
  const IdentifyResult res = identify(truth, {r}, {}, o);
  nlohmann::json doc = to_json(res, o);
  const auto file = tmp.path() / "fit.json";
  ehs_test::spit(file, doc.dump(1));
  ReportOptions ro;
  ro.gnuplot = true;
  write_report({file.string()}, (tmp.path() / "rep").string(), ro);
  const std::string md = slurp_file(tmp.path() / "rep" / "report.md");
  ASSERT_NE(md.find("### Identification"), std::string::npos);
  for (const auto& p : res.parameters) {
    const std::string row = "| " + p.name + " | " + p.unit + " | " + format_g(p.start, 6) + " | " + format_g(p.estimate, 6) +
                            " | " + format_g(p.std_error, 3) + " | ";
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
  ASSERT_EQ(res.fit.size(), 2u) << "x and v";
  EXPECT_NE(md.find("| fit | x | " + format_g(res.fit[0].rms, 4) + " m | "), std::string::npos);
  EXPECT_NE(md.find("| fit | v | " + format_g(res.fit[1].rms, 4) + " m/s | "), std::string::npos);
  ASSERT_FALSE(res.validation.empty());
  EXPECT_NE(md.find("| validation (held out) | x | " + format_g(res.validation[0].rms, 4) + " m | "), std::string::npos);
  char corr[64];
  std::snprintf(corr, sizeof corr, "| 1 kv | 1.000 | %.3f |", res.correlation[0][1]);
  EXPECT_NE(md.find(corr), std::string::npos) << corr;
  // The figures: fit and validation part, each measured vs fitted x and v, and the residual in um.
  const auto rep = tmp.path() / "rep";
  for (int k : {1, 2}) {
    const auto png = rep / ("identification_fit_" + std::to_string(k) + ".png");
    ASSERT_TRUE(std::filesystem::is_regular_file(png)) << png;
    EXPECT_GT(std::filesystem::file_size(png), 10000u);
    const std::string dat = slurp_file(rep / ("identification_fit_" + std::to_string(k) + ".dat"));
    EXPECT_NE(dat.find("# velocity v measured"), std::string::npos);
    EXPECT_NE(dat.find("# velocity v fitted model"), std::string::npos);
    // The first residual point is (x - x_model) of the first stored sample, in um.
    const auto& tr = res.traces[static_cast<std::size_t>(k - 1)];
    const std::size_t at = dat.find("# residual x - x_model\n");
    ASSERT_NE(at, std::string::npos);
    std::istringstream line(dat.substr(at + 23));
    double t = 0, y = 0;
    line >> t >> y;
    EXPECT_DOUBLE_EQ(t, std::stod(format_g(tr.t[0], 7)));
    EXPECT_NEAR(y, 1e6 * (tr.x[0] - tr.x_model[0]), 1e-6 * std::fabs(1e6 * (tr.x[0] - tr.x_model[0])) + 1e-9);
  }
  EXPECT_LE(std::filesystem::file_size(rep / "report.html"), 1000000u) << "at most 1 MB per input";
  // A malformed trace is one line naming the member.
  doc["identification"]["traces"][0]["x_model"].erase(0);
  ehs_test::spit(file, doc.dump(1));
  try {
    write_report({file.string()}, (tmp.path() / "rep2").string());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("fit.json: identification.traces[0].x_model: has "), std::string::npos) << msg;
    EXPECT_NE(msg.find("as many as t)"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

}  // namespace
