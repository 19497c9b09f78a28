// Loads a tuned JSON (or a config) through the installed ehstune library, evaluates its fuzzy
// compensator d = f(e, e') at a few points and replays the closed loop (ehs::ehs); reads the
// tuned document's record of the run through ehs::tune (which brings NLopt and Ceres along).
//
// Output (stdout): one line per point "d(e, de) = value" (%.17g) and a last line with the
// closed loop's metrics as `ehstune simulate` prints them (the same JSON), so a script can
// compare it with the CLI. Checks that hold for any paired product set: at the rule centres
// (c_e[r], c_de[r]) only rule r fires, so d = D_r exactly; half way between two neighbouring
// centres of both inputs rules r and r+1 fire with 1/4 each, so d = (D_r + D_{r+1}) / 2; far
// beyond the outermost centres the shoulders keep the outer rule. For a tuned result the
// replayed MSE must equal the one it stores, bit for bit.
// Exit 0 when they hold, 1 otherwise, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <exception>

#include "ehs/config/config.hpp"
#include "ehs/sim/metrics.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/summary.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: controller TUNED_OR_CONFIG.json\n");
    return 2;
  }
  ehs::Config cfg;
  try {
    cfg = ehs::load_config(argv[1]);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "controller: error: %s\n", ex.what());
    return 2;
  }
  if (!cfg.fuzzy) {
    std::fprintf(stderr, "controller: error: %s: no fuzzy section\n", argv[1]);
    return 2;
  }
  const ehs::FuzzySpec& f = *cfg.fuzzy;
  const ehs::TskCompensator<double> d = f.make();  // what a controller calls once per sample
  const auto& ce = d.centers_e();
  const auto& cde = d.centers_de();
  const auto& out = d.outputs();
  int failed = 0;
  auto show = [&](double e, double de, const double* expected) {
    const double v = d(e, de);
    std::printf("d(%.17g, %.17g) = %.17g", e, de, v);
    if (expected) {
      const bool ok = v == *expected;
      std::printf("  expected %.17g %s", *expected, ok ? "ok" : "MISMATCH");
      failed += !ok;
    }
    std::printf("\n");
  };
  const bool paired_product = f.rules == ehs::RuleBase::paired && f.tnorm == ehs::TNorm::product;
  for (std::size_t r = 0; r < ce.size(); ++r) show(ce[r], cde[r], paired_product ? &out[r] : nullptr);
  for (std::size_t r = 0; r + 1 < ce.size(); ++r) {
    const double mid = 0.5 * (out[r] + out[r + 1]);
    show(0.5 * (ce[r] + ce[r + 1]), 0.5 * (cde[r] + cde[r + 1]), paired_product ? &mid : nullptr);
  }
  // Beyond the outermost centres the shoulders keep the outer rule: d = D_1 / D_N.
  show(1e3 * ce.front(), 1e3 * cde.front(), paired_product ? &out.front() : nullptr);
  show(1e3 * ce.back(), 1e3 * cde.back(), paired_product ? &out.back() : nullptr);

  const ehs::Metrics m = ehs::run_config(cfg);
  const nlohmann::json doc = ehs::read_json_file(argv[1]);
  if (doc.contains("tool") && doc.contains("tuned") && cfg.scenarios_json.is_null()) {
    const nlohmann::json result = ehs::load_result(argv[1]);
    const double stored = result["tuned"]["metrics"]["mse"].get<double>();
    const bool ok = m.mse == stored;
    std::printf("tuned by %s in %ld evaluations: replayed MSE %.17g, stored %.17g %s\n",
                result.value("method", "?").c_str(), result.value("evaluations", 0L), m.mse, stored,
                ok ? "ok" : "MISMATCH");
    failed += !ok;
  }
  std::printf("%s\n", ehs::to_json(m).dump().c_str());
  return failed ? 1 : 0;
}
