// The closed loop (docs/MODEL.md sections 2, 3 and 5): sampling, zero-order hold, determinism,
// the Jet instantiation, divergence handling and the metric definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <ceres/jet.h>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/sim/simulator.hpp"

namespace ehs {
namespace {

Config load_paper(const std::string& name) {
  return load_config(std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name + ".json");
}

// Every field, compared as bit patterns (== would let -0.0 == 0.0 and hide NaN == NaN).
void expect_bit_identical(const Metrics& a, const Metrics& b) {
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  EXPECT_EQ(bits(a.mse), bits(b.mse));
  EXPECT_EQ(bits(a.rmse), bits(b.rmse));
  EXPECT_EQ(bits(a.std_x), bits(b.std_x));
  EXPECT_EQ(bits(a.max_abs_e), bits(b.max_abs_e));
  EXPECT_EQ(bits(a.iae), bits(b.iae));
  EXPECT_EQ(bits(a.effort), bits(b.effort));
  EXPECT_EQ(bits(a.chattering), bits(b.chattering));
  EXPECT_EQ(bits(a.max_abs_u), bits(b.max_abs_u));
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.diverged, b.diverged);
  EXPECT_EQ(bits(a.diverged_at_s), bits(b.diverged_at_s));
}

void expect_rel(double got, double want, double rel, const char* what) {
  EXPECT_NEAR(got, want, rel * std::fabs(want)) << what;
}

// ---------------------------------------------------------------- perfect model

// FL on a plant identical to the controller's model: no dead-zone, no supply fluctuation, no
// saturation. In continuous time the error then obeys (p + 6)^3 e = 0 exactly; with
// e(0) = 0, e'(0) = -x_d'(0) = -0.05, e''(0) = 0 that is e(t) = (-0.05 t - 0.3 t^2) e^{-6t}.
SimSpec perfect_spec(double rate_hz, double horizon_s) {
  SimSpec s;
  s.plant.dead_zone = DeadZone{0.0, 0.0, 1.0, 1.0};
  s.plant.supply.profile = FluctuationProfile::none;
  s.plant.u_max = 1e9;
  s.model = NominalModel(s.plant);
  s.controller.type = ControllerType::fl;
  s.controller.lambda = 6.0;
  s.sim.controller_rate_hz = rate_hz;
  s.sim.dt = std::min(1e-3, 1.0 / rate_hz);
  s.sim.horizon_s = horizon_s;
  return s;
}

double designed_error(double t) { return (-0.05 * t - 0.3 * t * t) * std::exp(-6.0 * t); }

TEST(PerfectModel, FollowsDesignedErrorDynamicsUpToZeroOrderHold) {
  // The controller holds u for Tc while a1*x' (a1 ~ 16838) keeps changing, so the cancellation
  // is exact only at the sampling instants: the deviation from the designed error is O(Tc).
  // Halving Tc must halve it (first order), and it must be small against the transient.
  std::vector<double> dev;
  double peak = 0;
  for (const double rate : {2000.0, 4000.0, 8000.0}) {
    std::vector<TraceRow> tr;
    const Metrics m = simulate_trace(perfect_spec(rate, 3.0), nullptr, tr);
    ASSERT_FALSE(m.diverged);
    double d = 0;
    for (const auto& r : tr) {
      d = std::fmax(d, std::fabs(r.e - designed_error(r.t)));
      peak = std::fmax(peak, std::fabs(designed_error(r.t)));
    }
    dev.push_back(d);
  }
  EXPECT_NEAR(peak, 0.0070, 0.0001);  // the designed transient's peak |e|
  for (std::size_t i = 1; i < dev.size(); ++i) {
    EXPECT_GE(dev[i - 1] / dev[i], 1.8) << i;
    EXPECT_LE(dev[i - 1] / dev[i], 2.2) << i;
  }
  EXPECT_LT(dev.back(), 0.07 * peak);
}

TEST(PerfectModel, MseConvergesToDesignedTransient) {
  // Richardson extrapolation of the first-order MSE to Tc -> 0 gives the MSE of the designed
  // transient: integral of e^2 = 0.0025*2/12^3 + 0.03*6/12^4 + 0.09*24/12^5 = 2.02546e-5 m^2 s,
  // over T = 10 s (the tail beyond 10 s is below 1e-40).
  const double T = 10.0;
  const double integral = 0.0025 * 2 / std::pow(12.0, 3) + 0.03 * 6 / std::pow(12.0, 4) + 0.09 * 24 / std::pow(12.0, 5);
  const double m8 = simulate_metrics(perfect_spec(8000, T), nullptr).mse;
  const double m16 = simulate_metrics(perfect_spec(16000, T), nullptr).mse;
  EXPECT_NEAR(2 * m16 - m8, integral / T, 0.01 * integral / T);
  // At the study's 500 Hz the perfect-model MSE is ~1e-6, five orders below the FL preset's
  // 0.11: the preset's error is the model mismatch (dead-zone, +-12 % supply), not the scheme.
  const Metrics m500 = simulate_metrics(perfect_spec(500, 2 * M_PI / 0.1), nullptr);
  EXPECT_LT(m500.mse, 2e-6);
  EXPECT_GT(m500.mse, integral / (2 * M_PI / 0.1));  // the sampled loop is no better than designed
}

TEST(PerfectModel, SteadyTrackingErrorIsFirstOrderInTc) {
  // After the transient (t >= 5 s, e^{-30} ~ 1e-13) only the hold error remains.
  std::vector<double> late;
  for (const double rate : {500.0, 1000.0, 2000.0}) {
    SimSpec s = perfect_spec(rate, 2 * M_PI / 0.1);
    s.sim.t_start = 5.0;
    late.push_back(simulate_metrics(s, nullptr).max_abs_e);
  }
  EXPECT_LT(late[0], 5e-4);
  for (std::size_t i = 1; i < late.size(); ++i) {
    EXPECT_GE(late[i - 1] / late[i], 1.8) << i;
    EXPECT_LE(late[i - 1] / late[i], 2.2) << i;
  }
}

// ---------------------------------------------------------------- sampling

TEST(Simulator, DefaultHorizonHas31416Samples) {
  const Config c = load_paper("fl");
  EXPECT_NEAR(c.spec.sim.horizon_s, 2 * M_PI / 0.1, 1e-12);
  std::vector<TraceRow> tr;
  const Metrics m = run_config(c, tr);
  EXPECT_EQ(m.samples, 31416u);
  EXPECT_EQ(tr.size(), 31416u);
  EXPECT_EQ(c.spec.steps_per_sample(), 2);  // 31415 intervals * 2 = 62,830 RK4 steps
}

struct SampleCase {
  double rate_hz, dt, horizon_s;
  std::size_t samples;  // floor(T/Tc + 1e-9) + 1, worked out by hand
};

TEST(Simulator, SampleCountAndSpacing) {
  const std::vector<SampleCase> cases = {
      {500, 1e-3, 1.0, 501},    // 1/0.002 is 500 up to rounding: the 1e-9 keeps the last sample
      {500, 1e-3, 0.999, 500},  {500, 1e-3, 1.001, 501}, {500, 1e-3, 0.0021, 2},
      {1000, 1e-3, 0.5, 501},   {250, 1e-3, 0.1, 26},    {500, 5e-4, 0.3, 151},
      {500, 1e-3, 2 * M_PI / 0.1, 31416},
  };
  for (const auto& k : cases) {
    SimSpec s;
    s.sim.controller_rate_hz = k.rate_hz;
    s.sim.dt = k.dt;
    s.sim.horizon_s = k.horizon_s;
    std::vector<TraceRow> tr;
    const Metrics m = simulate_trace(s, nullptr, tr);
    EXPECT_EQ(m.samples, k.samples) << k.rate_hz << " Hz, T = " << k.horizon_s;
    ASSERT_EQ(tr.size(), k.samples);
    const double tc = 1.0 / k.rate_hz;
    for (std::size_t i = 0; i < tr.size(); ++i) ASSERT_EQ(tr[i].t, static_cast<double>(i) * tc) << i;
    EXPECT_LE(tr.back().t, k.horizon_s + 1e-9);
    EXPECT_GT(tr.back().t + tc, k.horizon_s);  // no sample left out
  }
}

TEST(Simulator, TraceColumnsFollowTheModel) {
  const Config c = load_paper("fl");
  std::vector<TraceRow> tr;
  run_config(c, tr);
  const DeadZone dz{-0.1, 1.5, 1.0, 1.0};
  for (std::size_t k = 0; k < tr.size(); k += 97) {
    const auto& r = tr[k];
    EXPECT_NEAR(r.x_d, 0.5 * std::sin(0.1 * r.t), 1e-15) << r.t;
    EXPECT_EQ(r.e, r.x - r.x_d);
    // Ps(t) = 7e6*(1 + 0.12 sin(2 pi 0.05 t)), evaluated at the plant step time n*dt = t_k.
    EXPECT_NEAR(r.Ps, 7e6 * (1 + 0.12 * std::sin(2 * M_PI * 0.05 * r.t)), 1e-12 * 7e6) << r.t;
    const double usat = std::clamp(r.u, -6.0, 6.0);
    const double v = usat >= dz.delta_r ? usat - dz.delta_r : (usat <= dz.delta_l ? usat - dz.delta_l : 0.0);
    EXPECT_EQ(r.v, v) << r.t;
  }
  EXPECT_EQ(tr[0].x, 0.0);  // X(0) = 0
  EXPECT_EQ(tr[0].e, 0.0);
}

// ---------------------------------------------------------------- entry points, determinism

TEST(Simulator, EntryPointsAgreeBitForBit) {
  const Config c = load_paper("sm_sat_equal");
  const auto f = c.fuzzy->make();
  const Metrics a = simulate_metrics(c.spec, &f);
  const Metrics b = simulate<double>(c.spec, &f);
  std::vector<TraceRow> tr;
  const Metrics t = simulate_trace(c.spec, &f, tr);
  expect_bit_identical(a, b);
  expect_bit_identical(a, t);
  expect_bit_identical(a, run_config(c));
}

TEST(Simulator, DeterministicAcrossRunsAndThreads) {
  // fl_equal is chaotic (MODEL.md section 8): any hidden state, uninitialised value or
  // order-dependent reduction would show as a different MSE.
  const Config c = load_paper("fl_equal");
  const Metrics first = run_config(c);
  expect_bit_identical(first, run_config(c));
  Metrics r1, r2;
  std::thread t1([&] { r1 = run_config(c); });
  std::thread t2([&] { r2 = run_config(c); });
  t1.join();
  t2.join();
  expect_bit_identical(first, r1);
  expect_bit_identical(first, r2);
}

// ---------------------------------------------------------------- Jet instantiation

using Jet2 = ceres::Jet<double, 2>;

// The config's compensator in Jet form; output D_r (of the 1-D vector, before any diagonal
// expansion) carries derivative slot 0.
TskCompensator<Jet2> jet_compensator(const FuzzySpec& f, int r) {
  std::vector<Jet2> ce(f.centers_e.begin(), f.centers_e.end()), cde(f.centers_de.begin(), f.centers_de.end());
  std::vector<Jet2> out(f.outputs.begin(), f.outputs.end());
  out[r] = Jet2(f.outputs[r], 0);
  if (f.rules == RuleBase::grid && !f.table) out = diagonal_table<Jet2>(out);
  return TskCompensator<Jet2>(f.rules, f.tnorm, ce, cde, out);
}

TEST(SimulatorJet, ValuePartMatchesDoubleRun) {
  // Not bit-for-bit: ceres computes a/b as a*(1/b), which rounds differently from the double
  // division (one ulp per division). For well-behaved (non-chaotic) loops the two runs then
  // agree to ~1e-15; 1e-12 relative leaves room for accumulation over 31,416 samples.
  for (const std::string name : {"sm_sat", "fl", "sm_sat_equal_grid", "fl_heuristic_grid"}) {
    const Config c = load_paper(name);
    const Metrics md = run_config(c);
    Metrics mj;
    if (c.fuzzy) {
      const auto fj = jet_compensator(*c.fuzzy, 4);
      mj = simulate<Jet2>(c.spec, &fj);
    } else {
      mj = simulate<Jet2>(c.spec, static_cast<const TskCompensator<Jet2>*>(nullptr));
    }
    EXPECT_EQ(mj.samples, md.samples) << name;
    EXPECT_EQ(mj.diverged, md.diverged) << name;
    // FL amplifies rounding differences (its a1 cancellation is nearly undamped, MODEL.md
    // section 8) and fl_heuristic_grid switches hard (156 V/s): there the runs agree to ~2e-10.
    const double tol = name == "fl_heuristic_grid" ? 1e-8 : 1e-12;
    expect_rel(mj.mse, md.mse, tol, name.c_str());
    expect_rel(mj.std_x, md.std_x, tol, name.c_str());
    expect_rel(mj.effort, md.effort, tol, name.c_str());
    expect_rel(mj.iae, md.iae, tol, name.c_str());
    expect_rel(mj.chattering, md.chattering, std::fmax(tol, 1e-9), name.c_str());
  }
}

TEST(SimulatorJet, GradientOfMseMatchesCentralDifference) {
  // The Jet's derivative through the whole closed loop, dMSE/dD_4, accumulated by an observer
  // (Metrics are plain doubles), against a central difference of the double simulation. The
  // SM (sat) grid loop is smooth enough for this to be meaningful (MODEL.md section 8).
  const Config c = load_paper("sm_sat_equal_grid");
  const auto fj = jet_compensator(*c.fuzzy, 4);
  Jet2 se2(0.0);
  std::size_t n = 0;
  simulate<Jet2>(c.spec, &fj, [&](const Sample<Jet2>& s) {
    se2 += s.e * s.e;
    ++n;
  });
  const Jet2 mse = se2 / static_cast<double>(n);
  const double D4 = c.fuzzy->outputs[4];
  auto mse_at = [&](double d4) {
    FuzzySpec f = *c.fuzzy;
    f.outputs[4] = d4;
    const auto comp = f.make();
    return simulate_metrics(c.spec, &comp).mse;
  };
  const double h = 1e-3 * std::fabs(D4);
  const double fd = (mse_at(D4 + h) - mse_at(D4 - h)) / (2 * h);
  EXPECT_NEAR(mse.a, run_config(c).mse, 1e-12 * mse.a);
  ASSERT_NE(fd, 0.0);
  // Measured agreement ~2e-5 (the difference quotient's own error); 1e-4 allowed.
  EXPECT_NEAR(mse.v[0], fd, 1e-4 * std::fabs(fd));
}

// ---------------------------------------------------------------- divergence

TEST(Simulator, DivergenceOnTinyXLimit) {
  // SM (sat) pushes through the +1.5 V dead-zone within ~1.4 s (FL sits in it for half a
  // period), so with a 1 mm limit it "diverges" early in the run.
  Config c = load_paper("sm_sat");
  c.spec.sim.x_limit = 1e-3;
  std::vector<TraceRow> tr;
  const Metrics m = run_config(c, tr);
  ASSERT_TRUE(m.diverged);
  // The observer saw the offending sample, the metrics exclude it.
  ASSERT_EQ(tr.size(), m.samples + 1);
  EXPECT_GT(std::fabs(tr.back().x), 1e-3);
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) ASSERT_LE(std::fabs(tr[k].x), 1e-3) << k;
  EXPECT_EQ(m.diverged_at_s, tr.back().t);
  EXPECT_GT(m.diverged_at_s, 0.02);  // x_d itself needs 0.02 s to reach 1 mm
  EXPECT_LT(m.diverged_at_s, 5.0);
  for (const double v : {m.mse, m.rmse, m.std_x, m.max_abs_e, m.iae, m.effort, m.chattering, m.max_abs_u})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(m.mse, 0.0);
  // And the metrics are those of the samples before divergence.
  double se2 = 0;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) se2 += tr[k].e * tr[k].e;
  expect_rel(m.mse, se2 / static_cast<double>(m.samples), 1e-12, "mse before divergence");
}

TEST(Simulator, DivergenceOnFirstSampleGivesEmptyFiniteMetrics) {
  // |u(0)| ~ 108*0.05/229 = 0.024 V > 1e-3: the very first sample diverges.
  Config c = load_paper("fl");
  c.spec.sim.u_limit = 1e-3;
  const Metrics m = run_config(c);
  EXPECT_TRUE(m.diverged);
  EXPECT_EQ(m.diverged_at_s, 0.0);
  EXPECT_EQ(m.samples, 0u);
  for (const double v : {m.mse, m.rmse, m.std_x, m.max_abs_e, m.iae, m.effort, m.chattering, m.max_abs_u})
    EXPECT_EQ(v, 0.0);
}

// ---------------------------------------------------------------- metric definitions

// The MODEL.md section 5 definitions, recomputed from the trace (two-pass std, own loops).
Metrics metrics_from_trace(const std::vector<TraceRow>& tr, double t_start, double tc, double u_max) {
  std::vector<const TraceRow*> w;
  for (const auto& r : tr)
    if (r.t >= t_start - 1e-12) w.push_back(&r);
  Metrics m;
  m.samples = w.size();
  const double n = static_cast<double>(w.size());
  double mean_x = 0;
  for (const auto* r : w) mean_x += r->x / n;
  double var = 0, chat = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const auto& r = *w[k];
    const double us = std::clamp(r.u, -u_max, u_max);
    m.mse += r.e * r.e / n;
    var += (r.x - mean_x) * (r.x - mean_x) / n;
    m.max_abs_e = std::max(m.max_abs_e, std::fabs(r.e));
    m.iae += std::fabs(r.e) * tc;
    m.effort += us * us / n;
    if (k > 0) chat += std::fabs(us - std::clamp(w[k - 1]->u, -u_max, u_max));
    m.max_abs_u = std::max(m.max_abs_u, std::fabs(r.u));
  }
  m.rmse = std::sqrt(m.mse);
  m.std_x = std::sqrt(var);
  m.chattering = chat / (w.back()->t - w.front()->t);
  return m;
}

TEST(Metrics, DefinitionsAgainstTrace) {
  for (const std::string name : {"fl", "sm_sign", "sm_sat_equal", "fl_heuristic_grid"})
    for (const double t_start : {0.0, 10.0}) {
      Config c = load_paper(name);
      c.spec.sim.t_start = t_start;
      std::vector<TraceRow> tr;
      const Metrics m = run_config(c, tr);
      ASSERT_FALSE(m.diverged) << name;
      const Metrics r = metrics_from_trace(tr, t_start, c.spec.controller_period(), c.spec.plant.u_max);
      const std::string what = name + " t_start=" + std::to_string(t_start);
      EXPECT_EQ(m.samples, r.samples) << what;
      if (t_start == 10.0) {
        EXPECT_EQ(m.samples, 31416u - 5000u) << what;  // t_k >= 10 s: k >= 5000
      }
      expect_rel(m.mse, r.mse, 1e-12, (what + " mse").c_str());
      expect_rel(m.rmse, r.rmse, 1e-12, (what + " rmse").c_str());
      expect_rel(m.std_x, r.std_x, 1e-12, (what + " std_x").c_str());
      expect_rel(m.max_abs_e, r.max_abs_e, 1e-15, (what + " max_abs_e").c_str());
      expect_rel(m.iae, r.iae, 1e-12, (what + " iae").c_str());
      expect_rel(m.effort, r.effort, 1e-12, (what + " effort").c_str());
      expect_rel(m.chattering, r.chattering, 1e-12, (what + " chattering").c_str());
      expect_rel(m.max_abs_u, r.max_abs_u, 1e-15, (what + " max_abs_u").c_str());
    }
}

TEST(Metrics, EffortUsesSaturatedCommand) {
  // FL + equal commands far beyond the 6 V limit (|u| reaches ~5e4 V when the chaotic loop
  // swings), but effort and chattering see sat(u): effort <= u_max^2 while max_abs_u >> u_max.
  const Metrics m = run_config(load_paper("fl_equal"));
  EXPECT_GT(m.max_abs_u, 6.0);
  EXPECT_LE(m.effort, 36.0);
  EXPECT_GT(m.effort, 0.0);
}

}  // namespace
}  // namespace ehs
