// Plant model (docs/MODEL.md section 1 and 2): coefficients, input gain, actuator chain,
// supply fluctuation and the RK4 integrator. Expected values are recomputed here from the
// formulas with independent arithmetic (or by hand), never read back from the library.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <ceres/jet.h>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "ehs/plant/plant.hpp"

namespace ehs {
namespace {

using Jet1 = ceres::Jet<double, 1>;

// ---------------------------------------------------------------- coefficients

TEST(PlantCoefficients, DefaultParamsMatchHandArithmetic) {
  const PlantCoefficients c = coefficients(PlantParams{});
  // By hand with the MODEL.md table (Vt*Mt = 0.015, 4*beta = 2.8e9):
  //   a0 = 2.8e9*2e-12*75/0.015                         = 0.42/0.015          = 28
  //   a1 = 75/250 + 2.8e9*9e-8/0.015 + 2.8e9*2e-12*100/0.015 = 0.3 + 16800 + 112/3
  //   a2 = 100/250 + 2.8e9*2e-12/6e-5                   = 0.4 + 280/3
  const double a0 = 28.0;
  const double a1 = 0.3 + 16800.0 + 112.0 / 3.0;
  const double a2 = 0.4 + 280.0 / 3.0;
  EXPECT_NEAR(c.a0, a0, 1e-12 * a0);
  EXPECT_NEAR(c.a1, a1, 1e-12 * a1);
  EXPECT_NEAR(c.a2, a2, 1e-12 * a2);
  // The rounded figures MODEL.md prints (a0 ~ 28, a1 ~ 1.684e4, a2 ~ 93.73), to their last digit.
  EXPECT_NEAR(c.a0, 28.0, 0.5);
  EXPECT_NEAR(c.a1, 1.684e4, 0.005e4);
  EXPECT_NEAR(c.a2, 93.73, 0.005);
  // b_gain = 4*beta*Ap/(Vt*Mt) * Cd*w*kv / sqrt(rho) = 5.6e7 * 4.5e-8 / sqrt(850) = 2.52/sqrt(850).
  EXPECT_NEAR(c.b_gain, 2.52 / std::sqrt(850.0), 1e-12 * c.b_gain);
  EXPECT_DOUBLE_EQ(c.inv_Ap, 1.0 / 3e-4);
  // paper-presets.json: b(Ps_hat, PL = 0) = 7.6229e7*kv = 228.7 1/(V s^3).
  const PlantParams p;
  EXPECT_NEAR(c.b_gain * std::sqrt(p.Ps) / p.kv, 7.6229e7, 0.00005e7);
  EXPECT_NEAR(c.b_gain * std::sqrt(p.Ps), 228.7, 0.05);
}

TEST(PlantCoefficients, FollowEveryParameter) {
  // A non-default parameter set catches a formula that only works by coincidence of defaults
  // (e.g. a swapped Ks/Bt, which is the erratum MODEL.md fixes).
  PlantParams p;
  p.Mt = 100;
  p.Vt = 1e-4;
  p.Ap = 5e-4;
  p.Ks = 1000;
  p.Bt = 300;
  p.beta = 1e9;
  p.Ctp = 1e-11;
  p.Cd = 0.7;
  p.w = 0.01;
  p.rho = 900;
  p.kv = 2e-6;
  const PlantCoefficients c = coefficients(p);
  // Vt*Mt = 0.01, 4*beta = 4e9.
  const double a0 = 4e9 * 1e-11 * 1000 / 0.01;                             // 4000
  const double a1 = 1000.0 / 100 + 4e9 * 25e-8 / 0.01 + 4e9 * 1e-11 * 300 / 0.01;  // 10 + 1e5 + 1200
  const double a2 = 300.0 / 100 + 4e9 * 1e-11 / 1e-4;                      // 3 + 400
  EXPECT_NEAR(c.a0, 4000.0, 1e-12 * a0);
  EXPECT_NEAR(c.a1, 101210.0, 1e-12 * a1);
  EXPECT_NEAR(c.a2, 403.0, 1e-12 * a2);
  EXPECT_NEAR(c.b_gain, 4e9 * 5e-4 / 0.01 * 0.7 * 0.01 * 2e-6 / 30.0, 1e-12 * c.b_gain);
}

// ---------------------------------------------------------------- input gain

TEST(InputGain, HandComputedAtKnownState) {
  const PlantParams p;
  const PlantCoefficients c = coefficients(p);
  // x = 0.1 m, x' = 0.01 m/s, x'' = 0.2 m/s^2:
  //   PL = (250*0.2 + 100*0.01 + 75*0.1)/3e-4 = 58.5/3e-4 = 195000 Pa.
  const double PL = load_pressure(c, 0.1, 0.01, 0.2);
  EXPECT_NEAR(PL, 195000.0, 1e-9 * 195000.0);
  // b = 2.52*sqrt((7e6 -/+ 195000)/850): 6805000 for v > 0, 7195000 for v < 0, 7e6 for v = 0.
  const double b_pos = 2.52 * std::sqrt(6805000.0 / 850.0);
  const double b_neg = 2.52 * std::sqrt(7195000.0 / 850.0);
  const double b_zero = 2.52 * std::sqrt(7e6 / 850.0);
  EXPECT_NEAR(input_gain(c, 7e6, +1.0, PL), b_pos, 1e-12 * b_pos);
  EXPECT_NEAR(input_gain(c, 7e6, -1.0, PL), b_neg, 1e-12 * b_neg);
  EXPECT_NEAR(input_gain(c, 7e6, 0.0, PL), b_zero, 1e-12 * b_zero);
  EXPECT_NEAR(b_pos, 225.47, 0.01);  // sanity of the hand arithmetic itself
  EXPECT_NEAR(b_neg, 231.85, 0.01);

  // The same gain through the plant's right-hand side, for both signs of v.
  const PlantState<double> X{0.1, 0.01, 0.2};
  const double lin = -c.a0 * 0.1 - c.a1 * 0.01 - c.a2 * 0.2;
  for (const double v : {2.0, -3.0}) {
    const PlantState<double> dX = plant_rhs(c, X, v, 7e6);
    EXPECT_EQ(dX[0], 0.01);
    EXPECT_EQ(dX[1], 0.2);
    const double b = v > 0 ? b_pos : b_neg;
    EXPECT_NEAR(dX[2], lin + b * v, 1e-12 * std::fabs(lin + b * v)) << "v = " << v;
  }
  // v = 0: no flow at all, the third row is the linear part alone.
  EXPECT_NEAR(plant_rhs(c, X, 0.0, 7e6)[2], lin, 1e-12 * std::fabs(lin));
}

TEST(InputGain, ZeroNotNanWhenLoadPressureExceedsSupply) {
  const PlantParams p;
  const PlantCoefficients c = coefficients(p);
  // x'' = 1e4 m/s^2: PL = 250*1e4/3e-4 = 8.3e9 Pa >> Ps. A valve opened towards the loaded
  // chamber (sgn = +1) passes no flow: b = 0, never sqrt(negative) = NaN.
  const double PL = load_pressure(c, 0.0, 0.0, 1e4);
  ASSERT_GT(PL, 7e6);
  EXPECT_EQ(input_gain(c, 7e6, +1.0, PL), 0.0);
  EXPECT_GT(input_gain(c, 7e6, -1.0, PL), 0.0);  // the other direction still flows
  EXPECT_EQ(input_gain(c, 7e6, -1.0, -PL), 0.0);  // mirrored case
  // Exactly closed orifice (Ps - PL == 0) is 0 too.
  EXPECT_EQ(input_gain(c, 7e6, +1.0, 7e6), 0.0);

  const PlantState<double> X{0.0, 0.0, 1e4};
  const PlantState<double> dX = plant_rhs(c, X, 1.0, 7e6);
  EXPECT_TRUE(std::isfinite(dX[2]));
  EXPECT_NEAR(dX[2], -c.a2 * 1e4, 1e-12 * c.a2 * 1e4);

  // With a Jet the derivative is a finite 0 as well (no infinite slope of sqrt at 0).
  const Jet1 PLj(PL, 0);
  const Jet1 bj = input_gain(c, 7e6, +1.0, PLj);
  EXPECT_EQ(bj.a, 0.0);
  EXPECT_EQ(bj.v[0], 0.0);
}

// ---------------------------------------------------------------- actuator chain

struct DeadZoneCase {
  double u, expected;
};

TEST(DeadZone, TableBothSidesBreakPointsAndInside) {
  // Unequal slopes so that a swapped m_l/m_r or delta_l/delta_r shows.
  const DeadZone dz{-0.1, 1.5, 0.8, 1.2};
  const std::vector<DeadZoneCase> cases = {
      {6.0, 1.2 * 4.5},    {2.0, 1.2 * 0.5},  {1.5 + 1e-9, 1.2e-9}, {1.5, 0.0},  {1.4999, 0.0},
      {0.7, 0.0},          {0.0, 0.0},        {-0.0999, 0.0},       {-0.1, 0.0}, {-0.1 - 1e-9, -0.8e-9},
      {-0.2, 0.8 * -0.1},  {-6.0, 0.8 * -5.9},
  };
  for (const auto& k : cases) EXPECT_NEAR(dead_zone(k.u, dz), k.expected, 1e-15) << "u = " << k.u;
  // Continuous at both break points, and DZ(u) = m*u - d(u) with d bounded (here by m*delta).
  for (const double u : {-50.0, -6.0, 6.0, 50.0}) {
    const double m = u > 0 ? 1.2 : 0.8;
    const double d = m * u - dead_zone(u, dz);
    EXPECT_NEAR(d, u > 0 ? 1.2 * 1.5 : 0.8 * -0.1, 1e-12);
  }
  // Jet: slope m_r / m_l outside, 0 inside.
  EXPECT_EQ(dead_zone(Jet1(3.0, 0), dz).v[0], 1.2);
  EXPECT_EQ(dead_zone(Jet1(-3.0, 0), dz).v[0], 0.8);
  EXPECT_EQ(dead_zone(Jet1(0.5, 0), dz).v[0], 0.0);
}

TEST(Saturate, Table) {
  const std::vector<DeadZoneCase> cases = {{7.0, 6.0},  {6.0, 6.0},   {5.999, 5.999}, {0.0, 0.0},
                                           {-3.3, -3.3}, {-6.0, -6.0}, {-1e9, -6.0},   {1e9, 6.0}};
  for (const auto& k : cases) EXPECT_EQ(saturate(k.u, 6.0), k.expected) << "u = " << k.u;
  EXPECT_EQ(saturate(Jet1(7.0, 0), 6.0).v[0], 0.0);  // clamped: no derivative
  EXPECT_EQ(saturate(Jet1(2.0, 0), 6.0).v[0], 1.0);
}

// ---------------------------------------------------------------- supply fluctuation

// MODEL.md's SplitMix64, written out again so the test does not trust the library's copy.
std::uint64_t reference_splitmix64(std::uint64_t z) {
  z = z + 0x9E3779B97F4A7C15ULL;
  std::uint64_t y = z ^ (z >> 30);
  y = y * 0xBF58476D1CE4E5B9ULL;
  y = (y ^ (y >> 27)) * 0x94D049BB133111EBULL;
  return y ^ (y >> 31);
}

double reference_u01(std::uint64_t seed, std::uint64_t k) {
  // U_k = (splitmix64((seed << 32) ^ k) >> 11) / 2^53
  return std::ldexp(static_cast<double>(reference_splitmix64((seed << 32) ^ k) >> 11), -53);
}

TEST(SupplyEps, SplitMix64KnownOutputs) {
  // The published SplitMix64 sequence for state 0 (Vigna's reference generator): outputs are
  // splitmix64(0), splitmix64(golden), splitmix64(2*golden).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64(2 * 0x9E3779B97F4A7C15ULL), 0x06C45D188009454FULL);
  for (const std::uint64_t z : {1ULL, 42ULL, 0xFFFFFFFFFFFFFFFFULL, 0x123456789ABCDEFULL})
    EXPECT_EQ(splitmix64(z), reference_splitmix64(z));
}

TEST(SupplyEps, NoneConstantSine) {
  SupplyFluctuation f;
  f.profile = FluctuationProfile::none;
  for (const double t : {0.0, 1.3, 62.8}) EXPECT_EQ(supply_eps(f, t), 0.0);

  f.profile = FluctuationProfile::constant;
  f.amplitude = -0.07;  // "constant" is an offset, either sign
  for (const double t : {0.0, 1.3, 62.8}) EXPECT_EQ(supply_eps(f, t), -0.07);

  f.profile = FluctuationProfile::sine;
  f.amplitude = 0.12;
  f.frequency_hz = 0.05;  // period 20 s
  f.phase = 0.0;
  EXPECT_NEAR(supply_eps(f, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(supply_eps(f, 5.0), 0.12, 1e-15);   // quarter period
  EXPECT_NEAR(supply_eps(f, 15.0), -0.12, 1e-15);
  EXPECT_NEAR(supply_eps(f, 10.0), 0.0, 1e-15);
  EXPECT_NEAR(supply_eps(f, 20.0 / 12.0), 0.06, 1e-15);  // sin(pi/6) = 1/2
  f.phase = M_PI / 2;
  EXPECT_NEAR(supply_eps(f, 0.0), 0.12, 1e-15);
  EXPECT_NEAR(supply_eps(f, 10.0), -0.12, 1e-15);
}

TEST(SupplyEps, RandomMatchesModelFormula) {
  SupplyFluctuation f;
  f.profile = FluctuationProfile::random;
  f.amplitude = 0.12;
  for (const double hold : {1.0, 0.25, 0.1}) {
    f.hold_s = hold;
    for (const std::uint64_t seed : {0ULL, 1ULL, 12345ULL, 0xFFFFFFFFULL}) {
      f.seed = seed;
      for (const std::uint64_t k : {0ULL, 1ULL, 2ULL, 7ULL, 1000ULL}) {
        const double expected = 0.12 * (2.0 * reference_u01(seed, k) - 1.0);
        // Anywhere inside interval k (start, middle, just before its end) gives draw k.
        for (const double frac : {0.0, 0.5, 0.999})
          EXPECT_EQ(supply_eps(f, (static_cast<double>(k) + frac) * hold), expected)
              << "hold " << hold << " seed " << seed << " k " << k << " frac " << frac;
      }
    }
  }
  // Interval boundaries that are not representable: 0.3/0.1 = 2.9999999999999996 in double;
  // the 1e-12 of MODEL.md puts it in interval 3.
  f.hold_s = 0.1;
  f.seed = 3;
  EXPECT_EQ(supply_eps(f, 0.3), 0.12 * (2.0 * reference_u01(3, 3) - 1.0));
  EXPECT_EQ(supply_eps(f, 0.7), 0.12 * (2.0 * reference_u01(3, 7) - 1.0));
  // Different seeds draw different sequences.
  SupplyFluctuation g = f;
  g.seed = 4;
  EXPECT_NE(supply_eps(f, 0.05), supply_eps(g, 0.05));
}

TEST(SupplyEps, RandomBoundedAndSpread) {
  SupplyFluctuation f;
  f.profile = FluctuationProfile::random;
  f.amplitude = 0.12;
  f.hold_s = 0.5;
  f.seed = 7;
  double lo = 1, hi = -1, sum = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double e = supply_eps(f, (k + 0.5) * f.hold_s);
    ASSERT_LE(std::fabs(e), 0.12);
    lo = std::fmin(lo, e);
    hi = std::fmax(hi, e);
    sum += e;
  }
  // Uniform on [-0.12, 0.12]: with 2000 draws the extremes are within 1 % of the bounds
  // (probability of failing ~ 2*exp(-20)) and the mean is within 5 sigma = 5*0.069/sqrt(2000).
  EXPECT_LT(lo, -0.12 * 0.99);
  EXPECT_GT(hi, 0.12 * 0.99);
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.12 / std::sqrt(3.0) / std::sqrt(static_cast<double>(n)));
}

// ---------------------------------------------------------------- RK4 order

// Integrates from t = 0 to n*dt with the plant's RK4, evaluating Ps at every stage time.
PlantState<double> integrate(const PlantParams& p, PlantState<double> X, double v, double T, int n) {
  const PlantCoefficients c = coefficients(p);
  const double dt = T / n;
  auto ps = [&](double t) { return p.Ps * (1.0 + supply_eps(p.supply, t)); };
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    rk4_step(c, X, v, dt, ps(t), ps(t + 0.5 * dt), ps(t + dt));
  }
  return X;
}

double distance(const PlantState<double>& a, const PlantState<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(Rk4, FourthOrderAgainstMatrixExponential) {
  // v = 0 makes the plant linear: X' = A X, A = [[0,1,0],[0,0,1],[-a0,-a1,-a2]], whose exact
  // solution is expm(A T) X0. The fast pair of eigenvalues (~ -47 +- 121i) limits dt: with
  // dt <= 2e-3 |lambda*dt| <= 0.26, well inside RK4's stability region and in its asymptotic range.
  const PlantParams p;
  const PlantCoefficients c = coefficients(p);
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, 0, 1, -c.a0, -c.a1, -c.a2;
  const PlantState<double> X0{0.01, 0.1, 1.0};
  const double T = 0.04;
  const Eigen::Vector3d exact = (A * T).exp() * Eigen::Vector3d(X0[0], X0[1], X0[2]);
  const PlantState<double> Xe{exact[0], exact[1], exact[2]};

  std::vector<double> err;
  for (const int n : {20, 40, 80, 160}) err.push_back(distance(integrate(p, X0, 0.0, T, n), Xe));
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double ratio = err[i - 1] / err[i];
    EXPECT_GE(ratio, 14.0) << "halving dt " << i;
    EXPECT_LE(ratio, 18.0) << "halving dt " << i;
  }
  // And the errors themselves are small (dt = 1e-3 is the simulator's step).
  EXPECT_LT(err[1], 1e-4 * std::sqrt(exact.squaredNorm()));
}

TEST(Rk4, FourthOrderNonlinearTimeVaryingSupply) {
  // Constant v != 0: the orifice term b(X, t)*v is nonlinear in the state and, with a fast
  // sine supply, explicitly time dependent. Fourth order only survives if Ps is evaluated at
  // the stage times t, t + dt/2, t + dt. Reference: the same scheme at dt/64 of the finest step.
  // The input term makes the problem stiffer than the linear one: at dt = 2e-3 the ratio is
  // still ~20 (pre-asymptotic), so the steps here are dt = 5e-4 ... 6.25e-5 (ratios 17.2 ... 16.3).
  PlantParams p;
  p.supply.profile = FluctuationProfile::sine;
  p.supply.amplitude = 0.12;
  p.supply.frequency_hz = 5.0;
  const PlantState<double> X0{0.01, 0.02, 0.5};
  const double T = 0.04;
  const double v = 2.0;
  const PlantState<double> ref = integrate(p, X0, v, T, 640 * 64);

  std::vector<double> err;
  for (const int n : {80, 160, 320, 640}) err.push_back(distance(integrate(p, X0, v, T, n), ref));
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double ratio = err[i - 1] / err[i];
    EXPECT_GE(ratio, 14.0) << "halving dt " << i;
    EXPECT_LE(ratio, 18.0) << "halving dt " << i;
  }
  // The run is really nonlinear: the input term moved the state away from the v = 0 solution.
  EXPECT_GT(distance(ref, integrate(p, X0, 0.0, T, 160 * 64)), 1e3 * err.back());
}

}  // namespace
}  // namespace ehs
