// The lane kernel of one instruction set, included by lane_kernel_<isa>.cpp inside a namespace
// that defines `Isa`: the tag of the Lanes type, with the instruction set's lanes per register
// and its correctly rounded vector square root and lane test (core/lane_vector.hpp). Everything the
// loop computes comes from the closed-loop body (sim/closed_loop.hpp, plant.hpp,
// controller.hpp, tsk.hpp, metrics.hpp), forced inline and so compiled here for this target;
// this file only drives it over the samples and steps like simulate<double>() and parks the
// lanes that diverge. The compensator's lane activation (a scan of all centres instead of the
// scalar binary search) is the one algorithm of its own here.

using L = Lanes<kLaneWidth, Isa>;  // all lanes (the plant steps: two or more registers interleave)
using M = LaneInt<kLaneWidth, Isa>;
using G = Lanes<Isa::kWidth, Isa>;  // one register of lanes (the controller sample, group by group:
using GM = LaneInt<Isa::kWidth, Isa>;  // its many live values then fit the register file)
constexpr int kGroups = kLaneWidth / Isa::kWidth;

/// The lanes of X at lane offset o from a row of doubles (integers).
template <class X = L>
[[gnu::always_inline]] inline X ld(const double* p, int o = 0) {
  X v;
  __builtin_memcpy(&v.r, p + o, sizeof v.r);
  return v;
}
template <class X = M>
[[gnu::always_inline]] inline X ldi(const std::int64_t* p, int o = 0) {
  X v;
  __builtin_memcpy(&v.r, p + o, sizeof v.r);
  return v;
}
/// Register g of all lanes, and back.
template <class A, class B>
[[gnu::always_inline]] inline A piece(const B& x, int g) {
  A a;
  a.r[0] = x.r[g];
  return a;
}
template <class A, class B>
[[gnu::always_inline]] inline void put(A& x, int g, const B& y) {
  x.r[g] = y.r[0];
}

/// activate<double>() (fuzzy/tsk.hpp) for every lane: for sorted centres std::upper_bound is
/// the number hi of centres <= x, and c[hi - 1], c[hi] are the last centre <= x and the first
/// one > x: one ascending pass over the rows counts them and, where row j is <= x, picks row j
/// and row j + 1 with selects (the last such row is hi - 1). lanes.cpp checks that every lane's
/// centres are sorted and NaN-free, so this is the same index; every pick is the exact centre
/// (output) value, never a computed one. (One comparison per row and input: the former second,
/// descending pass for c[hi] cost a comparison more.)
template <class X>
struct Scan {
  using XM = mask_t<X>;
  XM hi{};                   ///< centres <= x (a true mask is -1, so it is subtracted)
  X lo_c{0.0}, hi_c{0.0};    ///< c[hi - 1], c[hi]
  X out_lo{0.0}, out_hi{0.0};  ///< paired rules: the outputs of rows hi - 1 and hi
};

/// Row j of the scan for one input (c, o: rows j and j + 1 of the centres and outputs).
template <bool Outputs, class X>
[[gnu::always_inline]] inline void scan_row(Scan<X>& s, X x, X cj, X cn, const double* oj, const double* on, int o) {
  const auto below = cj <= x;
  s.hi = s.hi - below;
  s.lo_c = select(below, cj, s.lo_c);
  s.hi_c = select(below, cn, s.hi_c);
  if constexpr (Outputs) {
    s.out_lo = select(below, ld<X>(oj, o), s.out_lo);
    s.out_hi = select(below, ld<X>(on, o), s.out_hi);
  }
}

/// Both inputs in one pass over the rows (two independent chains side by side).
template <bool Outputs, class X>
[[gnu::always_inline]] inline void scan(const LaneFuzzy& f, int o, X e, X de, Scan<X>& se, Scan<X>& sd) {
  const int rows = f.rows;
  se.hi_c = ld<X>(f.ce[0], o);  // the first centre > x left of c_1 (the values there are not used)
  sd.hi_c = ld<X>(f.cde[0], o);
  se.out_lo = ld<X>(f.paired_out[0], o);
  for (int j = 0; j < rows; ++j) {
    scan_row<Outputs>(se, e, ld<X>(f.ce[j], o), ld<X>(f.ce[j + 1], o), f.paired_out[j], f.paired_out[j + 1], o);
    scan_row<false>(sd, de, ld<X>(f.cde[j], o), ld<X>(f.cde[j + 1], o), nullptr, nullptr, o);
  }
}

template <class X>
struct LaneSets {
  ActiveSets<X> a;
  mask_t<X> right;  ///< at the right shoulder
};

template <class X>
[[gnu::always_inline]] inline LaneSets<X> lane_sets(const Scan<X>& s, const double* c0, const double* c_last,
                                                    const std::int64_t* n1, int o, X x) {
  using XM = mask_t<X>;
  LaneSets<X> r;
  const XM left = lnot(x > ld<X>(c0, o));              // left shoulder, a single set, or NaN
  r.right = lnot(left) & (x >= ld<X>(c_last, o));      // right shoulder
  const X width = s.hi_c - s.lo_c;
  const X mu_hi = (x - s.lo_c) / width;
  const X mu_lo = (s.hi_c - x) / width;
  const XM inner = lnot(left) & lnot(r.right);
  r.a.lo = select(left, XM(0), select(r.right, ldi<XM>(n1, o), XM(s.hi - XM(1))));
  r.a.two = inner & (mu_hi > 0.0);
  r.a.mu_lo = select(inner, mu_lo, X(1.0));
  r.a.mu_hi = select(inner, mu_hi, X(0.0));
  return r;
}

/// TskCompensator<double>::operator()(e, de) of the lanes at offset o with f.on (any value
/// elsewhere).
template <class X>
[[gnu::always_inline]] inline X lane_fuzzy(const LaneFuzzy& f, int o, X e, X de) {
  using XM = mask_t<X>;
  Scan<X> se, sd;
  if (f.all_paired)
    scan<true>(f, o, e, de, se, sd);
  else
    scan<false>(f, o, e, de, se, sd);
  const LaneSets<X> ae = lane_sets(se, f.ce[0], f.ce_last, f.ce_n1, o, e);
  const LaneSets<X> ad = lane_sets(sd, f.cde[0], f.cde_last, f.cde_n1, o, de);
  const XM on = ldi<XM>(f.on, o), paired = ldi<XM>(f.paired, o);
  // A rule base or t-norm that every lane with on shares is passed as a constant mask, which
  // folds its selects away (the lanes without on are not used).
  const auto combine = [&](const XM& pr, auto&& D) EHS_LAMBDA {
    if (f.all_product) return tsk_combine(ae.a, ad.a, pr, XM(-1), D);
    return tsk_combine(ae.a, ad.a, pr, ldi<XM>(f.product, o), D);
  };
  if (f.all_paired) {  // D depends on i only: out[lo_e + i], from the scan
    // out_lo is out[hi - 1] inside and out[0] left of c_1; at the right shoulder out[N - 1].
    const X D0 = select(ae.right, ld<X>(f.paired_out_last, o), se.out_lo);
    const X D1 = se.out_hi;  // used only where two sets are active: out[hi]
    return combine(XM(-1), [&](int i, int, const XM&) EHS_LAMBDA { return i == 0 ? D0 : D1; });
  }
  const XM nde = ldi<XM>(f.nde, o);
  return combine(paired, [&](int i, int j, const XM& fire) EHS_LAMBDA {
    const XM ie = ae.a.lo + XM(i);
    const XM idx = select(fire & on, select(paired, ie, XM(ie * nde + ad.a.lo + XM(j))), XM(0));
    X r;
    for (int k = 0; k < X::width; ++k) r.set(k, f.out[o + k][idx[k]]);
    return r;
  });
}

/// The window's sample count and times (common to all running lanes).
struct Window {
  std::size_t n;
  double t_first, t_last;
};

/// Lane l of the sums (kept per register group), with the window's counters w.
inline void finish_lane(const BasicMetricSums<G> (&sums)[kGroups], int l, const Window& w, LaneSums& out) {
  const int k = l % Isa::kWidth;
  out.n = w.n;
  out.t_first = w.t_first;
  out.t_last = w.t_last;
  int i = 0;
  BasicMetricSums<G>::zip_fields([&](const G& src) EHS_LAMBDA { out.field[i++] = src[k]; }, sums[l / Isa::kWidth]);
  out.diverged = false;
  out.diverged_at_s = 0.0;
}

/// Which controller every lane of a batch runs, when they agree: the controller sample then
/// takes `sm` as a constant, so only that controller's bracket is computed. This matters for
/// more than the work saved: with both brackets formed, feedback linearization's square root
/// and division wait for the compensator too (the sliding-mode bracket contains d), while with
/// FL alone they run in parallel with the TSK. Per lane it is the same select, so the same value.
/// (AVX2, 8 FL + fuzzy lanes: 1.20 -> 1.06 ms per simulation, floor 0.62; docs/performance.md.)
enum class Uniform { mixed, fl, sm };
template <Uniform U>
using UniformTag = std::integral_constant<Uniform, U>;

inline Uniform uniform_controller(const LaneBatch& b) {
  bool all_sm = true, all_fl = true;
  for (int l = 0; l < b.n; ++l) {
    all_sm = all_sm && b.coef[l].control.sm;
    all_fl = all_fl && !b.coef[l].control.sm;
  }
  return all_fl ? Uniform::fl : all_sm ? Uniform::sm : Uniform::mixed;
}

/// c with its controller mask `sm` made the constant of U (a copy the compiler folds away).
template <class S, Uniform U>
[[gnu::always_inline]] inline LoopCoefficients<S> with_uniform(const LoopCoefficients<S>& c, UniformTag<U>) {
  LoopCoefficients<S> r = c;
  if constexpr (U == Uniform::fl) r.control.sm = mask_t<S>(0);
  if constexpr (U == Uniform::sm) r.control.sm = mask_t<S>(-1);
  return r;
}

/// The batch's coefficients as Lanes.
inline LoopCoefficients<L> lane_coefficients(const LaneBatch& b) {
  LoopCoefficients<L> c;
  c.plant.friction = b.coef[0].plant.friction;  // the batch's plant terms: every lane has the same
  c.valve = b.coef[0].valve;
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

void run(const LaneBatch& b, LaneSums* out) {
  const int n = b.n;
  const double tc = b.tc, dt = b.dt;
  const int m = b.m;
  const std::size_t K = b.K;

  const LoopCoefficients<L> c = lane_coefficients(b);
  LoopCoefficients<G> cg[kGroups];  // the same, one register group each
  for (int g = 0; g < kGroups; ++g) {
    cg[g].plant.friction = c.plant.friction;
    cg[g].valve = c.valve;
    LoopCoefficients<G>::zip_fields([g](auto& dst, const auto& src) { dst.r[0] = src.r[g]; }, cg[g], c);
  }

  PlantState<L> X{L(0.0), L(0.0), L(0.0)};
  L spool(0.0), u_sat(0.0), v(0.0), sv(0.0), d(0.0);
  std::array<L, 4> xd{L(0.0), L(0.0), L(0.0), L(0.0)};
  M active(0);
  for (int l = 0; l < n; ++l) active.set(l, -1);
  BasicMetricSums<G> sums[kGroups];
  // Stage pressures per lane (a parked lane keeps its last, finite ones), or one for all.
  L ps0(0.0), psh(0.0), ps1(0.0);
  for (int l = 0; l < kLaneWidth; ++l) {
    const double p = b.tab_ps[l] ? b.tab_ps[l][0] : lane_supply_pressure(*b.spec[l], 0.0);
    ps0.set(l, p), psh.set(l, p), ps1.set(l, p);
  }
  double shared_ps0 = ps0[0];

  const Uniform uniform = uniform_controller(b);

  int remaining = n;
  std::size_t step = 0;
  for (std::size_t k = 0; k <= K; ++k) {
    const double t = static_cast<double>(k) * tc;
    if (b.xd_shared) {  // one row for every lane (parked ones included: any finite value will do)
      const double* row = b.xd_shared + 4 * k;
      for (int i = 0; i < 4; ++i) xd[i] = L(row[i]);
    } else {
      for (int l = 0; l < n; ++l) {
        if (active[l] == 0) continue;
        double computed[4];
        const double* row = computed;
        if (b.tab_xd[l])
          row = b.tab_xd[l] + 4 * k;
        else
          lane_reference(*b.spec[l], t, computed);
        for (int i = 0; i < 4; ++i) xd[i].set(l, row[i]);
      }
    }
    if (b.any_scalar_tsk)
      for (int l = 0; l < n; ++l)
        if (b.scalar_tsk[l] && active[l] != 0) d.set(l, lane_tsk(*b.scalar_tsk[l], X[0][l] - xd[0][l], X[1][l] - xd[1][l]));
    // The controller sample, one register group at a time.
    const bool window = t >= b.t_window;  // in_window()
    // The window's counters before this sample: a lane that diverges here is finished with them
    // (its own sums are not added to, since it is not kept).
    const Window window_before{sums[0].n, sums[0].t_first, sums[0].t_last};
    M keep, diverged;
#pragma GCC unroll 8
    for (int g = 0; g < kGroups; ++g) {
      const PlantState<G> Xg{piece<G>(X[0], g), piece<G>(X[1], g), piece<G>(X[2], g)};
      const std::array<G, 4> xdg{piece<G>(xd[0], g), piece<G>(xd[1], g), piece<G>(xd[2], g), piece<G>(xd[3], g)};
      const G e = Xg[0] - xdg[0], de = Xg[1] - xdg[1];
      G dg = piece<G>(d, g);
      if (b.fuzzy.any) dg = select(ldi<GM>(b.fuzzy.on, g * Isa::kWidth), lane_fuzzy(b.fuzzy, g * Isa::kWidth, e, de), dg);
      const auto sample = [&](auto u) EHS_LAMBDA { return controller_sample(with_uniform(cg[g], u), Xg, xdg, dg); };
      const ControlOutput<G> o = uniform == Uniform::fl   ? sample(UniformTag<Uniform::fl>{})
                                 : uniform == Uniform::sm ? sample(UniformTag<Uniform::sm>{})
                                                          : sample(UniformTag<Uniform::mixed>{});
      const GM act = piece<GM>(active, g);
      const GM kg = act & lnot(o.diverged);
      put(diverged, g, GM(act & o.diverged));
      put(keep, g, kg);
      put(v, g, select(kg, o.v, G(0.0)));
      put(sv, g, select(kg, o.s, G(0.0)));
      put(u_sat, g, select(kg, o.u_sat, G(0.0)));
      if (window) sums[g].add(kg, t, Xg[0], e, o.u, o.u_sat);
    }
    if (any_of(diverged)) {
      for (int l = 0; l < n; ++l) {
        if (diverged[l] == 0) continue;
        finish_lane(sums, l, window_before, out[l]);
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
    if (remaining == 0) return;
    if (k == K) break;
    if (b.ps_shared) {
      const double* ps = b.ps_shared;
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
        if (b.tab_ps[l]) {
          psh.set(l, b.tab_ps[l][2 * step + 1]);
          ps1.set(l, b.tab_ps[l][2 * step + 2]);
        } else {
          psh.set(l, lane_supply_pressure(*b.spec[l], static_cast<double>(step) * dt + 0.5 * dt));
          ps1.set(l, lane_supply_pressure(*b.spec[l], static_cast<double>(step + 1) * dt));
        }
      }
      plant_step(c, X, spool, u_sat, v, sv, dt, ps0, psh, ps1);
    }
  }
  for (int l = 0; l < n; ++l)
    if (active[l] != 0) finish_lane(sums, l, {sums[0].n, sums[0].t_first, sums[0].t_last}, out[l]);
}

/// The lane floor (bench/tuning_bench.cpp): `steps` plant steps of every lane from rest with v
/// held, the supply read from b.shared; returns the sum of the final positions.
double plant_steps(const LaneBatch& b, std::size_t steps, double v_held) {
  const LoopCoefficients<L> c = lane_coefficients(b);
  PlantState<L> X{L(0.0), L(0.0), L(0.0)};
  L spool(0.0);
  const L v(v_held), s = sign_of(v);
  const double* ps = b.ps_shared;
  const double dt = b.dt;
  for (std::size_t n = 0; n < steps; ++n) plant_step(c, X, spool, v, v, s, dt, ps[2 * n], ps[2 * n + 1], ps[2 * n + 2]);
  double sum = 0;
  for (int l = 0; l < kLaneWidth; ++l) sum += X[0][l];
  return sum;
}
