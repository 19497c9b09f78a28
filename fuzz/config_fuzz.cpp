// libFuzzer target for the config loader (build: scripts/fuzz.sh).
//
// The bytes are parsed as JSON without exceptions, then validated by ehs::parse_config. A
// ConfigError is the expected outcome of a bad input; any other exception, a crash, a sanitizer
// report, or a ConfigError message that is not one line is a finding. Inputs that load are
// round-tripped through to_json and run for a few controller periods, so that the numeric core
// sees every value the loader lets through.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "ehs/config/config.hpp"
#include "ehs/sim/simulator.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "config_fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

void check_message(const ehs::ConfigError& e) {
  const std::string w = e.what();
  if (w.find('\n') != std::string::npos || w.find('\r') != std::string::npos) finding("multi-line message", w);
  // "fuzz.json: /path: ..." or, where a line is known, "fuzz.json:LINE: /path: ...".
  std::size_t at = std::string("fuzz.json").size();
  if (w.rfind("fuzz.json", 0) == 0 && at < w.size() && w[at] == ':') {
    std::size_t d = at + 1;
    while (d < w.size() && w[d] >= '0' && w[d] <= '9') ++d;
    if (d > at + 1 && d < w.size() && w[d] == ':') at = d;
  }
  if (w.rfind("fuzz.json", 0) != 0 || w.compare(at, 2, ": ") != 0) finding("message does not start with the file name", w);
}

void exercise(const ehs::Config& c) {
  // The resolved config reloads to itself.
  const nlohmann::json j = ehs::to_json(c);
  const ehs::Config c2 = ehs::parse_config(j, "fuzz.json");
  if (ehs::to_json(c2) != j) finding("to_json round trip differs", j.dump());
  std::optional<ehs::TskCompensator<double>> f;
  if (c.fuzzy) f = c.fuzzy->make();
  // A short run: at most 20 controller periods of at most 200 plant steps each.
  ehs::SimSpec spec = c.spec;
  if (spec.steps_per_sample() > 200) return;
  spec.sim.horizon_s = std::fmin(spec.sim.horizon_s, 20.0 * spec.controller_period());
  spec.sim.t_start = 0.0;
  const ehs::Metrics m = ehs::simulate<double>(spec, f ? &*f : nullptr);
  for (double v : {m.mse, m.rmse, m.std_x, m.max_abs_e, m.iae, m.effort, m.chattering, m.max_abs_u})
    if (!std::isfinite(v)) finding("non-finite metric", j.dump());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // 1. The strict text parser (what `ehstune` uses on a file): depth limit, duplicate keys,
  // NUL bytes, error paths. What it rejects never reaches the loader, as in the CLI.
  nlohmann::json j;
  try {
    j = ehs::parse_json_text(text, "fuzz.json");
  } catch (const ehs::ConfigError& e) {
    check_message(e);
    // 2. What nlohmann alone would accept but the strict parser refused (a duplicate key, deep
    // nesting): the loader must still cope with it, within the depth nlohmann copies safely.
    j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || text.find_first_of("[{") == std::string::npos) return 0;
    std::size_t depth = 0, max_depth = 0;
    for (const char ch : text) {
      if (ch == '[' || ch == '{') max_depth = std::max(max_depth, ++depth);
      else if ((ch == ']' || ch == '}') && depth > 0) --depth;
    }
    if (max_depth > 256) return 0;
  }
  try {
    exercise(ehs::parse_config(j, "fuzz.json"));
  } catch (const ehs::ConfigError& e) {
    check_message(e);
  }
  return 0;
}
