// Plant identification (ehstune identify): data checks, the replay against the simulator, the
// Jacobian against central differences, recovery of known parameters from noisy data generated
// by the simulator, identifiability, and the identify -> tune -> true-plant round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/identify/identify.hpp"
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
  j["plant"]["kv"] = 3.6e-6;
  j["plant"]["beta"] = 8.5e8;
  j["plant"]["valve_time_constant_s"] = 0.007;
  j["plant"]["coulomb_friction_N"] = 150.0;
  j["plant"]["dead_zone"]["delta_r"] = 1.3;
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

}  // namespace
