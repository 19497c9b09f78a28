#include "ehs/sim/lanes.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lane_kernel.hpp"

namespace ehs {

static_assert(detail::kLaneWidth == kMaxLanes);

bool lane_compatible(const SimSpec& a, const SimSpec& b) {
  return a.sim.dt == b.sim.dt && a.steps_per_sample() == b.steps_per_sample() && a.last_sample() == b.last_sample() &&
         a.controller_period() == b.controller_period() && a.sim.t_start == b.sim.t_start;
}

namespace {

using detail::LaneFuzzy;
using detail::LaneOps;

// --- instruction set selection ---

int best_ops() {
  int best = 0;
  for (int i = 0; i < detail::lane_ops_count(); ++i)
    if (detail::lane_ops_available(i)) best = i;
  return best;
}

std::atomic<int>& chosen_ops() {
  static std::atomic<int> i{best_ops()};
  return i;
}

// --- the compensator in the vector path ---

/// Compensators the vector path can evaluate: at most kLaneMaxCentres centres per input,
/// strictly increasing (so no NaN; then upper_bound is the count of centres <= x, and a centre
/// equal to x is the only one) and enough outputs.
bool vector_tsk_ok(const TskCompensator<double>& f) {
  auto sorted = [](const std::vector<double>& c) {
    if (c.empty() || c.size() > static_cast<std::size_t>(detail::kLaneMaxCentres)) return false;
    for (std::size_t j = 0; j < c.size(); ++j)
      if (std::isnan(c[j]) || (j > 0 && !(c[j - 1] < c[j]))) return false;
    return true;
  };
  const std::size_t ne = f.centers_e().size(), nde = f.centers_de().size();
  const std::size_t need = f.rules() == RuleBase::paired ? ne : ne * nde;
  return sorted(f.centers_e()) && sorted(f.centers_de()) && f.outputs().size() >= need;
}

/// Fills lane l of the vector compensators (f = null: the lane has none there).
void load_fuzzy(LaneFuzzy& F, int l, const TskCompensator<double>* f) {
  static const double kNoOutput = 0.0;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= detail::kLaneMaxCentres; ++j) {
    F.ce[j][l] = F.cde[j][l] = inf;
    F.paired_out[j][l] = 0.0;
  }
  F.on[l] = 0;
  F.paired[l] = F.product[l] = -1;
  F.nde[l] = 1;
  F.ce_last[l] = F.cde_last[l] = inf;
  F.ce_n1[l] = F.cde_n1[l] = 0;
  F.out[l] = &kNoOutput;
  F.paired_out_last[l] = 0.0;
  if (!f) return;
  const auto &ce = f->centers_e(), &cde = f->centers_de();
  for (std::size_t j = 0; j < ce.size(); ++j) F.ce[j][l] = ce[j];
  for (std::size_t j = 0; j < cde.size(); ++j) F.cde[j][l] = cde[j];
  F.rows = std::max({F.rows, static_cast<int>(ce.size()), static_cast<int>(cde.size())});
  F.ce_last[l] = ce.back();
  F.cde_last[l] = cde.back();
  F.ce_n1[l] = static_cast<std::int64_t>(ce.size()) - 1;
  F.cde_n1[l] = static_cast<std::int64_t>(cde.size()) - 1;
  F.on[l] = -1;
  const bool paired = f->rules() == RuleBase::paired;
  F.paired[l] = paired ? -1 : 0;
  F.product[l] = f->tnorm() == TNorm::product ? -1 : 0;
  F.nde[l] = static_cast<std::int64_t>(cde.size());
  F.out[l] = f->outputs().data();
  if (paired) {
    for (std::size_t j = 0; j < ce.size(); ++j) F.paired_out[j][l] = f->outputs()[j];
    F.paired_out_last[l] = f->outputs()[ce.size() - 1];
  }
  F.any = true;
  F.all_paired = F.all_paired && paired;
  F.all_product = F.all_product && f->tnorm() == TNorm::product;
}

/// Runs the first n lanes of the caller's arrays as one batch (their plant terms agree).
void run_batch(const detail::LaneOps& ops, const SimSpec* const* specs, const TskCompensator<double>* const* fuzzy,
               Metrics* out, int n) {
  detail::LaneBatch b;
  b.n = n;
  for (int l = 0; l < kMaxLanes; ++l) {
    const SimSpec& sp = *specs[l < n ? l : 0];
    b.spec[l] = &sp;
    b.coef[l] = loop_coefficients(sp);
    b.tab[l] = fitting_tables(sp);
    const TskCompensator<double>* f = l < n ? fuzzy[l] : nullptr;
    const bool vec = f && vector_tsk_ok(*f);
    load_fuzzy(b.fuzzy, l, vec ? f : nullptr);
    b.scalar_tsk[l] = f && !vec ? f : nullptr;
    b.any_scalar_tsk = b.any_scalar_tsk || b.scalar_tsk[l];
  }
  // Lanes that all read one table share each read.
  b.shared = b.tab[0];
  for (int l = 1; l < n; ++l)
    if (b.tab[l] != b.shared) b.shared = nullptr;
  detail::resolve_timing(b);
  detail::LaneSums sums[kMaxLanes];
  ops.run(b, sums);
  const double tc = b.tc;
  for (int l = 0; l < n; ++l) {
    MetricsAccumulator::Sums one;
    one.n = sums[l].n;
    one.t_first = sums[l].t_first;
    one.t_last = sums[l].t_last;
    int i = 0;
    MetricsAccumulator::Sums::zip_fields([&](double& dst) { dst = sums[l].field[i++]; }, one);
    out[l] = MetricsAccumulator(tc, one).finish();
    out[l].diverged = sums[l].diverged;
    out[l].diverged_at_s = sums[l].diverged_at_s;
  }
}

/// BasicMetricSums' field count, as the kernels' LaneSums holds them.
constexpr int metric_sum_fields() {
  MetricsAccumulator::Sums s;
  int n = 0;
  MetricsAccumulator::Sums::zip_fields([&](double&) { ++n; }, s);
  return n;
}
static_assert(metric_sum_fields() == detail::kMetricSumFields, "LaneSums holds every field of BasicMetricSums");

}  // namespace

std::vector<std::string> lane_isas() {
  std::vector<std::string> r;
  for (int i = 0; i < detail::lane_ops_count(); ++i)
    if (detail::lane_ops_available(i)) r.emplace_back(detail::lane_ops(i).name);
  return r;
}

std::string lane_isa() { return detail::lane_ops(chosen_ops().load(std::memory_order_relaxed)).name; }

bool set_lane_isa(const std::string& name) {
  if (name.empty()) {
    chosen_ops().store(best_ops(), std::memory_order_relaxed);
    return true;
  }
  for (int i = 0; i < detail::lane_ops_count(); ++i)
    if (name == detail::lane_ops(i).name && detail::lane_ops_available(i)) {
      chosen_ops().store(i, std::memory_order_relaxed);
      return true;
    }
  return false;
}

namespace detail {
double lane_tsk(const TskCompensator<double>& f, double e, double de) { return f(e, de); }
double lane_supply_pressure(const SimSpec& s, double t) { return supply_pressure(s.plant, t); }
void lane_reference(const SimSpec& s, double t, double* row) {
  const std::array<double, 4> r = s.trajectory.at(t);
  for (int i = 0; i < 4; ++i) row[i] = r[i];
}

void resolve_timing(LaneBatch& b) {
  const SimSpec& s0 = *b.spec[0];
  b.tc = s0.controller_period();
  b.dt = s0.sim.dt;
  b.t_window = window_start(s0.sim);
  b.m = s0.steps_per_sample();
  b.K = s0.last_sample();
  const auto rows = [](const SimTables* t) { return t ? t->xd.data()->data() : nullptr; };
  const auto ps = [](const SimTables* t) { return t ? t->ps.data() : nullptr; };
  b.xd_shared = rows(b.shared);
  b.ps_shared = ps(b.shared);
  for (int l = 0; l < kLaneWidth; ++l) {
    b.tab_xd[l] = rows(b.tab[l]);
    b.tab_ps[l] = ps(b.tab[l]);
  }
}
}  // namespace detail

void simulate_lanes(const SimSpec* const* specs, const TskCompensator<double>* const* fuzzy, Metrics* out, int n) {
  if (n <= 0) return;
  if (n > kMaxLanes) throw std::invalid_argument("simulate_lanes: more lanes than kMaxLanes");
  const SimSpec& s0 = *specs[0];
  for (int l = 1; l < n; ++l)
    if (!lane_compatible(s0, *specs[l])) throw std::invalid_argument("simulate_lanes: lanes differ in timing");
  if (n == 1) {  // one lane costs as much as eight (they run in lockstep): the scalar loop is faster
    out[0] = simulate_metrics(s0, fuzzy[0]);
    return;
  }
  const LaneOps& ops = detail::lane_ops(chosen_ops().load(std::memory_order_relaxed));
  // The plant terms select code: lanes with the same terms run together (the study's plant
  // in the common case is one batch).
  auto terms = [](const SimSpec& s) {
    return 2 * static_cast<int>(coefficients(s.plant).friction) + static_cast<int>(s.plant.valve_time_constant_s > 0.0);
  };
  const int t0 = terms(s0);
  bool uniform = true;
  for (int l = 1; l < n; ++l) uniform = uniform && terms(*specs[l]) == t0;
  if (uniform) {
    run_batch(ops, specs, fuzzy, out, n);
    return;
  }
  for (int group = 0; group < 4; ++group) {
    const SimSpec* gs[kMaxLanes];
    const TskCompensator<double>* gf[kMaxLanes];
    int idx[kMaxLanes], g = 0;
    for (int l = 0; l < n; ++l)
      if (terms(*specs[l]) == group) gs[g] = specs[l], gf[g] = fuzzy[l], idx[g++] = l;
    if (g == 0) continue;
    Metrics r[kMaxLanes];
    if (g == 1)
      r[0] = simulate_metrics(*gs[0], gf[0]);
    else
      run_batch(ops, gs, gf, r, g);
    for (int i = 0; i < g; ++i) out[idx[i]] = r[i];
  }
}

}  // namespace ehs
