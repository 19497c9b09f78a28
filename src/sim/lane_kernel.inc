// The lane kernel of one instruction set, included by lane_kernel.cpp inside a namespace (and
// a target region) that defines `Isa`: the tag of the Lanes type, with the instruction set's
// correctly rounded vector square root and lane test (core/lane_vector.hpp). Everything the
// loop computes comes from the closed-loop body (sim/closed_loop.hpp, plant.hpp,
// controller.hpp, tsk.hpp, metrics.hpp), forced inline and so compiled here for this target;
// this file only drives it over the samples and steps like simulate<double>() and parks the
// lanes that diverge. The compensator's lane activation (a scan of all centres instead of the
// scalar binary search) is the one algorithm of its own here.

using L = Lanes<kLaneWidth, Isa>;
using M = LaneInt<kLaneWidth, Isa>;

[[gnu::always_inline]] inline L ld(const double* p) {
  L v;
  __builtin_memcpy(&v.v, p, sizeof v.v);
  return v;
}
[[gnu::always_inline]] inline M ldi(const std::int64_t* p) {
  M v;
  __builtin_memcpy(&v.v, p, sizeof v.v);
  return v;
}

/// activate<double>() (fuzzy/tsk.hpp) for every lane: for sorted centres std::upper_bound is
/// the number hi of centres <= x, and c[hi - 1], c[hi] are the last centre <= x and the first
/// one > x: one pass over the rows counts and picks them with selects. lanes.cpp checks that
/// every lane's centres are sorted and NaN-free, so this is the same index. Ascending rows (j)
/// give hi, lo_c and out_lo, descending ones (r) hi_c and out_hi: every pick is the exact centre
/// (output) value, never a computed one.
struct Scan {
  M hi{};                ///< centres <= x (a true mask is -1, so it is subtracted)
  L lo_c{0.0}, hi_c{0.0};  ///< c[hi - 1], c[hi]
  L out_lo{0.0}, out_hi{0.0};  ///< paired rules: the outputs of rows hi - 1 and hi
};

template <bool Outputs>
[[gnu::always_inline]] inline void scan(const LaneFuzzy& f, const double (*c)[kLaneWidth], const double* c_last, L x,
                                        Scan& s) {
  const int rows = f.rows;
  s.hi_c = ld(c_last);
  s.out_lo = ld(f.paired_out[0]);
  for (int j = 0; j < rows; ++j) {
    const int r = rows - 1 - j;
    const L cj = ld(c[j]), cr = ld(c[r]);
    const M below = cj <= x;
    s.hi = s.hi - below;
    s.lo_c = select(below, cj, s.lo_c);
    const M r_below = cr <= x;
    s.hi_c = select(r_below, s.hi_c, cr);
    if constexpr (Outputs) {
      s.out_lo = select(below, ld(f.paired_out[j]), s.out_lo);
      s.out_hi = select(r_below, s.out_hi, ld(f.paired_out[r]));
    }
  }
}

struct LaneSets {
  ActiveSets<L> a;
  M right;  ///< at the right shoulder
};

[[gnu::always_inline]] inline LaneSets lane_sets(const Scan& s, const double* c0, const double* c_last,
                                                 const std::int64_t* n1, L x) {
  LaneSets r;
  const M left = lnot(x > ld(c0));               // left shoulder, a single set, or NaN
  r.right = lnot(left) & (x >= ld(c_last));      // right shoulder
  const L width = s.hi_c - s.lo_c;
  const L mu_hi = (x - s.lo_c) / width;
  const L mu_lo = (s.hi_c - x) / width;
  const M inner = lnot(left) & lnot(r.right);
  r.a.lo = select(left, M(0), select(r.right, ldi(n1), M(s.hi - M(1))));
  r.a.two = inner & (mu_hi > 0.0);
  r.a.mu_lo = select(inner, mu_lo, L(1.0));
  r.a.mu_hi = select(inner, mu_hi, L(0.0));
  return r;
}

/// TskCompensator<double>::operator()(e, de) of the lanes with f.on (any value elsewhere).
[[gnu::always_inline]] inline L lane_fuzzy(const LaneFuzzy& f, L e, L de) {
  Scan se, sd;
  if (f.all_paired)
    scan<true>(f, f.ce, f.ce_last, e, se);
  else
    scan<false>(f, f.ce, f.ce_last, e, se);
  scan<false>(f, f.cde, f.cde_last, de, sd);
  const LaneSets ae = lane_sets(se, f.ce[0], f.ce_last, f.ce_n1, e);
  const LaneSets ad = lane_sets(sd, f.cde[0], f.cde_last, f.cde_n1, de);
  const M on = ldi(f.on), paired = ldi(f.paired), product = ldi(f.product);
  if (f.all_paired) {  // D depends on i only: out[lo_e + i], from the scan
    // out_lo is out[hi - 1] inside and out[0] left of c_1; at the right shoulder out[N - 1].
    const L D0 = select(ae.right, ld(f.paired_out_last), se.out_lo);
    const L D1 = se.out_hi;  // used only where two sets are active: out[hi]
    return tsk_combine(ae.a, ad.a, paired, product, [&](int i, int, const M&) { return i == 0 ? D0 : D1; });
  }
  const M nde = ldi(f.nde);
  return tsk_combine(ae.a, ad.a, paired, product, [&](int i, int j, const M& fire) {
    const M ie = ae.a.lo + M(i);
    const M idx = select(fire & on, select(paired, ie, M(ie * nde + ad.a.lo + M(j))), M(0));
    L r;
    for (int l = 0; l < kLaneWidth; ++l) r.set(l, f.out[l][idx[l]]);
    return r;
  });
}

/// Lane l of the sums, finished.
inline Metrics finish_lane(const BasicMetricSums<L>& s, int l, double tc) {
  MetricsAccumulator::Sums one;
  one.n = s.n;
  one.t_first = s.t_first;
  one.t_last = s.t_last;
  BasicMetricSums<L>::zip_fields([l](double& dst, const L& src) { dst = src[l]; }, one, s);
  return MetricsAccumulator(tc, one).finish();
}

/// The batch's coefficients as Lanes.
inline LoopCoefficients<L> lane_coefficients(const LaneBatch& b) {
  LoopCoefficients<L> c;
  c.plant.friction = b.friction;
  c.valve = b.valve;
  for (int l = 0; l < kLaneWidth; ++l)
    LoopCoefficients<L>::zip_fields(
        [l](auto& dst, const auto& src) {
          if constexpr (std::is_same_v<std::decay_t<decltype(src)>, bool>)
            dst.set(l, src ? -1 : 0);
          else
            dst.set(l, src);
        },
        c, b.coef[l]);
  return c;
}

void run(const LaneBatch& b, Metrics* out) {
  const SimSpec& s0 = *b.spec[0];
  const int n = b.n;
  const double tc = s0.controller_period(), dt = s0.sim.dt;
  const int m = s0.steps_per_sample();
  const std::size_t K = s0.last_sample();

  const LoopCoefficients<L> c = lane_coefficients(b);

  PlantState<L> X{L(0.0), L(0.0), L(0.0)};
  L spool(0.0), u_sat(0.0), v(0.0), sv(0.0), d(0.0);
  std::array<L, 4> xd{L(0.0), L(0.0), L(0.0), L(0.0)};
  M active(0);
  for (int l = 0; l < n; ++l) active.set(l, -1);
  BasicMetricSums<L> sums;
  // Stage pressures per lane (a parked lane keeps its last, finite ones), or one for all.
  L ps0(0.0), psh(0.0), ps1(0.0);
  for (int l = 0; l < kLaneWidth; ++l) {
    const double p = b.tab[l] ? b.tab[l]->ps[0] : lane_supply_pressure(*b.spec[l], 0.0);
    ps0.set(l, p), psh.set(l, p), ps1.set(l, p);
  }
  double shared_ps0 = ps0[0];

  int remaining = n;
  std::size_t step = 0;
  for (std::size_t k = 0; k <= K; ++k) {
    const double t = static_cast<double>(k) * tc;
    if (b.shared) {  // one row for every lane (parked ones included: any finite value will do)
      const std::array<double, 4>& row = b.shared->xd[k];
      for (int i = 0; i < 4; ++i) xd[i] = L(row[i]);
    } else {
      for (int l = 0; l < n; ++l) {
        if (active[l] == 0) continue;
        const std::array<double, 4> row = b.tab[l] ? b.tab[l]->xd[k] : lane_reference(*b.spec[l], t);
        for (int i = 0; i < 4; ++i) xd[i].set(l, row[i]);
      }
    }
    const L e = X[0] - xd[0], de = X[1] - xd[1];
    if (b.any_scalar_tsk)
      for (int l = 0; l < n; ++l)
        if (b.scalar_tsk[l] && active[l] != 0) d.set(l, lane_tsk(*b.scalar_tsk[l], e[l], de[l]));
    if (b.fuzzy.any) d = select(ldi(b.fuzzy.on), lane_fuzzy(b.fuzzy, e, de), d);
    const ControlOutput<L> o = controller_sample(c, X, xd, d);
    const M keep = active & lnot(o.diverged);
    const M diverged = active & o.diverged;
    if (any_of(diverged)) {
      for (int l = 0; l < n; ++l) {
        if (diverged[l] == 0) continue;
        out[l] = finish_lane(sums, l, tc);
        out[l].diverged = true;
        out[l].diverged_at_s = t;
        --remaining;
      }
      active = keep;
      // Park: exact zeros from here on (no inf, NaN or subnormal slows the lane down).
      for (int i = 0; i < 3; ++i) X[i] = select(keep, X[i], L(0.0));
      for (int i = 0; i < 4; ++i) xd[i] = select(keep, xd[i], L(0.0));
      spool = select(keep, spool, L(0.0));
      d = select(keep, d, L(0.0));
    }
    v = select(keep, o.v, L(0.0));
    sv = select(keep, o.s, L(0.0));
    u_sat = select(keep, o.u_sat, L(0.0));
    if (in_window(s0.sim, t)) sums.add(keep, t, X[0], e, o.u, o.u_sat);
    if (remaining == 0) return;
    if (k == K) break;
    if (b.shared) {
      const double* ps = b.shared->ps.data();
      for (int j = 0; j < m; ++j, ++step) {
        const double h = ps[2 * step + 1], e1 = ps[2 * step + 2];
        plant_step(c, X, spool, u_sat, v, sv, dt, shared_ps0, h, e1);
        shared_ps0 = e1;
      }
      continue;
    }
    for (int j = 0; j < m; ++j, ++step) {
      for (int l = 0; l < n; ++l) {
        if (active[l] == 0) continue;
        ps0.set(l, ps1[l]);
        if (b.tab[l]) {
          psh.set(l, b.tab[l]->ps[2 * step + 1]);
          ps1.set(l, b.tab[l]->ps[2 * step + 2]);
        } else {
          psh.set(l, lane_supply_pressure(*b.spec[l], static_cast<double>(step) * dt + 0.5 * dt));
          ps1.set(l, lane_supply_pressure(*b.spec[l], static_cast<double>(step + 1) * dt));
        }
      }
      plant_step(c, X, spool, u_sat, v, sv, dt, ps0, psh, ps1);
    }
  }
  for (int l = 0; l < n; ++l)
    if (active[l] != 0) out[l] = finish_lane(sums, l, tc);
}

/// The lane floor (bench/tuning_bench.cpp): `steps` plant steps of every lane from rest with v
/// held, the supply read from b.shared; returns the sum of the final positions.
double plant_steps(const LaneBatch& b, std::size_t steps, double v_held) {
  const LoopCoefficients<L> c = lane_coefficients(b);
  PlantState<L> X{L(0.0), L(0.0), L(0.0)};
  L spool(0.0);
  const L v(v_held), s = sign_of(v);
  const double* ps = b.shared->ps.data();
  const double dt = b.spec[0]->sim.dt;
  for (std::size_t n = 0; n < steps; ++n) plant_step(c, X, spool, v, v, s, dt, ps[2 * n], ps[2 * n + 1], ps[2 * n + 2]);
  double sum = 0;
  for (int l = 0; l < kLaneWidth; ++l) sum += X[0][l];
  return sum;
}
