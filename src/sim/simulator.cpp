#include "ehs/sim/simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ehs {

bool same_tables(const SimSpec& a, const SimSpec& b) {
  const auto &sa = a.plant.supply, &sb = b.plant.supply;
  return a.plant.Ps == b.plant.Ps && sa.profile == sb.profile && sa.amplitude == sb.amplitude &&
         sa.frequency_hz == sb.frequency_hz && sa.phase == sb.phase && sa.hold_s == sb.hold_s && sa.seed == sb.seed &&
         a.trajectory.amplitude == b.trajectory.amplitude && a.trajectory.omega == b.trajectory.omega &&
         a.trajectory.offset == b.trajectory.offset && a.sim.dt == b.sim.dt &&
         a.sim.controller_rate_hz == b.sim.controller_rate_hz && a.sim.horizon_s == b.sim.horizon_s;
}

std::shared_ptr<const SimTables> make_tables(const SimSpec& spec) {
  auto t = std::make_shared<SimTables>();
  const std::size_t K = spec.last_sample();
  const std::size_t steps = K * static_cast<std::size_t>(spec.steps_per_sample());
  const double dt = spec.sim.dt, tc = spec.controller_period();
  t->ps.resize(2 * steps + 1);
  t->ps[0] = supply_pressure(spec.plant, 0.0);
  for (std::size_t n = 0; n < steps; ++n) {
    // The exact time expressions of simulate(): bit-identical values.
    t->ps[2 * n + 1] = supply_pressure(spec.plant, static_cast<double>(n) * dt + 0.5 * dt);
    t->ps[2 * n + 2] = supply_pressure(spec.plant, static_cast<double>(n + 1) * dt);
  }
  t->xd.resize(K + 1);
  for (std::size_t k = 0; k <= K; ++k) t->xd[k] = spec.trajectory.at(static_cast<double>(k) * tc);
  return t;
}

Metrics simulate_metrics(const SimSpec& spec, const TskCompensator<double>* fuzzy) {
  return simulate<double>(spec, fuzzy);
}

namespace {

template <class Comp>
Metrics trace_of(const SimSpec& spec, const Comp* fuzzy, std::vector<TraceRow>& trace) {
  trace.clear();
  if (spec.last_sample() + 1 > kMaxTraceRows)
    throw std::length_error("simulate_trace: " + std::to_string(spec.last_sample() + 1) + " rows, over the limit of " +
                            std::to_string(kMaxTraceRows));
  trace.reserve(spec.last_sample() + 1);
  // A diverging run can reach inf/NaN (a huge dead-zone slope makes v infinite before x
  // leaves x_limit): the trace ends at the last row whose every value is finite.
  bool finite = true;
  return simulate<double>(spec, fuzzy, [&](const Sample<double>& s) {
    if (!finite) return;
    const TraceRow r{s.t, s.X[0], s.xd[0], s.e, s.de, s.u, s.v, s.ps, s.X[1], s.X[2], s.xd[1], s.xd[2], s.xd[3]};
    for (const double v : {r.t, r.x, r.x_d, r.e, r.de, r.u, r.v, r.Ps, r.dx, r.ddx, r.dx_d, r.ddx_d, r.dddx_d})
      finite = finite && std::isfinite(v);
    if (finite) trace.push_back(r);
  });
}

}  // namespace

Metrics simulate_trace(const SimSpec& spec, const TskCompensator<double>* fuzzy, std::vector<TraceRow>& trace) {
  return trace_of(spec, fuzzy, trace);
}

Metrics simulate_metrics(const SimSpec& spec, const CompensatorVariant& fuzzy) {
  return std::visit([&](const auto& c) { return simulate<double>(spec, &c); }, fuzzy);
}

Metrics simulate_trace(const SimSpec& spec, const CompensatorVariant& fuzzy, std::vector<TraceRow>& trace) {
  return std::visit([&](const auto& c) { return trace_of(spec, &c, trace); }, fuzzy);
}

}  // namespace ehs
