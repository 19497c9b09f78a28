#pragma once
/// \file
/// Convenience: run a loaded config (with its compensator, if any). It lives with the config,
/// which is built on the simulator (sim/ knows nothing of configs).

#include <vector>

#include "ehs/config/config.hpp"

namespace ehs {

/// The compensator runs in the fuzzy section's `precision` (double: exactly as before).
inline Metrics run_config(const Config& c) {
  if (c.fuzzy) {
    if (c.fuzzy->precision != Precision::f64) return simulate_metrics(c.spec, c.fuzzy->make_variant());
    const auto f = c.fuzzy->make();
    return simulate_metrics(c.spec, &f);
  }
  return simulate_metrics(c.spec, nullptr);
}

inline Metrics run_config(const Config& c, std::vector<TraceRow>& trace) {
  if (c.fuzzy) {
    if (c.fuzzy->precision != Precision::f64) return simulate_trace(c.spec, c.fuzzy->make_variant(), trace);
    const auto f = c.fuzzy->make();
    return simulate_trace(c.spec, &f, trace);
  }
  return simulate_trace(c.spec, nullptr, trace);
}

}  // namespace ehs
