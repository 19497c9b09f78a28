// The optional plant terms (valve dynamics, Coulomb friction): off by default and then the
// study's plant exactly; on, the same in the scalar simulator and the lane batches, continuous in
// their parameters, and written back by to_json.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "ehs/config/config.hpp"
#include "ehs/identify/identify.hpp"
#include "ehs/sim/lanes.hpp"
#include "ehs/sim/simulator.hpp"

namespace {

using namespace ehs;

Config paper(const std::string& name) { return load_config(std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name + ".json"); }

Metrics run(const Config& c) {
  const TskCompensator<double> f = c.fuzzy->make();
  return simulate_metrics(c.spec, &f);
}

TEST(PlantTerms, OffByDefaultAndNotWrittenSoTheStudysConfigsAreUnchanged) {
  const Config c = paper("fl_heuristic");
  EXPECT_TRUE(standard_plant(c.spec.plant));
  const nlohmann::json j = to_json(c);
  EXPECT_FALSE(j["plant"].contains("valve_time_constant_s"));
  EXPECT_FALSE(j["plant"].contains("coulomb_friction_N"));
  // Explicit zeros are the same plant, bit for bit.
  nlohmann::json k = j;
  k["plant"]["valve_time_constant_s"] = 0.0;
  k["plant"]["coulomb_friction_N"] = 0.0;
  const Config z = parse_config(k, "zeros.json");
  EXPECT_EQ(run(z).mse, run(c).mse);
}

TEST(PlantTerms, RoundTripThroughJson) {
  nlohmann::json j = to_json(paper("sm_sat_heuristic"));
  j["plant"]["valve_time_constant_s"] = 0.004;
  j["plant"]["coulomb_friction_N"] = 150.0;
  j["plant"]["coulomb_friction_width_mps"] = 0.002;
  const Config c = parse_config(j, "terms.json");
  EXPECT_FALSE(standard_plant(c.spec.plant));
  const Config d = parse_config(to_json(c), "again.json");
  EXPECT_EQ(d.spec.plant.valve_time_constant_s, 0.004);
  EXPECT_EQ(d.spec.plant.coulomb_friction_N, 150.0);
  EXPECT_EQ(d.spec.plant.coulomb_friction_width_mps, 0.002);
  EXPECT_EQ(run(d).mse, run(c).mse);
}

TEST(PlantTerms, TheyChangeTheLoopAndVanishContinuously) {
  nlohmann::json j = to_json(paper("sm_sat_heuristic"));
  const double base = run(parse_config(j, "base.json")).mse;
  nlohmann::json on = j, tiny = j;
  on["plant"]["coulomb_friction_N"] = 300.0;
  tiny["plant"]["coulomb_friction_N"] = 1e-6;
  const double m_on = run(parse_config(on, "on.json")).mse;
  const double m_tiny = run(parse_config(tiny, "tiny.json")).mse;
  EXPECT_GT(std::fabs(m_on - base), 1e-3 * base) << "friction changes the loop";
  EXPECT_NEAR(m_tiny, base, 1e-6 * base) << "friction -> 0 is the study's plant";
  // The valve: a slower valve tracks worse, and a time constant RK4 at dt cannot resolve
  // (0 < tau < dt, whose spool would jump inside one step) is refused.
  double last = base;
  for (double tau : {0.002, 0.01, 0.03}) {
    nlohmann::json v = j;
    v["plant"]["valve_time_constant_s"] = tau;
    const double m = run(parse_config(v, "valve.json")).mse;
    EXPECT_GT(m, last) << "tau " << tau;
    last = m;
  }
  nlohmann::json fast = j;
  fast["plant"]["valve_time_constant_s"] = 1e-4;
  try {
    parse_config(fast, "fast.json");
    ADD_FAILURE() << "tau < dt accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "fast.json: /plant/valve_time_constant_s: is 0.0001 s, below simulation.dt = 0.001 s (expected 0 "
                           "for an ideal valve, or a time constant of at least dt)");
  }
}

TEST(PlantTerms, LaneBatchesEqualTheScalarSimulatorBitForBit) {
  nlohmann::json j = to_json(paper("fl_heuristic"));
  j["simulation"]["horizon_s"] = 10.0;
  std::vector<Config> cs;
  for (int i = 0; i < 5; ++i) {
    nlohmann::json k = j;
    k["plant"]["valve_time_constant_s"] = 0.002 * i;
    k["plant"]["coulomb_friction_N"] = 80.0 * (i % 3);
    cs.push_back(parse_config(k, "lane.json"));
  }
  std::vector<TskCompensator<double>> f;
  for (const auto& c : cs) f.push_back(c.fuzzy->make());
  std::vector<const SimSpec*> specs;
  std::vector<const TskCompensator<double>*> fz;
  for (std::size_t i = 0; i < cs.size(); ++i) specs.push_back(&cs[i].spec), fz.push_back(&f[i]);
  std::vector<Metrics> out(cs.size());
  simulate_lanes(specs.data(), fz.data(), out.data(), static_cast<int>(cs.size()));
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Metrics m = simulate_metrics(cs[i].spec, &f[i]);
    EXPECT_EQ(out[i].mse, m.mse) << i;
    EXPECT_EQ(out[i].chattering, m.chattering) << i;
    EXPECT_EQ(out[i].effort, m.effort) << i;
  }
}

TEST(PlantTerms, SpoolIsTheExactFirstOrderResponse) {
  // valve_stages(): the spool at the end of n steps of a held command is the exact solution
  // sat(u) + (s0 - sat(u)) e^(-t/tau), and the stage commands go through the dead-zone.
  DeadZone dz;  // -0.1 / +1.5 V
  const double tau = 0.004, dt = 1e-3, u = 3.0;
  const double eh = std::exp(-0.5 * dt / tau), e1 = std::exp(-dt / tau);
  double s = 0.0;
  for (int n = 1; n <= 20; ++n) {
    const ValveStages<double> v = valve_stages(dz, s, u, eh, e1);
    const double exact = u * (1.0 - std::exp(-n * dt / tau));
    EXPECT_NEAR(s, exact, 1e-14) << n;
    EXPECT_NEAR(v.v1, dead_zone(exact, dz), 1e-14) << n;  // the stage command at the step's end
  }
}

}  // namespace

namespace {

/// A value of row `f` other than its default `d`, inside the accepted range.
double other_value(const ehs::PlantField& f, double d) {
  if (d > 0) return 1.25 * d;
  if (d < 0) return 1.25 * d;
  return std::string(f.name) == "valve_time_constant_s" ? 0.004 : 150.0;
}

}  // namespace

TEST(PlantFields, OneListServesTheParserToJsonPlantAsAndIdentify) {
  // Every scalar plant parameter is one row of BasicPlantParams::zip_fields: set each to a value
  // other than its default in the config, and the parser reads it into its member, to_json writes
  // it at its key, plant_as carries it to a Jet, and identify's table lists exactly the
  // identifiable rows, in the list's order.
  using ehs::PlantField;
  nlohmann::json j = ehs::to_json(ehs::load_config(std::string(EHS_SOURCE_DIR) + "/configs/paper/sm_sat_heuristic.json"));
  std::vector<double> want;
  std::vector<std::string> identifiable;
  std::set<std::string> names;
  const ehs::PlantParams d;
  ehs::PlantParams::zip_fields(
      [&](const PlantField& f, const double& v) {
        EXPECT_TRUE(names.insert(f.name).second) << f.name << " is listed twice";
        want.push_back(other_value(f, v));
        if (f.group == PlantField::Group::dead_zone) j["plant"]["dead_zone"][f.key()] = want.back();
        else j["plant"][f.key()] = want.back();
        if (f.identifiable) identifiable.push_back(f.name);
      },
      d);
  ASSERT_EQ(want.size(), 20u);
  const ehs::Config c = ehs::parse_config(j, "fields.json");
  const nlohmann::json back = ehs::to_json(c)["plant"];
  const auto q = ehs::plant_as<ceres::Jet<double, 2>>(c.spec.plant);
  std::size_t i = 0;
  ehs::PlantParams::zip_fields(
      [&](const PlantField& f, const double& v, const auto& jet) {
        EXPECT_EQ(v, want[i]) << f.name << ": parsed";
        const nlohmann::json& w = f.group == PlantField::Group::dead_zone ? back["dead_zone"][f.key()] : back[f.key()];
        EXPECT_EQ(w.get<double>(), want[i]) << f.name << ": to_json";
        EXPECT_EQ(ehs::value_of(jet), want[i]) << f.name << ": plant_as";
        ++i;
      },
      c.spec.plant, q);
  EXPECT_FALSE(ehs::standard_plant(c.spec.plant));
  std::vector<std::string> table;
  for (const auto& t : ehs::identifiable_parameters()) table.push_back(t.name);
  EXPECT_EQ(table, identifiable);
  EXPECT_EQ(table.size(), 16u);
  // A row out of its range is refused by name (Bt is non-negative).
  nlohmann::json bad = j;
  bad["plant"]["Bt"] = -1.0;
  try {
    ehs::parse_config(bad, "bad.json");
    ADD_FAILURE() << "negative Bt accepted";
  } catch (const ehs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/plant/Bt"), std::string::npos) << e.what();
  }
}
