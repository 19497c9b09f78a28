// Lane-batched simulation (include/ehs/sim/lanes.hpp) is bit-identical to simulate<double>():
// for every instruction set the build and CPU offer, every batch size 1..8, and batches that mix
// plants, controllers, compensators (paired/grid, product/min, none, ones the vector path
// cannot take), tables (shared, per lane, none, stale) and lanes that diverge at different times.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/sim/lanes.hpp"

namespace {

std::string paper(const std::string& name) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name; }

ehs::Config inline_cfg(const char* text) { return ehs::parse_config(nlohmann::json::parse(text), "inline.json"); }

/// Restores the default instruction set when a test ends.
struct IsaGuard {
  ~IsaGuard() { ehs::set_lane_isa(""); }
};

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same(const ehs::Metrics& lane, const ehs::Metrics& alone, const std::string& what) {
  EXPECT_EQ(bits(lane.mse), bits(alone.mse)) << what;
  EXPECT_EQ(bits(lane.rmse), bits(alone.rmse)) << what;
  EXPECT_EQ(bits(lane.std_x), bits(alone.std_x)) << what;
  EXPECT_EQ(bits(lane.max_abs_e), bits(alone.max_abs_e)) << what;
  EXPECT_EQ(bits(lane.iae), bits(alone.iae)) << what;
  EXPECT_EQ(bits(lane.effort), bits(alone.effort)) << what;
  EXPECT_EQ(bits(lane.chattering), bits(alone.chattering)) << what;
  EXPECT_EQ(bits(lane.max_abs_u), bits(alone.max_abs_u)) << what;
  EXPECT_EQ(lane.samples, alone.samples) << what;
  EXPECT_EQ(lane.diverged, alone.diverged) << what;
  EXPECT_EQ(bits(lane.diverged_at_s), bits(alone.diverged_at_s)) << what;
}

/// One simulation of the pool: a spec, its compensator (or none) and its result alone.
struct Case {
  std::string name;
  ehs::SimSpec spec;
  std::vector<ehs::TskCompensator<double>> comp;  // 0 or 1 element (stable address in the pool)
  ehs::Metrics alone;
  const ehs::TskCompensator<double>* fuzzy() const { return comp.empty() ? nullptr : &comp.front(); }
};

Case make_case(const std::string& name, const ehs::Config& c, bool tables) {
  Case k{name, c.spec, {}, {}};
  if (c.fuzzy) k.comp.push_back(c.fuzzy->make());
  k.spec.tables = tables ? ehs::make_tables(k.spec) : nullptr;
  return k;
}

/// Compatible simulations of every kind the lanes have code for (all at the default horizon).
std::vector<Case> pool() {
  std::vector<Case> p;
  int i = 0;
  for (const char* n : {"fl_heuristic.json", "fl_equal_grid.json", "sm_sat_equal.json", "sm_sign.json", "fl.json",
                        "sm_sat_heuristic_grid.json", "fl_equal.json", "sm_sat.json"})
    p.push_back(make_case(n, ehs::load_config(paper(n)), (i++ % 3) != 2));  // every third without tables
  {  // FL leaves a 2 cm band early: diverges after a few samples
    ehs::Config c = ehs::load_config(paper("fl.json"));
    c.spec.sim.x_limit = 0.02;
    p.push_back(make_case("fl x_limit 2 cm", c, true));
  }
  {  // the first command exceeds u_limit: diverges at t = 0
    ehs::Config c = ehs::load_config(paper("fl_heuristic.json"));
    c.spec.sim.u_limit = 1e-3;
    p.push_back(make_case("u_limit at t=0", c, false));
  }
  {  // another plant, model and dead zone; random supply
    ehs::Config c = ehs::load_config(paper("fl_equal.json"));
    c.spec.plant.Mt = 300;
    c.spec.plant.dead_zone = {-0.3, 0.7, 1.2, 0.8};
    c.spec.plant.u_max = 4.0;
    c.spec.plant.supply.profile = ehs::FluctuationProfile::random;
    c.spec.plant.supply.hold_s = 0.7;
    c.spec.model = ehs::NominalModel(c.spec.plant);
    p.push_back(make_case("other plant, random supply", c, true));
  }
  {  // min t-norm, grid rules
    ehs::Config c = ehs::load_config(paper("sm_sat_heuristic_grid.json"));
    c.fuzzy->tnorm = ehs::TNorm::min;
    p.push_back(make_case("sm grid min", c, true));
    ehs::Config d = ehs::load_config(paper("fl_heuristic.json"));
    d.fuzzy->tnorm = ehs::TNorm::min;
    p.push_back(make_case("fl paired min", d, false));
  }
  {  // a grid whose table is not symmetric (diagonal tables are: D[i][j] = D[j][i])
    ehs::Config c = ehs::load_config(paper("fl_heuristic_grid.json"));
    const std::vector<double> d = c.fuzzy->rule_outputs();
    const std::size_t n = c.fuzzy->centers_de.size();
    std::vector<double> t(d.size());
    for (std::size_t k = 0; k < d.size(); ++k) t[k] = d[k] * (1.0 + 0.1 * static_cast<double>(k / n)) + 0.01 * static_cast<double>(k % n);
    c.fuzzy->outputs = t;
    c.fuzzy->table = true;
    p.push_back(make_case("asymmetric grid", c, true));
  }
  {  // tables made for a shorter horizon: ignored (the on-the-fly values are used)
    ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
    ehs::SimSpec shorter = c.spec;
    shorter.sim.horizon_s = 10;
    Case k = make_case("stale tables", c, false);
    k.spec.tables = ehs::make_tables(shorter);
    p.push_back(std::move(k));
  }
  // tests/fault_test.cpp's numerical faults, as lanes.
  const char* faults[] = {
      R"({"controller": {"type": "fl", "lambda": 1e4}})",
      R"({"controller": {"type": "sm", "K": 1e12, "switching": "sign"}})",
      R"({"controller": {"type": "sm", "K": 1e12, "switching": "sat"}})",
      R"({"controller": {"type": "fl", "lambda": 3e4}, "fuzzy": {"rules": "grid"}})",
      R"({"controller": {"type": "sm", "lambda": 1e5}, "fuzzy": {}})",
      R"({"plant": {"Ps": 1e5}, "controller": {"type": "sm"}})",
      R"({"plant": {"Ps": 1000}, "controller": {"type": "fl"}, "fuzzy": {"rules": "grid"}})",
      R"({"plant": {"Ps": 1000}, "controller": {"type": "sm", "switching": "sign"}})",
      R"({"plant": {"Ks": 1e7}, "trajectory": {"amplitude": 2.0}, "controller": {"type": "sm"}})",
      R"({"controller": {"type": "fl"}, "fuzzy": {"rules": "paired",
          "centers_e": [-0.12, -0.08, -0.04, 0, 0.04, 0.08, 0.12], "centers_de": [10, 20, 30, 40, 50, 60, 70],
          "outputs": [-15, -3, -0.75, 0, 0.75, 3, 15]}})",
      R"({"controller": {"type": "sm"}, "fuzzy": {"tnorm": "min", "centers_e": [-1e-12, 0, 1e-12],
          "centers_de": [-3e-12, -1e-12, 5e-300], "outputs": [-100, 0, 100]}})",
      R"({"controller": {"type": "fl"}, "plant": {"supply_fluctuation": {"profile": "random",
          "amplitude": 0.99, "hold_s": 1e-3, "seed": 18446744073709551615}}, "fuzzy": {}})",
      R"({"controller": {"type": "sm"}, "plant": {"supply_fluctuation": {"profile": "constant", "amplitude": -0.99}}})",
  };
  for (const char* text : faults) {
    const ehs::Config c = inline_cfg(text);
    if (!ehs::lane_compatible(p.front().spec, c.spec)) continue;  // another horizon: not for this pool
    p.push_back(make_case(text, c, p.size() % 2 == 0));
  }
  {  // compensators the vector path leaves to the scalar code: unsorted centres, > 64 centres
    ehs::Config c = ehs::load_config(paper("fl_heuristic.json"));
    Case k = make_case("unsorted centres", c, true);
    std::vector<double> ce = c.fuzzy->centers_e, cde = c.fuzzy->centers_de;
    std::swap(ce[1], ce[4]);
    std::swap(cde[2], cde[3]);
    k.comp.front() = ehs::TskCompensator<double>(ehs::RuleBase::paired, ehs::TNorm::product, ce, cde,
                                                 c.fuzzy->rule_outputs());
    p.push_back(std::move(k));
    std::vector<double> many_e, many_de, outs;
    for (int j = 0; j < 70; ++j) {
      many_e.push_back(-0.12 + 0.24 * j / 69.0);
      many_de.push_back(-0.03 + 0.06 * j / 69.0);
      outs.push_back(-15.0 + 30.0 * j / 69.0);
    }
    Case m = make_case("70 centres", c, false);
    m.comp.front() = ehs::TskCompensator<double>(ehs::RuleBase::paired, ehs::TNorm::product, many_e, many_de, outs);
    p.push_back(std::move(m));
  }
  for (Case& k : p) k.alone = ehs::simulate_metrics(k.spec, k.fuzzy());
  return p;
}

void run_batch(const std::vector<Case>& p, const std::vector<std::size_t>& idx, const std::string& isa) {
  const ehs::SimSpec* specs[ehs::kMaxLanes] = {};
  const ehs::TskCompensator<double>* fz[ehs::kMaxLanes] = {};
  ehs::Metrics out[ehs::kMaxLanes];
  const int n = static_cast<int>(idx.size());
  for (int l = 0; l < n; ++l) {
    specs[l] = &p[idx[l]].spec;
    fz[l] = p[idx[l]].fuzzy();
  }
  ehs::simulate_lanes(specs, fz, out, n);
  for (int l = 0; l < n; ++l)
    expect_same(out[l], p[idx[l]].alone,
                isa + ", " + std::to_string(n) + " lanes, lane " + std::to_string(l) + ": " + p[idx[l]].name);
}

// One test per instruction set (they run in parallel under ctest -j): the ones this build and
// CPU offer are ehs::lane_isas(); an x86-64 build has all four kernels, and one the CPU lacks is
// skipped, by name. (Plain tests rather than a parameterized one: ctest's cost file, which
// scripts/sanitize.sh seeds to start the long tests first, skips names with spaces, and
// gtest_discover_tests names a parameterized test "... # GetParam() = ...".)
void every_isa_is_bit_identical(const std::string& isa) {
  const auto isas = ehs::lane_isas();
  ASSERT_FALSE(isas.empty());
  if (std::find(isas.begin(), isas.end(), isa) == isas.end()) GTEST_SKIP() << isa << ": not offered by this build or CPU";
  const IsaGuard guard;
  const std::vector<Case> p = pool();
  ASSERT_EQ(p.size(), 30u);  // every fault config is lane-compatible with the presets
  std::size_t diverged = 0;
  for (const Case& k : p) diverged += k.alone.diverged;
  EXPECT_GE(diverged, 8u);  // the pool diverges at t = 0, after 1-2 samples, after 7 s and after 35 s
  ASSERT_TRUE(ehs::set_lane_isa(isa));
  EXPECT_EQ(ehs::lane_isa(), isa);
  // Every batch size; the windows cover the pool, with a different mix for each size.
  for (std::size_t n = 1; n <= ehs::kMaxLanes; ++n)
    for (std::size_t start = (n * 3) % p.size(), done = 0; done < p.size(); done += n) {
      std::vector<std::size_t> idx;
      for (std::size_t l = 0; l < n; ++l) idx.push_back((start + done + l) % p.size());
      run_batch(p, idx, isa);
    }
}

TEST(LanesEveryIsa, GenericIsBitIdenticalToSimulationsAlone) { every_isa_is_bit_identical("generic"); }
TEST(LanesEveryIsa, Sse2IsBitIdenticalToSimulationsAlone) { every_isa_is_bit_identical("sse2"); }
TEST(LanesEveryIsa, Avx2IsBitIdenticalToSimulationsAlone) { every_isa_is_bit_identical("avx2"); }
TEST(LanesEveryIsa, Avx512IsBitIdenticalToSimulationsAlone) { every_isa_is_bit_identical("avx512"); }

TEST(Lanes, EveryOfferedInstructionSetHasItsTest) {
  // The list above names every kernel a build can have: a new one must be added there.
  for (const std::string& isa : ehs::lane_isas())
    EXPECT_TRUE(isa == "generic" || isa == "sse2" || isa == "avx2" || isa == "avx512") << isa;
}

// All lanes read one table (the shared-read path), with different controllers and compensators.
TEST(Lanes, LanesSharingOneTableAreBitIdentical) {
  const IsaGuard guard;
  const ehs::Config base = ehs::load_config(paper("fl_heuristic.json"));
  const auto tables = ehs::make_tables(base.spec);
  std::vector<Case> p;
  for (int l = 0; l < ehs::kMaxLanes; ++l) {
    ehs::Config c = base;
    c.spec.controller.lambda = 4.0 + l;  // changes neither supply nor trajectory: the tables still apply
    if (l == 2) c.spec.controller.type = ehs::ControllerType::sm;
    if (l == 3) c.fuzzy.reset();
    if (l == 4) c.fuzzy->rules = ehs::RuleBase::grid;  // the 7 outputs expanded diagonally
    if (l == 5) c.spec.sim.x_limit = 0.01;  // diverges
    if (l == 6) c.fuzzy->outputs[1] *= 1.5;
    Case k = make_case("shared " + std::to_string(l), c, false);
    k.spec.tables = tables;
    k.alone = ehs::simulate_metrics(k.spec, k.fuzzy());
    p.push_back(std::move(k));
  }
  for (const std::string& isa : ehs::lane_isas()) {
    ASSERT_TRUE(ehs::set_lane_isa(isa));
    for (std::size_t n : {1u, 3u, 8u}) {
      std::vector<std::size_t> idx;
      for (std::size_t l = 0; l < n; ++l) idx.push_back((l + 5) % p.size());
      run_batch(p, idx, isa);
    }
  }
}

// Every lane diverges (at different samples): the batch stops early with the same results.
TEST(Lanes, BatchWhereEveryLaneDiverges) {
  const IsaGuard guard;
  std::vector<Case> p;
  for (int l = 0; l < ehs::kMaxLanes; ++l) {
    ehs::Config c = ehs::load_config(paper(l % 2 ? "fl.json" : "fl_heuristic.json"));
    c.spec.sim.x_limit = 0.004 + 0.002 * l;
    p.push_back(make_case("diverging " + std::to_string(l), c, l % 3 != 0));
    p.back().alone = ehs::simulate_metrics(p.back().spec, p.back().fuzzy());
    ASSERT_TRUE(p.back().alone.diverged) << l;
  }
  for (const std::string& isa : ehs::lane_isas()) {
    ASSERT_TRUE(ehs::set_lane_isa(isa));
    run_batch(p, {0, 1, 2, 3, 4, 5, 6, 7}, isa);
  }
}

TEST(Lanes, InstructionSetSelection) {
  const IsaGuard guard;
  const auto isas = ehs::lane_isas();
  ASSERT_FALSE(isas.empty());
  EXPECT_TRUE(ehs::set_lane_isa(""));
  EXPECT_EQ(ehs::lane_isa(), isas.back());  // the default is the widest available
  EXPECT_FALSE(ehs::set_lane_isa("no-such-isa"));
  EXPECT_EQ(ehs::lane_isa(), isas.back());
}

}  // namespace

namespace {

// The plant terms (Coulomb friction, first-order valve) run in the vector kernels too, from the
// same body: lanes with friction, with a valve, with both and with neither (and diverging ones),
// in one call, which runs them as one batch per combination.
TEST(Lanes, PlantTermsAreBitIdenticalInEveryKernel) {
  const IsaGuard guard;
  std::vector<Case> p;
  const double friction[] = {0.0, 40.0, 0.0, 25.0, 60.0, 0.0, 10.0, 40.0};
  const double tau[] = {0.0, 0.0, 0.004, 0.002, 0.0, 0.01, 0.003, 0.0};
  for (int l = 0; l < ehs::kMaxLanes; ++l) {
    ehs::Config c = ehs::load_config(paper(l % 2 ? "sm_sat_equal.json" : "fl_heuristic.json"));
    c.spec.plant.coulomb_friction_N = friction[l];
    c.spec.plant.coulomb_friction_width_mps = 0.005 + 0.002 * l;
    c.spec.plant.valve_time_constant_s = tau[l];
    if (l == 7) c.spec.sim.x_limit = 0.01;  // diverges
    if (l == 4) c.fuzzy.reset();
    p.push_back(make_case("terms " + std::to_string(l), c, l % 3 != 0));
    p.back().alone = ehs::simulate_metrics(p.back().spec, p.back().fuzzy());
  }
  EXPECT_TRUE(p[7].alone.diverged);
  for (const std::string& isa : ehs::lane_isas()) {
    ASSERT_TRUE(ehs::set_lane_isa(isa));
    run_batch(p, {0, 1, 2, 3, 4, 5, 6, 7}, isa);  // four combinations in one call
    run_batch(p, {1, 4, 7}, isa);                  // friction only
    run_batch(p, {2, 5}, isa);                     // valve only
  }
}

TEST(Lanes, TheGenericKernelIsAlwaysBuilt) {
  const auto isas = ehs::lane_isas();
  ASSERT_FALSE(isas.empty());
  EXPECT_EQ(isas.front(), "generic");
#if defined(__x86_64__)
  EXPECT_GE(isas.size(), 2u);
  EXPECT_EQ(isas[1], "sse2");
#endif
}

}  // namespace
