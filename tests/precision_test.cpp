// `fuzzy.precision` and `ehstune export --format c --precision float|q31|q15`: the generated C
// compiles with strict flags, q31/q15 use no floating point, and on >= 10^5 points it returns bit
// for bit what ehstune's own variant (include/ehs/fuzzy/precision.hpp) returns, which is what the
// simulator evaluates; the worst-case error stated in the header holds on those points outside
// the jump band (and the band behaves as stated inside it). FL and SM, paired and grid, product
// and min. Plus the config key, the CLI, the evaluator's routing and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ehs/config/config.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/fuzzy/precision.hpp"
#include "ehs/report/export.hpp"

namespace {

namespace fs = std::filesystem;
using ehs::Precision;
using ehs_test::run_cli;
using ehs_test::run_program;

/// Reads "e de" lines (hex floats) and prints d as a hex double, converting exactly as the
/// simulator does. @P@: float, q31 or q15.
const char* kHarnessFloat = R"(#include <stdio.h>
#include "ehs_compensator_float.h"
int main(void) {
  double e, de;
  while (scanf("%lf %lf", &e, &de) == 2) printf("%a\n", (double)ehs_compensator_float((float)e, (float)de));
  return 0;
}
)";
const char* kHarnessQ = R"(#include <stdio.h>
#include "ehs_compensator_@p@.h"
int main(void) {
  double e, de;
  while (scanf("%lf %lf", &e, &de) == 2)
    printf("%a\n", ehs_@p@_to_real(ehs_compensator_@p@(ehs_@p@_from_real(e, EHS_@P@_FRAC_E),
                                                       ehs_@p@_from_real(de, EHS_@P@_FRAC_DE)), EHS_@P@_FRAC_D));
  return 0;
}
)";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

struct Case {
  const char* result;  ///< under tests/data/results/ (copies of committed results)
  const char* edit;    ///< "" or "min" (t-norm changed), "table" (a grid table of its own)
  Precision precision;
};

std::string case_name(const ::testing::TestParamInfo<Case>& i) {
  std::string s = std::string(i.param.result) + "_" + i.param.edit + "_" + ehs::precision_name(i.param.precision);
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

/// The committed result, optionally edited; returns the file to export.
std::string prepare(const Case& k, const fs::path& work) {
  std::string result = std::string(EHS_SOURCE_DIR) + "/tests/data/results/" + k.result + ".json";
  const std::string edit = k.edit;
  if (edit.empty()) return result;
  nlohmann::json cfg = ehs_test::read_json(result).at("config");
  if (edit == "min") cfg["fuzzy"]["tnorm"] = "min";
  if (edit == "table") {
    const auto d = cfg["fuzzy"]["outputs"].get<std::vector<double>>();
    nlohmann::json t = nlohmann::json::array();
    for (std::size_t i = 0; i < d.size(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t j = 0; j < d.size(); ++j) row.push_back(0.5 * (d[i] + d[j]) + 0.1 * std::sin(1.0 + i + 3.0 * j));
      t.push_back(row);
    }
    cfg["fuzzy"]["outputs"] = t;
  }
  const std::string out = (work / "variant.json").string();
  ehs_test::spit(out, cfg.dump(2));
  return out;
}

double stated_bound(const std::string& header, const std::string& name = "EHS_ERROR_BOUND") {
  const std::string key = "#define " + name + " (";
  const std::size_t p = header.find(key);
  if (p == std::string::npos) return std::nan("");
  return std::strtod(header.c_str() + p + key.size(), nullptr);
}

std::vector<double> read_column(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string w;
  while (in >> w) v.push_back(std::strtod(w.c_str(), nullptr));
  return v;
}

/// Records what the compensator saw and returned at every controller sample (delegating).
struct Recording {
  const ehs::CompensatorVariant* v;
  mutable std::vector<std::array<double, 3>> seen;
  double operator()(double e, double de) const {
    const double d = std::visit([&](const auto& c) { return c(e, de); }, *v);
    seen.push_back({e, de, d});
    return d;
  }
};

class PrecisionExport : public ::testing::TestWithParam<Case> {};

TEST_P(PrecisionExport, CompilesStrictlyMatchesBitForBitAndHoldsItsBound) {
  const std::string cc = ehs_test::find_in_path("cc");
  EHS_REQUIRE_CLIENT(!cc.empty(), "a C compiler (cc)");
  const Case k = GetParam();
  const std::string p = ehs::precision_name(k.precision);
  ehs_test::TempDir tmp("ehs_precision");
  const fs::path work = tmp.subdir("work");
  const std::string result = prepare(k, work);
  const ehs_test::Cli ex = run_cli({"export", result, "--format", "c", "--precision", p, "--out", "gen"}, work);
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  const std::string stem = "ehs_compensator_" + p;
  const std::string header = ehs_test::slurp(work / "gen" / (stem + ".h"));
  const std::string source = ehs_test::slurp(work / "gen" / (stem + ".c"));
  const double bound = stated_bound(header);
  ASSERT_TRUE(bound >= 0) << "no EHS_ERROR_BOUND in the header";
  const std::vector<double> tier_w = ehs::precision_tiers(k.precision);
  std::vector<double> tier_bound{bound};
  for (const char* n : {"EHS_ERROR_BOUND_W64", "EHS_ERROR_BOUND_W16", "EHS_ERROR_BOUND_W4"}) {
    tier_bound.push_back(stated_bound(header, n));
    ASSERT_TRUE(tier_bound.back() >= 0) << "no " << n << " in the header";
  }
  ASSERT_EQ(tier_w.size(), tier_bound.size());
  if (k.precision != Precision::f32) {
    // Integer arithmetic only: no floating type before the host-side conversions.
    const std::string body = source.substr(0, source.find("ehs_" + p + "_from_real(double"));
    EXPECT_EQ(body.find("double"), std::string::npos);
    EXPECT_EQ(body.find("float"), std::string::npos);
    EXPECT_NE(header.find("FRAC_E  = "), std::string::npos);
    EXPECT_NE(header.find("representable ["), std::string::npos);
  }
  std::string harness = k.precision == Precision::f32 ? kHarnessFloat : kHarnessQ;
  std::string P = p;
  for (char& ch : P) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  harness = replace_all(replace_all(harness, "@p@", p), "@P@", P);
  ehs_test::spit(work / "gen" / "harness.c", harness);
  std::vector<std::string> args = ehs_test::kCFlags;
  for (std::string a : {std::string("-Igen"), "gen/" + stem + ".c", std::string("gen/harness.c"), std::string("-lm"),
                        std::string("-o"), std::string("replay")})
    args.push_back(a);
  const ehs_test::Cli build = run_program(cc, args, work);
  ASSERT_EQ(build.exit_code, 0) << build.err << build.out;
  EXPECT_EQ(build.err, "") << "warnings";

  // ehstune's variant, as the simulator builds it from the config.
  const ehs::Config cfg = ehs::load_config(result);
  ehs::FuzzySpec f = *cfg.fuzzy;
  f.precision = k.precision;
  const ehs::TskCompensator<double> ref = f.make();
  const ehs::CompensatorVariant v = f.make_variant();
  ASSERT_EQ(ehs::precision_of(v), k.precision);
  auto eval = [&](double e, double de) { return std::visit([&](const auto& c) { return c(e, de); }, v); };

  // >= 10^5 points the export did not measure on (another seed), plus far outside the sets.
  std::vector<std::pair<double, double>> pts = ehs::precision_sample_points(ref, v, 20261217, 100000);
  const double se = f.centers_e.back() - f.centers_e.front(), sd = f.centers_de.back() - f.centers_de.front();
  for (double a : {-1e9, -1e3, -2.0, 2.0, 1e3, 1e9})
    for (double b : {-1e9, -1e3, -2.0, 0.0, 2.0, 1e3, 1e9}) pts.emplace_back(a * se, b * sd);
  ASSERT_GE(pts.size(), 100000u);
  std::string text;
  text.reserve(pts.size() * 48);
  char buf[96];
  for (const auto& [e, de] : pts) {
    std::snprintf(buf, sizeof buf, "%a %a\n", e, de);
    text += buf;
  }
  ehs_test::spit(work / "points.txt", text);
  const ehs_test::Cli run = run_program("/bin/sh", {"-c", "./replay < points.txt"}, work);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<double> c = read_column(run.out);
  ASSERT_EQ(c.size(), pts.size());

  double max_d = 0;
  for (double d : ref.outputs()) max_d = std::max(max_d, std::fabs(d));
  int differ = 0, over = 0, band_bad = 0;
  std::size_t band = 0;
  double worst = 0;
  std::vector<double> tier_worst(tier_w.size(), 0.0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto [e, de] = pts[i];
    const double mine = eval(e, de);
    if (!(c[i] == mine) && ++differ <= 5)
      ADD_FAILURE() << "at e=" << e << " de=" << de << ": C " << c[i] << ", ehstune " << mine;
    const double strength = ehs::precision_strength(ref, v, e, de);
    EXPECT_EQ(strength < tier_w[0], ehs::in_jump_band(ref, v, e, de));
    if (strength < tier_w[0]) {
      ++band;
      // (max |D| rounded to the output format: at most half a step, <= 2^-15 max |D|, above it)
      if (!(std::fabs(mine) <= max_d * (1 + std::ldexp(1.0, -13))) && ++band_bad <= 5)
        ADD_FAILURE() << "in the jump band at e=" << e << " de=" << de << ": |d| = " << std::fabs(mine)
                      << " > max |D| = " << max_d;
      continue;
    }
    const double err = std::fabs(mine - ref(e, de));
    worst = std::max(worst, err);
    for (std::size_t t = 0; t < tier_w.size(); ++t) {
      if (!(strength >= tier_w[t])) continue;
      tier_worst[t] = std::max(tier_worst[t], err);
      if (!(err <= tier_bound[t]) && ++over <= 5)
        ADD_FAILURE() << "error " << err << " > stated bound " << tier_bound[t] << " for W >= " << tier_w[t]
                      << " at e=" << e << " de=" << de << " (W = " << strength << ")";
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(over, 0);
  EXPECT_EQ(band_bad, 0);
  // The band is an honest exclusion: none with grid rules, a sliver with paired ones.
  if (f.rules == ehs::RuleBase::grid) {
    EXPECT_EQ(band, 0u);
  }
  EXPECT_LT(static_cast<double>(band), 0.10 * static_cast<double>(pts.size()));
  // An a-priori ceiling where W >= 1/4, so that an error in the algorithm ehstune and the C
  // share (which the measured bound would follow) still fails: float 1e-4, q31 1e-5, q15 5 % of
  // max |D|; the tiers are ordered.
  const double ceiling = (k.precision == Precision::f32 ? 1e-4 : (k.precision == Precision::q31 ? 1e-5 : 0.05)) * max_d;
  EXPECT_LE(tier_bound.back(), ceiling) << "stated bound where W >= 1/4";
  for (std::size_t t = 1; t < tier_bound.size(); ++t) EXPECT_LE(tier_bound[t], tier_bound[t - 1]);
  EXPECT_GT(worst, 0.0) << "a variant that never differs from double is suspicious";
  std::printf("[ %s ] max|D| %.4g; bounds (seen) by tier:", case_name({k, 0}).c_str(), max_d);
  for (std::size_t t = 0; t < tier_w.size(); ++t) std::printf(" W>=%.3g: %.3g (%.3g)", tier_w[t], tier_bound[t], tier_worst[t]);
  std::printf("; band %zu of %zu\n", band, pts.size());

  // The closed loop: the simulator's compensator call is this variant, and every (e, e') it saw
  // gives, in the compiled C, the d it used.
  Recording rec{&v, {}};
  const ehs::Metrics m = ehs::simulate<double>(cfg.spec, &rec);
  const ehs::Metrics mv = ehs::simulate_metrics(cfg.spec, v);
  EXPECT_EQ(m.mse, mv.mse);
  EXPECT_EQ(m.chattering, mv.chattering);
  ASSERT_GT(rec.seen.size(), 1000u);
  text.clear();
  for (const auto& s : rec.seen) {
    std::snprintf(buf, sizeof buf, "%a %a\n", s[0], s[1]);
    text += buf;
  }
  ehs_test::spit(work / "loop.txt", text);
  const ehs_test::Cli loop = run_program("/bin/sh", {"-c", "./replay < loop.txt"}, work);
  ASSERT_EQ(loop.exit_code, 0) << loop.err;
  const std::vector<double> cl = read_column(loop.out);
  ASSERT_EQ(cl.size(), rec.seen.size());
  differ = 0;
  for (std::size_t i = 0; i < cl.size(); ++i)
    if (!(cl[i] == rec.seen[i][2]) && ++differ <= 5)
      ADD_FAILURE() << "closed-loop sample " << i << ": C " << cl[i] << ", simulator " << rec.seen[i][2];
  EXPECT_EQ(differ, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Tuned, PrecisionExport,
    ::testing::Values(
        // FL, paired, product
        Case{"paper/fl_equal.cobyla", "", Precision::f32}, Case{"paper/fl_equal.cobyla", "", Precision::q31},
        Case{"paper/fl_equal.cobyla", "", Precision::q15},
        // FL, paired, min (the deploy result)
        Case{"deploy/fl.cobyla", "", Precision::f32}, Case{"deploy/fl.cobyla", "", Precision::q31},
        Case{"deploy/fl.cobyla", "", Precision::q15},
        // FL, grid, min
        Case{"paper/fl_equal_grid.cobyla", "min", Precision::f32}, Case{"paper/fl_equal_grid.cobyla", "min", Precision::q31},
        Case{"paper/fl_equal_grid.cobyla", "min", Precision::q15},
        // SM, paired, product
        Case{"paper/sm_sat_equal.cobyla", "", Precision::f32}, Case{"paper/sm_sat_equal.cobyla", "", Precision::q31},
        Case{"paper/sm_sat_equal.cobyla", "", Precision::q15},
        // SM, grid, product (deploy) and a grid table of its own
        Case{"deploy/sm_grid.cobyla", "", Precision::f32}, Case{"deploy/sm_grid.cobyla", "", Precision::q31},
        Case{"deploy/sm_grid.cobyla", "", Precision::q15}, Case{"paper/sm_sat_equal_grid.cobyla", "table", Precision::q15}),
    case_name);

/// A tiny hand-made set to test the integer arithmetic against hand-computed values.
ehs::TskCompensator<double> tiny(ehs::RuleBase rules, ehs::TNorm tnorm) {
  const std::vector<double> c{-1.0, 0.0, 1.0};
  const std::vector<double> out = rules == ehs::RuleBase::paired ? std::vector<double>{-2.0, 0.5, 2.0}
                                                                 : std::vector<double>{-2, -1, 0, -1, 0.5, 1, 0, 1, 2};
  return ehs::TskCompensator<double>(rules, tnorm, c, c, out);
}

TEST(PrecisionArithmetic, Q15ScalingsAndHandComputedValues) {
  const ehs::Q15Tsk q(tiny(ehs::RuleBase::paired, ehs::TNorm::product));
  // max |c| = 1 -> the largest f with 2^f <= 32767 is 14; max |D| = 2 -> 13.
  EXPECT_EQ(q.frac_e(), 14);
  EXPECT_EQ(q.frac_de(), 14);
  EXPECT_EQ(q.frac_d(), 13);
  EXPECT_EQ(q.centers_e(), (std::vector<std::int16_t>{-16384, 0, 16384}));
  EXPECT_EQ(q.outputs(), (std::vector<std::int16_t>{-16384, 4096, 16384}));
  // Rounding of the input: half up, saturating, NaN -> 0.
  EXPECT_EQ(ehs::Q15Tsk::to_q(0.5 / 16384, 14), 1);
  EXPECT_EQ(ehs::Q15Tsk::to_q(-0.5 / 16384, 14), 0);
  EXPECT_EQ(ehs::Q15Tsk::to_q(10.0, 14), 32767);
  EXPECT_EQ(ehs::Q15Tsk::to_q(-10.0, 14), -32768);
  EXPECT_EQ(ehs::Q15Tsk::to_q(std::nan(""), 14), 0);
  // e = 0.25: mu(set 1) = 0.75, mu(set 2) = 0.25; e' = 0.25 alike: rules 1 and 2 fire with
  // 0.5625 and 0.0625: d = (0.5625*0.5 + 0.0625*2)/0.625 = 0.65 -> round(0.65*8192) = 5325.
  EXPECT_EQ(q.eval(4096, 4096), 5325);
  // Shoulders: constant beyond the outer centres (and at the saturated input).
  EXPECT_EQ(q.eval(32767, 32767), 16384);
  EXPECT_EQ(q.eval(-32768, -32768), -16384);
  // No rule fires: e in set 0..1, e' in set 2 only -> 0.
  EXPECT_EQ(q.eval(-8192, 32767), 0);
  // A rounding that matters: 1/3 of the way: mu_hi = round(16384*2^15/... )
  const ehs::Q15Tsk m(tiny(ehs::RuleBase::grid, ehs::TNorm::min));
  // e = e' = 0.5: mu = 0.5, 0.5 each; min weights 0.5 x 4; D = 0.5, 1, 1, 2 -> 1.125 * 8192 = 9216.
  EXPECT_EQ(m.eval(8192, 8192), 9216);
}

TEST(PrecisionArithmetic, Q31AndFloatOnTheTinySet) {
  const ehs::Q31Tsk q(tiny(ehs::RuleBase::paired, ehs::TNorm::product));
  EXPECT_EQ(q.frac_e(), 30);
  EXPECT_EQ(q.frac_d(), 29);
  EXPECT_EQ(q.eval(1 << 28, 1 << 28), static_cast<std::int32_t>(std::lround(0.65 * (1 << 29))));
  const ehs::FloatTsk fl(tiny(ehs::RuleBase::paired, ehs::TNorm::product));
  EXPECT_EQ(fl(0.25, 0.25), static_cast<double>(0.65f));
}

TEST(PrecisionArithmetic, CentresThatCollapseAreRefusedInOneLine) {
  const std::vector<double> c{-1.0, 0.0, 1e-6, 1.0}, out{1, 2, 3, 4};
  const ehs::TskCompensator<double> t(ehs::RuleBase::paired, ehs::TNorm::product, c, c, out);
  EXPECT_THROW(ehs::Q15Tsk{t}, std::invalid_argument);
  EXPECT_NO_THROW(ehs::Q31Tsk{t});
  ehs_test::TempDir tmp("ehs_precision");
  const fs::path work = tmp.subdir("work");
  nlohmann::json cfg = ehs_test::read_json(std::string(EHS_SOURCE_DIR) + "/configs/default.json");
  cfg["fuzzy"]["centers_e"] = {-1.0, -0.5, 0.0, 1e-6, 0.3, 0.6, 1.0};
  cfg["fuzzy"]["precision"] = "q15";
  ehs_test::spit(work / "c.json", cfg.dump());
  const ehs_test::Cli r = run_cli({"simulate", "c.json"}, work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("c.json: /fuzzy/precision: is \"q15\", but centres 2 and 3 of e"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  cfg["fuzzy"]["precision"] = "q16";
  ehs_test::spit(work / "d.json", cfg.dump());
  const ehs_test::Cli d = run_cli({"simulate", "d.json"}, work);
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find("/fuzzy/precision"), std::string::npos) << d.err;
  const ehs_test::Cli e = run_cli({"export", "c.json", "--format", "c", "--precision", "q15", "--out", "g"}, work);
  EXPECT_EQ(e.exit_code, 2) << e.err;
}

TEST(PrecisionConfig, DefaultIsDoubleAndUnwrittenReducedRoundTrips) {
  const ehs::Config c = ehs::load_config(std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/fl_equal.cobyla.json");
  ASSERT_TRUE(c.fuzzy);
  EXPECT_EQ(c.fuzzy->precision, Precision::f64);
  EXPECT_FALSE(ehs::to_json(*c.fuzzy).contains("precision"));  // tuned files and hashes unchanged
  ehs::FuzzySpec f = *c.fuzzy;
  f.precision = Precision::q31;
  const nlohmann::json j = ehs::to_json(f);
  EXPECT_EQ(j.at("precision"), "q31");
  ehs::JsonReader r(j, "x.json", "/fuzzy");
  EXPECT_EQ(ehs::parse_fuzzy(r, c.spec.controller.type).precision, Precision::q31);
  // double is exactly the double compensator.
  const ehs::Metrics a = ehs::run_config(c);
  f.precision = Precision::f64;
  EXPECT_EQ(ehs::simulate_metrics(c.spec, f.make_variant()).mse, a.mse);
}

TEST(PrecisionConfig, SimulateShowsTheVariantAndDoubleStaysBitIdentical) {
  ehs_test::TempDir tmp("ehs_precision");
  const fs::path work = tmp.subdir("work");
  const std::string result = std::string(EHS_SOURCE_DIR) + "/tests/data/results/deploy/sm.cobyla.json";
  const ehs::Config c = ehs::load_config(result);
  const double tuned = ehs_test::read_json(result).at("tuned").at("metrics").at("mse").get<double>();
  const ehs_test::Cli d = run_cli({"simulate", result, "--precision", "double"}, work);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(nlohmann::json::parse(d.out).at("mse").get<double>(), tuned);
  for (Precision p : {Precision::f32, Precision::q31, Precision::q15}) {
    const ehs_test::Cli s = run_cli({"simulate", result, "--precision", ehs::precision_name(p)}, work);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    ehs::FuzzySpec f = *c.fuzzy;
    f.precision = p;
    EXPECT_EQ(nlohmann::json::parse(s.out).at("mse").get<double>(), ehs::simulate_metrics(c.spec, f.make_variant()).mse);
  }
  // The evaluator (scenarios, sweeps, Dakota) routes a reduced precision to the scalar simulator.
  ehs::FuzzySpec f = *c.fuzzy;
  f.precision = Precision::q15;
  const ehs::Evaluator ev(ehs::Parameterization::none(), {c.spec, c.spec}, {}, 2);
  const std::vector<ehs::Metrics> ms = ev.evaluate_spec(&f);
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].mse, ehs::simulate_metrics(c.spec, f.make_variant()).mse);
  EXPECT_EQ(ms[1].mse, ms[0].mse);
  EXPECT_EQ(ev.evaluate_replicas(&f).scenarios[0].mse, ms[0].mse);
}

TEST(PrecisionConfig, TuningRefusesAReducedPrecisionInOneLine) {
  ehs_test::TempDir tmp("ehs_precision");
  const fs::path work = tmp.subdir("work");
  nlohmann::json cfg = ehs_test::read_json(std::string(EHS_SOURCE_DIR) + "/configs/default.json");
  cfg["fuzzy"]["precision"] = "float";
  ehs_test::spit(work / "c.json", cfg.dump());
  for (const char* method : {"cobyla", "ceres-lm"}) {
    const ehs_test::Cli r = run_cli({"--method", method, "c.json", "--out", "t.json", "--max-evals", "5"}, work);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("c.json: /fuzzy/precision: is \"float\" (expected \"double\" to tune"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const ehs_test::Cli x = run_cli({"export", "c.json", "--format", "fll", "--precision", "q15"}, work);
  EXPECT_EQ(x.exit_code, 2) << x.err;
  EXPECT_NE(x.err.find("--precision: applies to --format c only"), std::string::npos) << x.err;
}

}  // namespace
