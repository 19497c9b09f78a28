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

using detail::LaneBlock;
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
  for (int j = 0; j < detail::kLaneMaxCentres; ++j) {
    F.ce[j][l] = F.cde[j][l] = inf;
    F.paired_out[j][l] = 0.0;
  }
  F.on[l] = 0.0;
  F.paired[l] = F.product[l] = 1.0;
  F.paired_l[l] = true;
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
  F.on[l] = 1.0;
  F.paired_l[l] = f->rules() == RuleBase::paired;
  F.paired[l] = F.paired_l[l] ? 1.0 : 0.0;
  F.product[l] = f->tnorm() == TNorm::product ? 1.0 : 0.0;
  F.nde[l] = static_cast<std::int64_t>(cde.size());
  F.out[l] = f->outputs().data();
  if (F.paired_l[l]) {
    for (std::size_t j = 0; j < ce.size(); ++j) F.paired_out[j][l] = f->outputs()[j];
    F.paired_out_last[l] = f->outputs()[ce.size() - 1];
  }
  F.any = true;
  F.all_paired = F.all_paired && F.paired_l[l];
}

/// Puts lane l at rest: X = 0, v = 0, parked. With these values the lane's plant stages compute
/// exact zeros (no inf, NaN or subnormal slows them down); its controller results are masked.
void park(LaneBlock& B, int l) {
  B.x0[l] = B.x1[l] = B.x2[l] = 0.0;
  B.v[l] = B.s[l] = 0.0;
  B.xd0[l] = B.xd1[l] = B.xd2[l] = B.xd3[l] = 0.0;
  B.d[l] = 0.0;
  B.active[l] = 0.0;
}

/// Lane l's constants from spec `sp` (lanes past n get lane 0's, parked).
void load_lane(LaneBlock& B, int l, const SimSpec& sp) {
  const PlantParams& p = sp.plant;
  const PlantCoefficients pc = coefficients(p);
  B.Mt[l] = p.Mt;
  B.Bt[l] = p.Bt;
  B.Ks[l] = p.Ks;
  B.inv_Ap[l] = pc.inv_Ap;
  B.na0[l] = -pc.a0;  // plant_rhs: -c.a0 * X[0] is (-a0)*x
  B.a1[l] = pc.a1;
  B.a2[l] = pc.a2;
  B.bg[l] = pc.b_gain;
  const ControllerParams& cp = sp.controller;
  B.is_sm[l] = cp.type == ControllerType::sm ? 1.0 : 0.0;
  B.sw_sign[l] = cp.switching == Switching::sign ? 1.0 : 0.0;
  const auto k = cp.fl_gains();
  B.k0[l] = k[0];
  B.k1[l] = k[1];
  B.k2[l] = k[2];
  B.lam2[l] = 2.0 * cp.lambda;
  B.lamsq[l] = cp.lambda * cp.lambda;
  B.K[l] = cp.K;
  B.phi[l] = cp.phi;
  const NominalModel& m = sp.model;
  B.m_a0[l] = m.coef.a0;
  B.m_a1[l] = m.coef.a1;
  B.m_a2[l] = m.coef.a2;
  B.m_Mt[l] = m.params.Mt;
  B.m_Bt[l] = m.params.Bt;
  B.m_Ks[l] = m.params.Ks;
  B.m_inv_Ap[l] = m.coef.inv_Ap;
  B.m_Ps[l] = m.params.Ps;
  B.m_floor[l] = 1e-9 * m.params.Ps;
  B.m_bg[l] = m.coef.b_gain;
  B.u_max[l] = p.u_max;
  B.neg_u_max[l] = -p.u_max;
  B.dz_l[l] = p.dead_zone.delta_l;
  B.dz_r[l] = p.dead_zone.delta_r;
  B.dz_ml[l] = p.dead_zone.m_l;
  B.dz_mr[l] = p.dead_zone.m_r;
  B.x_limit[l] = sp.sim.x_limit;
  B.u_limit[l] = sp.sim.u_limit;
  B.se2[l] = B.sx[l] = B.sx2[l] = B.sae[l] = B.su2[l] = B.chat[l] = B.prev_usat[l] = B.max_e[l] = B.max_u[l] = 0.0;
  B.diverged[l] = 0;
  park(B, l);
}

/// Lane l's metrics so far; the window's sample count and times are common to all running lanes.
Metrics finish_lane(const LaneBlock& B, int l, double tc, std::size_t n, double t_first, double t_last) {
  MetricsAccumulator::Sums s;
  s.n = n;
  s.t_first = t_first;
  s.t_last = t_last;
  s.prev_usat = B.prev_usat[l];
  s.se2 = B.se2[l];
  s.sx = B.sx[l];
  s.sx2 = B.sx2[l];
  s.sae = B.sae[l];
  s.su2 = B.su2[l];
  s.chat = B.chat[l];
  s.max_e = B.max_e[l];
  s.max_u = B.max_u[l];
  return MetricsAccumulator(tc, s).finish();
}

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

void simulate_lanes(const SimSpec* const* specs, const TskCompensator<double>* const* fuzzy, Metrics* out, int n) {
  if (n <= 0) return;
  if (n > kMaxLanes) throw std::invalid_argument("simulate_lanes: more lanes than kMaxLanes");
  const SimSpec& s0 = *specs[0];
  for (int l = 1; l < n; ++l)
    if (!lane_compatible(s0, *specs[l])) throw std::invalid_argument("simulate_lanes: lanes differ in timing");
  bool standard = true;  // the vector plant is the study's plant: friction or valve dynamics run scalar
  for (int l = 0; l < n; ++l) standard = standard && standard_plant(specs[l]->plant);
  if (n == 1 || !standard) {  // one lane costs as much as eight (they run in lockstep): the scalar loop is faster
    for (int l = 0; l < n; ++l) out[l] = simulate_metrics(*specs[l], fuzzy[l]);
    return;
  }
  const LaneOps& ops = detail::lane_ops(chosen_ops().load(std::memory_order_relaxed));
  const double tc = s0.controller_period(), dt = s0.sim.dt;
  const int m = s0.steps_per_sample();
  const std::size_t K = s0.last_sample();

  // All kMaxLanes lanes run; lanes n.. are parked copies of lane 0.
  LaneBlock B;
  LaneFuzzy F;
  bool scalar_tsk[kMaxLanes];  // compensators the scalar code evaluates (outside F)
  const SimTables* tab[kMaxLanes];
  double ps0[kMaxLanes], psh[kMaxLanes], ps1[kMaxLanes];
  for (int l = 0; l < kMaxLanes; ++l) {
    const int src = l < n ? l : 0;
    const SimSpec& sp = *specs[src];
    load_lane(B, l, sp);
    if (l < n) B.active[l] = 1.0;
    const TskCompensator<double>* f = l < n ? fuzzy[l] : nullptr;
    const bool vec = f && ops.control && vector_tsk_ok(*f);
    load_fuzzy(F, l, vec ? f : nullptr);
    scalar_tsk[l] = f && !vec;
    tab[l] = sp.tables.get();
    if (tab[l] && (tab[l]->xd.size() != K + 1 || tab[l]->ps.size() != 2 * K * static_cast<std::size_t>(m) + 1))
      tab[l] = nullptr;  // made for another horizon or step
    ps0[l] = psh[l] = ps1[l] = tab[l] ? tab[l]->ps[0] : supply_pressure(sp.plant, 0.0);
  }
  // Lanes that all read one table share each read.
  const SimTables* shared = tab[0];
  bool any_scalar_tsk = scalar_tsk[0];
  for (int l = 1; l < n; ++l) {
    if (tab[l] != shared) shared = nullptr;
    any_scalar_tsk = any_scalar_tsk || scalar_tsk[l];
  }
  double shared_ps0 = ps0[0];
  // The scalar controller's metrics (the vector controller keeps its sums in B).
  MetricsAccumulator acc[kMaxLanes] = {MetricsAccumulator(tc), MetricsAccumulator(tc), MetricsAccumulator(tc),
                                       MetricsAccumulator(tc), MetricsAccumulator(tc), MetricsAccumulator(tc),
                                       MetricsAccumulator(tc), MetricsAccumulator(tc)};

  int remaining = n;
  std::size_t window_n = 0;  // samples added to every running lane's metrics so far (vector controller)
  double t_first = 0, t_last = 0;
  std::size_t step = 0;
  for (std::size_t k = 0; k <= K; ++k) {
    const double t = static_cast<double>(k) * tc;
    const bool in_window = t >= s0.sim.t_start - 1e-12;
    // The desired trajectory of each lane.
    if (shared) {  // one row for every lane (parked ones included: any finite value will do)
      const std::array<double, 4>& xd = shared->xd[k];
      for (int l = 0; l < kMaxLanes; ++l) {
        B.xd0[l] = xd[0];
        B.xd1[l] = xd[1];
        B.xd2[l] = xd[2];
        B.xd3[l] = xd[3];
      }
    } else {
      for (int l = 0; l < n; ++l) {
        if (B.active[l] == 0.0) continue;
        const std::array<double, 4> xd = tab[l] ? tab[l]->xd[k] : specs[l]->trajectory.at(t);
        B.xd0[l] = xd[0];
        B.xd1[l] = xd[1];
        B.xd2[l] = xd[2];
        B.xd3[l] = xd[3];
      }
    }
    if (ops.control) {
      // Vector controller; compensators outside F first, with the scalar TskCompensator.
      if (any_scalar_tsk)
        for (int l = 0; l < n; ++l)
          if (scalar_tsk[l] && B.active[l] != 0.0) B.d[l] = (*fuzzy[l])(B.x0[l] - B.xd0[l], B.x1[l] - B.xd1[l]);
      if (ops.control(B, F, in_window, window_n == 0)) {
        for (int l = 0; l < n; ++l) {
          if (B.diverged[l] == 0) continue;
          out[l] = finish_lane(B, l, tc, window_n, t_first, t_last);
          out[l].diverged = true;
          out[l].diverged_at_s = t;
          park(B, l);
          --remaining;
        }
      }
      if (in_window) {
        if (window_n == 0) t_first = t;
        t_last = t;
        ++window_n;
      }
    } else {
      // Scalar controller: simulate<double>()'s sample, lane by lane, with its own functions.
      for (int l = 0; l < n; ++l) {
        if (B.active[l] == 0.0) continue;
        const SimSpec& sp = *specs[l];
        const PlantState<double> X{B.x0[l], B.x1[l], B.x2[l]};
        const std::array<double, 4> xd{B.xd0[l], B.xd1[l], B.xd2[l], B.xd3[l]};
        const double e = X[0] - xd[0];
        const double de = X[1] - xd[1];
        const double d = fuzzy[l] ? (*fuzzy[l])(e, de) : 0.0;
        const double u = control_law(sp.controller, sp.model, X, xd, d);
        const double usat = saturate(u, sp.plant.u_max);
        const double v = dead_zone(usat, sp.plant.dead_zone);
        if (!(std::fabs(X[0]) <= sp.sim.x_limit) || !(std::fabs(u) <= sp.sim.u_limit) || !std::isfinite(X[1]) ||
            !std::isfinite(X[2])) {
          out[l] = acc[l].finish();
          out[l].diverged = true;
          out[l].diverged_at_s = t;
          park(B, l);
          --remaining;
          continue;
        }
        B.v[l] = v;
        B.s[l] = sgn(v);
        if (in_window) acc[l].add(t, X[0], e, u, usat);
      }
    }
    if (remaining == 0) return;
    if (k == K) break;
    if (shared) {
      const double* ps = shared->ps.data();
      for (int j = 0; j < m; ++j, ++step) {
        const double h = ps[2 * step + 1], e = ps[2 * step + 2];
        ops.step_uniform(B, shared_ps0, h, e, dt);
        shared_ps0 = e;
      }
      continue;
    }
    for (int j = 0; j < m; ++j, ++step) {
      for (int l = 0; l < n; ++l) {
        if (B.active[l] == 0.0) continue;  // a parked lane keeps its last (finite) pressures
        ps0[l] = ps1[l];
        if (tab[l]) {
          psh[l] = tab[l]->ps[2 * step + 1];
          ps1[l] = tab[l]->ps[2 * step + 2];
        } else {
          psh[l] = supply_pressure(specs[l]->plant, static_cast<double>(step) * dt + 0.5 * dt);
          ps1[l] = supply_pressure(specs[l]->plant, static_cast<double>(step + 1) * dt);
        }
      }
      ops.step(B, ps0, psh, ps1, dt);
    }
  }
  for (int l = 0; l < n; ++l) {
    if (B.active[l] == 0.0) continue;
    out[l] = ops.control ? finish_lane(B, l, tc, window_n, t_first, t_last) : acc[l].finish();
  }
}

}  // namespace ehs
