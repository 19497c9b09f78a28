#include "ehs/identify/identify.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "ehs/config/scenarios.hpp"
#include "ehs/core/format.hpp"
#include "ehs/plant/plant.hpp"

// The trajectory loop with every call inlined into it: GCC at -O2 (and -O3) keeps the
// ceres::Jet operators out of line, each returning its 11 doubles through memory; flattened,
// the 60 s / 6-parameter benchmark takes 6.9 s of CPU instead of 10.3 s (one thread, same
// load), with bit-identical results (-ffp-contract=off, no fast-math). It costs compile time
// (identify.cpp ~5 min at load 6), so the sanitizer build, where speed is not the point, skips it.
#if defined(__SANITIZE_ADDRESS__)
#define EHS_IDENTIFY_FLATTEN
#else
#define EHS_IDENTIFY_FLATTEN [[gnu::flatten]]
#endif

namespace ehs {

// --- the parameter table: the identifiable rows of BasicPlantParams::zip_fields ---

const std::vector<IdentifiableParameter>& identifiable_parameters() {
  static const std::vector<IdentifiableParameter> t = [] {
    std::vector<IdentifiableParameter> rows;
    PlantParams::zip_fields([&](const PlantField& f) {
      if (f.identifiable) rows.push_back({f.name, f.unit, f.lo, f.hi, f.zero_scale, f.zero_start});
    });
    return rows;
  }();
  return t;
}

namespace {

/// The member of `p` that is row i of identifiable_parameters().
template <class S>
S& param_ref(BasicPlantParams<S>& p, int i) {
  S* ref = nullptr;
  int k = 0;
  BasicPlantParams<S>::zip_fields(
      [&](const PlantField& f, auto& v) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, S>)
          if (f.identifiable && k++ == i) ref = &v;
      },
      p);
  return *ref;
}

template <class S>
S param_value(const BasicPlantParams<S>& p, int i) {
  return param_ref(const_cast<BasicPlantParams<S>&>(p), i);
}

int param_index(const std::string& name) {
  const auto& t = identifiable_parameters();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (name == t[i].name) return static_cast<int>(i);
  return -1;
}

/// Row of the valve's time constant (its lower bound depends on the step; it switches the valve on).
int valve_tau_index() {
  static const int i = param_index("valve_time_constant_s");
  return i;
}

constexpr int kX = 0, kV = 1, kPL = 2;
const char* const kChannel[3] = {"x", "v", "PL"};
const char* const kChannelUnit[3] = {"m", "m/s", "Pa"};

/// One contiguous piece of a record, simulated from its own initial state.
struct Segment {
  const Record* rec;
  std::size_t i0, i1;  ///< samples [i0, i1)
  std::array<double, 4> init;  ///< [x, x', x'', spool]
};

/// Everything the residuals need besides the parameters (read-only while solving).
struct Model {
  PlantParams base;
  std::vector<int> active;      ///< parameter indices searched (theta[k] <-> active[k])
  std::vector<double> p0, scale;  ///< per table index (only free ones used)
  bool friction = false, valve = false;
  InputHold hold = InputHold::zero_order;
  double dt = 1e-3;
  std::array<double, 3> sigma{1e-6, 1e-4, 1e4};
  int n_state() const { return valve ? 4 : 3; }

  template <class T>
  BasicPlantParams<T> params(const T* theta) const {
    BasicPlantParams<T> p = plant_as<T>(base);
    for (std::size_t k = 0; k < active.size(); ++k) {
      const int i = active[k];
      param_ref(p, i) = T(p0[static_cast<std::size_t>(i)]) + scale[static_cast<std::size_t>(i)] * theta[k];
    }
    return p;
  }

  double supply(const Record& r, std::size_t i, double frac) const {
    if (r.Ps.empty()) return supply_pressure(base, r.t[i] + frac * (r.t[i + 1] - r.t[i]));
    return r.Ps[i] + frac * (r.Ps[i + 1] - r.Ps[i]);
  }

  /// Integrates segment s with parameters p from state `init`; calls out(i, X, c) at every sample (c: the coefficients of p).
  template <class T, class Out>
  EHS_IDENTIFY_FLATTEN void run(const Segment& s, const BasicPlantParams<T>& p, const T* init, Out&& out) const {
    using std::exp;
    const BasicPlantCoefficients<T> c = coefficients(p, friction);
    PlantState<T> X{init[0], init[1], init[2]};
    T spool = valve ? init[3] : T(0.0);
    const Record& r = *s.rec;
    T eh(0.0), e1(0.0);
    double hs_last = -1.0;
    for (std::size_t i = s.i0; i < s.i1; ++i) {
      out(i, X, c);
      if (i + 1 == s.i1) break;
      const double h = r.t[i + 1] - r.t[i];
      const int m = std::max(1, static_cast<int>(std::lround(h / dt)));
      const double hs = h / m;
      const double ua = saturate(r.u[i], p.u_max);
      const double ub = hold == InputHold::linear ? saturate(r.u[i + 1], p.u_max) : ua;
      if (valve && hs != hs_last) {  // uniform records: once per segment
        eh = exp(-0.5 * hs / p.valve_time_constant_s);
        e1 = exp(-hs / p.valve_time_constant_s);
        hs_last = hs;
      }
      for (int j = 0; j < m; ++j) {
        const double f0 = double(j) / m, fh = (j + 0.5) / m, f1 = double(j + 1) / m;
        const double ps0 = supply(r, i, f0), psh = supply(r, i, fh), ps1 = supply(r, i, f1);
        const double u0 = ua + f0 * (ub - ua), u1 = ua + f1 * (ub - ua);
        if (!valve) {
          if (hold == InputHold::zero_order) {
            const T v = dead_zone(T(ua), p.dead_zone);
            rk4_step(c, X, v, hs, ps0, psh, ps1);
          } else {
            const double uh = ua + fh * (ub - ua);
            rk4_step(c, X, dead_zone(T(u0), p.dead_zone), dead_zone(T(uh), p.dead_zone),
                     dead_zone(T(u1), p.dead_zone), hs, ps0, psh, ps1);
          }
        } else if (hold == InputHold::zero_order) {
          const ValveStages<T> vs = valve_stages(p.dead_zone, spool, T(ua), eh, e1);
          rk4_step(c, X, vs.v0, vs.vh, vs.v1, hs, ps0, psh, ps1);
        } else {
          // Exact spool for a ramp input of slope r: s = u - tau*r + (s0 - u0 + tau*r) e^(-t/tau).
          const double rate = (u1 - u0) / hs;
          const T tr = p.valve_time_constant_s * rate;
          const T c0 = spool - u0 + tr;
          const T sh = u0 + 0.5 * hs * rate - tr + c0 * eh;
          const T s1 = u1 - tr + c0 * e1;
          rk4_step(c, X, dead_zone(spool, p.dead_zone), dead_zone(sh, p.dead_zone), dead_zone(s1, p.dead_zone), hs,
                   ps0, psh, ps1);
          spool = s1;
        }
      }
    }
  }

  std::size_t residuals_per_sample(const Record& r) const {
    return 1 + (r.v.empty() ? 0 : 1) + (r.PL.empty() ? 0 : 1);
  }
};

/// Residuals of one segment: (model - data)/sigma for x, and v, PL where measured.
struct SegmentCost {
  const Model* m;
  const Segment* s;
  template <class T>
  bool operator()(T const* const* blocks, T* res) const {
    const BasicPlantParams<T> p = m->params(blocks[0]);
    const Record& r = *s->rec;
    std::size_t k = 0;
    bool finite = true;
    m->run(s[0], p, blocks[1], [&](std::size_t i, const PlantState<T>& X, const BasicPlantCoefficients<T>& c) {
      res[k++] = (X[0] - r.x[i]) / m->sigma[kX];
      if (!r.v.empty()) res[k++] = (X[1] - r.v[i]) / m->sigma[kV];
      if (!r.PL.empty()) res[k++] = (plant_load_pressure(c, X) - r.PL[i]) / m->sigma[kPL];
      finite = finite && std::isfinite(value_of(X[0])) && std::isfinite(value_of(X[2]));
    });
    return finite;
  }
};

/// Initial state of a segment from the data: x, a central-difference velocity and acceleration.
std::array<double, 4> initial_state(const Record& r, std::size_t i, double u_max) {
  auto vel = [&](std::size_t j) {
    if (!r.v.empty()) return r.v[j];
    const std::size_t a = j >= 5 ? j - 5 : 0, b = std::min(r.size() - 1, j + 5);
    return (r.x[b] - r.x[a]) / (r.t[b] - r.t[a]);
  };
  const std::size_t a = i >= 10 ? i - 10 : 0, b = std::min(r.size() - 1, i + 10);
  const double acc = (vel(b) - vel(a)) / (r.t[b] - r.t[a]);
  return {r.x[i], vel(i), acc, saturate(r.u[i], u_max)};
}

std::vector<Segment> make_segments(const std::vector<const Record*>& recs, double seg_s, double u_max) {
  std::vector<Segment> out;
  for (const Record* r : recs) {
    std::size_t i0 = 0;
    while (i0 + 1 < r->size()) {
      std::size_t i1 = i0 + 1;
      while (i1 < r->size() && (r->t[i1] - r->t[i0] < seg_s - 1e-12 || i1 - i0 < 10)) ++i1;
      if (r->size() - i1 < 20) i1 = r->size();  // no tiny last segment
      out.push_back({r, i0, i1, initial_state(*r, i0, u_max)});
      i0 = i1;
    }
  }
  return out;
}

/// The autodiff cost of a segment, its Jet at least as wide as the parameters it differentiates
/// (one pass of the trajectory per evaluation).
template <int N>
ceres::CostFunction* make_cost_n(const Model& m, const Segment& s, int p) {
  auto* cf = new ceres::DynamicAutoDiffCostFunction<SegmentCost, N>(new SegmentCost{&m, &s});
  cf->AddParameterBlock(p);
  cf->AddParameterBlock(m.n_state());
  cf->SetNumResiduals(static_cast<int>((s.i1 - s.i0) * m.residuals_per_sample(*s.rec)));
  return cf;
}
ceres::CostFunction* make_cost(const Model& m, const Segment& s, int p, bool theta_constant) {
  // Each width is one more instantiation of the whole trajectory (flattened: minutes of compile
  // time each), so n rounds up to the next of a few: the state alone (3, or 4 with the valve's
  // spool) and the cases of the tests and the benchmark (2, 5 and 6 free parameters with the
  // 4-state valve plant). The sanitizer build keeps three (its compile time is CI's longest step).
  // A wider Jet only adds zero dual parts: values and derivatives are the same for any width.
  const int n = (theta_constant ? 0 : p) + m.n_state();
#if defined(__SANITIZE_ADDRESS__)
  if (n <= 4) return make_cost_n<4>(m, s, p);
  if (n <= 10) return make_cost_n<10>(m, s, p);
  return make_cost_n<16>(m, s, p);
#else
  if (n <= 3) return make_cost_n<3>(m, s, p);
  if (n <= 4) return make_cost_n<4>(m, s, p);
  if (n <= 6) return make_cost_n<6>(m, s, p);
  if (n <= 9) return make_cost_n<9>(m, s, p);
  if (n <= 10) return make_cost_n<10>(m, s, p);
  return make_cost_n<16>(m, s, p);
#endif
}

/// Every segment's residuals (and Jacobians) computed in parallel before Ceres asks for them
/// (Ceres' EvaluationCallback); Ceres' own evaluation then copies them (CachedCost) on one
/// thread. Each segment writes only its own buffers and Ceres sums them in its fixed order, so
/// the solve is bit-identical for any thread count.
class ParallelSegments : public ceres::EvaluationCallback {
 public:
  struct Entry {
    std::unique_ptr<ceres::CostFunction> cost;
    const double* blocks[2];
    std::vector<double> r, j_theta, j_state;
    bool ok = true;
  };
  ParallelSegments(int threads, bool theta_constant) : threads_(threads), theta_constant_(theta_constant) {}
  Entry& add(ceres::CostFunction* cf, const double* theta, const double* state) {
    entries_.push_back(std::make_unique<Entry>());
    Entry& e = *entries_.back();
    e.cost.reset(cf);
    e.blocks[0] = theta;
    e.blocks[1] = state;
    e.r.resize(static_cast<std::size_t>(cf->num_residuals()));
    return e;
  }
  void PrepareForEvaluation(bool jacobians, bool new_point) override {
    if (!new_point && (have_jacobians_ || !jacobians)) return;
    const int n = static_cast<int>(entries_.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, std::min(threads_, n)))
    for (int k = 0; k < n; ++k) {
      Entry& e = *entries_[static_cast<std::size_t>(k)];
      double* jac[2] = {nullptr, nullptr};
      if (jacobians) {
        const auto& sizes = e.cost->parameter_block_sizes();
        const auto nr = e.r.size();
        if (!theta_constant_) e.j_theta.resize(nr * static_cast<std::size_t>(sizes[0])), jac[0] = e.j_theta.data();
        e.j_state.resize(nr * static_cast<std::size_t>(sizes[1]));
        jac[1] = e.j_state.data();
      }
      e.ok = e.cost->Evaluate(e.blocks, e.r.data(), jacobians ? jac : nullptr);
    }
    have_jacobians_ = jacobians;
  }

 private:
  int threads_;
  bool theta_constant_;
  bool have_jacobians_ = false;
  std::vector<std::unique_ptr<Entry>> entries_;
};

/// A residual block whose values ParallelSegments computed.
class CachedCost : public ceres::CostFunction {
 public:
  explicit CachedCost(const ParallelSegments::Entry& e) : e_(e) {
    set_num_residuals(e.cost->num_residuals());
    *mutable_parameter_block_sizes() = e.cost->parameter_block_sizes();
  }
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!e_.ok) return false;
    std::copy(e_.r.begin(), e_.r.end(), residuals);
    if (jacobians) {
      if (jacobians[0]) std::copy(e_.j_theta.begin(), e_.j_theta.end(), jacobians[0]);
      if (jacobians[1]) std::copy(e_.j_state.begin(), e_.j_state.end(), jacobians[1]);
    }
    return true;
  }

 private:
  const ParallelSegments::Entry& e_;
};

struct SolveOutcome {
  double cost = 0;
  int iterations = 0;
  bool converged = false;  ///< Ceres stopped on a tolerance (not on the iteration cap)
};

/// Levenberg-Marquardt over theta (free unless `theta_fixed`) and every segment's state.
SolveOutcome solve(const Model& m, std::vector<double>& theta, std::vector<Segment>& segs, int max_iter,
                   bool theta_fixed, int threads = 1, double ftol = 1e-10) {
  std::vector<double> dummy(1, 0.0);  // all parameters held: a constant stand-in block
  std::vector<double>& th = theta.empty() ? dummy : theta;
  const int p = static_cast<int>(th.size());
  const bool constant = theta_fixed || theta.empty();
  ParallelSegments parallel(threads, constant);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  po.evaluation_callback = &parallel;
  ceres::Problem problem(po);
  problem.AddParameterBlock(th.data(), p);
  for (auto& s : segs) {
    ParallelSegments::Entry& e = parallel.add(make_cost(m, s, p, constant), th.data(), s.init.data());
    problem.AddResidualBlock(new CachedCost(e), nullptr, {th.data(), s.init.data()});
  }
  {
    if (theta_fixed || theta.empty()) {
      problem.SetParameterBlockConstant(th.data());
    } else {
      const auto& t = identifiable_parameters();
      for (int k = 0; k < p; ++k) {
        const auto i = static_cast<std::size_t>(m.active[static_cast<std::size_t>(k)]);
        const double lo = static_cast<int>(i) == valve_tau_index() ? std::max(t[i].lo, m.dt) : t[i].lo;  // a valve RK4 at dt resolves
        problem.SetParameterLowerBound(theta.data(), k, (lo - m.p0[i]) / m.scale[i]);
        problem.SetParameterUpperBound(theta.data(), k, (t[i].hi - m.p0[i]) / m.scale[i]);
      }
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = max_iter;
  so.num_threads = 1;  // the linear algebra on one thread (deterministic); the segments in parallel
  so.function_tolerance = ftol;
  so.parameter_tolerance = 1e-10;
  so.gradient_tolerance = 1e-12;

  so.logging_type = ceres::SILENT;
  if (const char* d = std::getenv("EHS_IDENTIFY_DEBUG"); d && d[0] == '2') so.minimizer_progress_to_stdout = true, so.logging_type = ceres::PER_MINIMIZER_ITERATION;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  if (std::getenv("EHS_IDENTIFY_DEBUG")) std::fprintf(stderr, "[%zu segments, %s] %s (%s)\n", segs.size(), theta_fixed ? "states" : "joint", sum.BriefReport().c_str(), sum.message.c_str());
  return {sum.final_cost, static_cast<int>(sum.iterations.size()), sum.termination_type == ceres::CONVERGENCE};
}

/// Every segment's state with the parameters held: independent small problems, each with its
/// own trust region (solved together, the most nonlinear segment would set the pace of all).
/// A warm start for the joint solve, which refines every state with the parameters: so at most
/// kStateIterations each, to a relative cost change of 1e-7 (measured: the states of 1 s
/// segments otherwise crawl for 50-150 iterations through a valley of the lightly damped mode
/// that the joint solve crosses in a few).
constexpr int kStateIterations = 40;
int solve_states(const Model& m, const std::vector<double>& theta, std::vector<Segment>& segs, int max_iter,
                 int threads) {
  int iters = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) reduction(+ : iters)
  for (std::size_t k = 0; k < segs.size(); ++k) {
    std::vector<double> th = theta;
    std::vector<Segment> one(1, segs[k]);
    iters += solve(m, th, one, std::min(max_iter, kStateIterations), true, 1, 1e-7).iterations;
    segs[k].init = one[0].init;
  }
  return iters;
}

/// Half the weighted sum of squares of one segment (the Ceres cost of its residual block):
/// SegmentCost's residuals evaluated in double, infinite when the trajectory is not finite.
double segment_cost(const Model& m, const std::vector<double>& theta, const Segment& s) {
  std::vector<double> res((s.i1 - s.i0) * m.residuals_per_sample(*s.rec));
  const double* blocks[2] = {theta.data(), s.init.data()};
  if (!SegmentCost{&m, &s}(blocks, res.data())) return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (double r : res) sum += r * r;
  return std::isfinite(sum) ? 0.5 * sum : std::numeric_limits<double>::infinity();
}

/// Re-derives every segment's state from the data at the current parameters (solve_states from
/// initial_state) and keeps, segment by segment, whichever state fits better. Returns the number
/// of iterations and, in `gain`, the cost decrease.
int reseed_states(const Model& m, const std::vector<double>& theta, std::vector<Segment>& segs, int max_iter,
                  int threads, double& gain) {
  std::vector<Segment> fresh = segs;
  for (Segment& s : fresh) s.init = initial_state(*s.rec, s.i0, m.base.u_max);
  const int iters = solve_states(m, theta, fresh, max_iter, threads);
  std::vector<double> d(segs.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const double now = segment_cost(m, theta, segs[k]), then = segment_cost(m, theta, fresh[k]);
    if (then < now) d[k] = now - then, segs[k].init = fresh[k].init;
  }
  gain = 0;
  for (double v : d) gain += v;  // in segment order: the same sum for any thread count
  return iters;
}

/// The joint solve in rounds of at most kReseedIterations Levenberg-Marquardt iterations, each
/// followed by reseed_states(); it ends when a round converges and the reseed no longer lowers
/// the cost (by more than ftol relative), or after max_iter iterations in all.
///
/// Why: far from the optimum the joint solve moves the segment states along their
/// linearisation while their optimum moves nonlinearly with the parameters (the lightly damped
/// hydraulic mode, the orifice, the friction and the dead zone); the states end up in poor local
/// fits that turn the Levenberg-Marquardt steps into a crawl (trust-region ratios ~1e-3, steps
/// halving). Measured on the far-start rig (10 s, 5 parameters 30 % off, 0.3 s segments): the
/// plain joint solve is still 25 SE from the truth after 3000 iterations (the "wrong basin" of
/// issue 16 is where the 500-iteration cap stopped it; the cost along the straight line from
/// there to the truth, states re-fitted at each point, falls monotonically), while states
/// re-derived from the data at the current parameters fit 24 of 27 segments better and, with
/// them, the joint solve reaches the truth in a few hundred iterations. The states re-fitted
/// with the parameters held are a variable-projection step for the states: they do not depend on
/// where the joint solve left them.
constexpr int kReseedIterations = 40;
SolveOutcome solve_reseeded(const Model& m, std::vector<double>& theta, std::vector<Segment>& segs, int max_iter,
                            int threads, double ftol = 1e-10) {
  SolveOutcome total;
  int joint = 0;  // the Levenberg-Marquardt iterations of the joint rounds, against max_iter
  while (true) {
    const SolveOutcome round = solve(m, theta, segs, std::min(kReseedIterations, max_iter - joint), false, threads, ftol);
    joint += round.iterations;
    total.iterations += round.iterations;
    total.cost = round.cost;
    total.converged = round.converged;
    if (theta.empty() || joint >= max_iter) break;
    double gain = 0;
    total.iterations += reseed_states(m, theta, segs, max_iter, threads, gain);
    total.cost -= gain;
    if (round.converged && !(gain > ftol * round.cost)) break;
  }
  return total;
}

/// Raw (unweighted) residuals per channel and the model positions of every sample.
void evaluate(const Model& m, const std::vector<double>& theta, const std::vector<Segment>& segs,
              std::array<double, 3>& sumsq, std::array<std::size_t, 3>& count,
              std::vector<std::vector<double>>* model_x = nullptr, std::vector<std::vector<double>>* model_v = nullptr,
              std::vector<std::vector<double>>* model_pl = nullptr) {
  sumsq = {0, 0, 0};
  count = {0, 0, 0};
  const BasicPlantParams<double> p = m.params(theta.data());
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const Record& r = *s.rec;
    m.run(s, p, s.init.data(), [&](std::size_t i, const PlantState<double>& X, const PlantCoefficients& c) {
      const double ex = X[0] - r.x[i];
      sumsq[kX] += ex * ex, ++count[kX];
      if (!r.v.empty()) sumsq[kV] += (X[1] - r.v[i]) * (X[1] - r.v[i]), ++count[kV];
      if (!r.PL.empty()) {
        const double e = plant_load_pressure(c, X) - r.PL[i];
        sumsq[kPL] += e * e, ++count[kPL];
      }
      if (model_x) (*model_x)[k].push_back(X[0]);
      if (model_v) (*model_v)[k].push_back(X[1]);
      if (model_pl) (*model_pl)[k].push_back(plant_load_pressure(c, X));
    });
  }
}

/// The information matrix of theta with the segment states marginalised (Schur complement),
/// in theta units, from the weighted Jacobian at the current point.
Eigen::MatrixXd reduced_information(const Model& m, std::vector<double>& theta, std::vector<Segment>& segs,
                                    double& rss, std::size_t& n_res, int threads) {
  const int p = static_cast<int>(theta.size());
  const int ns = m.n_state();
  const int n = static_cast<int>(segs.size());
  // Each segment's Schur contribution on its own (in parallel), summed in segment order.
  std::vector<Eigen::MatrixXd> part(segs.size());
  std::vector<double> part_rss(segs.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, std::min(threads, n)))
  for (int k = 0; k < n; ++k) {
    const Segment& s = segs[static_cast<std::size_t>(k)];
    const int nr = static_cast<int>((s.i1 - s.i0) * m.residuals_per_sample(*s.rec));
    std::unique_ptr<ceres::CostFunction> cf(make_cost(m, s, p, false));
    std::vector<double> r(static_cast<std::size_t>(nr));
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jt(nr, p), Js(nr, ns);
    const double* params[2] = {theta.data(), s.init.data()};
    double* jac[2] = {Jt.data(), Js.data()};
    cf->Evaluate(params, r.data(), jac);
    for (double v : r) part_rss[static_cast<std::size_t>(k)] += v * v;
    const Eigen::MatrixXd C = Js.transpose() * Js;
    const Eigen::MatrixXd B = Js.transpose() * Jt;
    part[static_cast<std::size_t>(k)] = Jt.transpose() * Jt - B.transpose() * C.ldlt().solve(B);
  }
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(p, p);
  rss = 0;
  n_res = 0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    S += part[k];
    rss += part_rss[k];
    n_res += (segs[k].i1 - segs[k].i0) * m.residuals_per_sample(*segs[k].rec);
  }
  return 0.5 * (S + S.transpose());
}


/// The model of `base`'s plant with the free parameters of `o` (checked by the caller):
/// start values inside their bounds (a 0 that the bounds exclude starts at zero_start), search
/// scales, and the optional terms on where they are free.
Model make_model(const Config& base, const IdentifyOptions& o) {
  const auto& table = identifiable_parameters();
  Model m;
  m.base = base.spec.plant;
  m.hold = o.hold;
  m.dt = base.spec.sim.dt;
  m.p0.assign(table.size(), 0.0);
  m.scale.assign(table.size(), 1.0);
  for (const auto& name : o.free) {
    const int i = param_index(name);
    const auto iu = static_cast<std::size_t>(i);
    double v = param_value(m.base, i);
    if (v < table[iu].lo || v > table[iu].hi) v = v < table[iu].lo ? std::max(table[iu].lo, table[iu].zero_start) : table[iu].hi;
    if (v == 0.0 && table[iu].zero_start > 0) v = table[iu].zero_start;
    m.p0[iu] = v;
    m.scale[iu] = v != 0.0 ? std::fabs(v) : table[iu].zero_scale;
    m.active.push_back(i);
  }
  auto is_free = [&](const char* n) { return std::find(o.free.begin(), o.free.end(), n) != o.free.end(); };
  m.friction = m.base.coulomb_friction_N != 0.0 || is_free("coulomb_friction_N");
  m.valve = m.base.valve_time_constant_s > 0.0 || is_free("valve_time_constant_s");
  if (m.valve && !(m.base.valve_time_constant_s > 0.0)) m.base.valve_time_constant_s = m.p0[static_cast<std::size_t>(valve_tau_index())];
  return m;
}

}  // namespace

bool IdentifyOptions::is_valid(std::string* why) const {
  auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (free.empty()) return bad("--free: is empty (expected at least one parameter)");
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (param_index(free[i]) < 0) {
      std::string list;
      for (const auto& t : identifiable_parameters()) list += (list.empty() ? "" : ", ") + std::string(t.name);
      return bad("--free: \"" + one_line(free[i].substr(0, 40)) + "\" is not a parameter identify can fit (expected one of: " + list + ")");
    }
    for (std::size_t j = 0; j < i; ++j)
      if (free[j] == free[i]) return bad("--free: \"" + free[i] + "\" is listed twice (expected each parameter once)");
  }
  if (!(segment_s >= 0.01 && segment_s <= 1e4)) return bad("--segment-s: is " + format_g(segment_s, 6) + " (expected a length in [0.01, 1e4] s)");
  if (starts < 1 || starts > 64) return bad("--starts: is " + std::to_string(starts) + " (expected 1 to 64)");
  if (!(holdout_fraction >= 0 && holdout_fraction < 0.9)) return bad("--holdout: is " + format_g(holdout_fraction, 6) + " (expected a fraction in [0, 0.9))");
  if (max_iterations < 1 || max_iterations > 100000) return bad("--max-iterations: is " + std::to_string(max_iterations) + " (expected 1 to 100000)");
  if (scenarios < 0 || scenarios > 10000) return bad("--scenarios: is " + std::to_string(scenarios) + " (expected 0 to 10000)");
  return true;
}

IdentifyResult identify(const Config& base, const std::vector<Record>& data, const std::vector<Record>& validation,
                        const IdentifyOptions& o) {
  const auto t_begin = std::chrono::steady_clock::now();
  std::string why;
  if (!o.is_valid(&why)) throw ConfigError(why);
  if (data.empty()) throw ConfigError("--data: no record (expected at least one CSV file)");
  const auto& table = identifiable_parameters();

  // Fit and validation records.
  std::vector<Record> fit_parts, val_parts;
  IdentifyResult res;
  for (const Record& r : data) {
    if (validation.empty() && o.holdout_fraction > 0) {
      Record a, b;
      split_record(r, o.holdout_fraction, a, b);
      if (a.size() < kMinSamples || b.size() < kMinSamples)
        throw ConfigError(r.file + ": is too short to hold out its last " + format_g(100 * o.holdout_fraction, 3) +
                          " % (expected at least " + std::to_string(kMinSamples) + " samples in each part, or --holdout 0)");
      fit_parts.push_back(std::move(a));
      val_parts.push_back(std::move(b));
      res.validation_source.push_back("last " + format_g(100 * o.holdout_fraction, 3) + " % of " + r.file);
    } else {
      fit_parts.push_back(r);
    }
  }
  for (const Record& r : validation) {
    val_parts.push_back(r);
    res.validation_source.push_back(r.file);
  }

  Model m = make_model(base, o);

  std::vector<const Record*> fit_ptrs, val_ptrs;
  for (const auto& r : fit_parts) fit_ptrs.push_back(&r);
  for (const auto& r : val_parts) val_ptrs.push_back(&r);
  const std::vector<Segment> segs0 = make_segments(fit_ptrs, o.segment_s, m.base.u_max);
  res.segments = static_cast<int>(segs0.size());

  // Multi-start: start 0 is the config's values; the others move every parameter by a fixed
  // pattern of relative steps (deterministic), clamped into its bounds. Starts run in parallel,
  // each Ceres solve on one thread, so the result does not depend on the thread count.
  const int p_all = static_cast<int>(m.active.size());
  std::vector<std::vector<double>> start_theta(static_cast<std::size_t>(o.starts), std::vector<double>(static_cast<std::size_t>(p_all), 0.0));
  const double pattern[] = {0.0, 0.3, -0.25, 0.6, -0.4, 0.15, -0.1, 0.45};
  for (int s = 1; s < o.starts; ++s)
    for (int k = 0; k < p_all; ++k) {
      const auto i = static_cast<std::size_t>(m.active[static_cast<std::size_t>(k)]);
      double th = pattern[s % 8] * ((k % 2) ? -1.0 : 1.0) * (1.0 + 0.1 * (s / 8));
      const double lo = (table[i].lo - m.p0[i]) / m.scale[i], hi = (table[i].hi - m.p0[i]) / m.scale[i];
      start_theta[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)] = std::clamp(th, lo, hi);
    }
  // The starts are compared on a subset (every k-th segment, about kSubsetSegments of them, so
  // spread over the whole record), each first fitting its segment states with the parameters
  // held (independent, cheap), then everything; the best start continues on all segments.
  constexpr std::size_t kSubsetSegments = 12;
  const std::size_t stride = std::max<std::size_t>(1, segs0.size() / kSubsetSegments);
  std::vector<Segment> subset;
  for (std::size_t k = 0; k < segs0.size(); k += stride) subset.push_back(segs0[k]);
  std::vector<std::vector<Segment>> start_segs(static_cast<std::size_t>(o.starts), subset);
  std::vector<SolveOutcome> outcome(static_cast<std::size_t>(o.starts));
  const int threads = o.threads > 0 ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Start 0 (the config's values) is solved to convergence; every other start is screened with
  // kScreenIterations joint iterations and continued only when it is then within a factor 2 of
  // the best cost so far (measured on far starts: a start that is orders of magnitude worse
  // after 25 iterations never overtook; the screen cuts the 60 s benchmark's start phase 3x).
  constexpr int kScreenIterations = 25;
  constexpr double kSubsetTolerance = 1e-6;
  for (int s = 0; s < o.starts; ++s) {  // one after the other, each over its segments in parallel
    const auto su = static_cast<std::size_t>(s);
    const int it0 = solve_states(m, start_theta[su], start_segs[su], o.max_iterations, threads);
    // The subset is a warm start for the joint solve on every segment: to a relative cost change
    // of 1e-6 (measured: the last 1e-3 of the subset's cost took 60 % of its iterations).
    if (s == 0) {
      outcome[su] = solve_reseeded(m, start_theta[su], start_segs[su], o.max_iterations, threads, kSubsetTolerance);
    } else {
      outcome[su] = solve(m, start_theta[su], start_segs[su], std::min(o.max_iterations, kScreenIterations), false, threads);
      double best_cost = outcome[0].cost;
      for (int q = 1; q < s; ++q) best_cost = std::min(best_cost, outcome[static_cast<std::size_t>(q)].cost);
      if (outcome[su].cost < 2.0 * best_cost) {
        const SolveOutcome more = solve_reseeded(m, start_theta[su], start_segs[su], o.max_iterations, threads, kSubsetTolerance);
        outcome[su].cost = more.cost;
        outcome[su].iterations += more.iterations;
      }
    }
    outcome[su].iterations += it0;
  }
  int best = 0;
  for (int s = 0; s < o.starts; ++s) {
    res.start_costs.push_back(outcome[static_cast<std::size_t>(s)].cost);
    res.iterations += outcome[static_cast<std::size_t>(s)].iterations;
    if (outcome[static_cast<std::size_t>(s)].cost < outcome[static_cast<std::size_t>(best)].cost) best = s;
  }
  res.best_start = best;
  std::vector<double> theta = start_theta[static_cast<std::size_t>(best)];
  std::vector<Segment> segs = segs0;
  if (stride > 1 || subset.size() != segs0.size()) {
    res.iterations += solve_states(m, theta, segs, o.max_iterations, threads);
    res.iterations += solve_reseeded(m, theta, segs, o.max_iterations, threads).iterations;
  } else {
    segs = start_segs[static_cast<std::size_t>(best)];
  }

  // Each channel weighs by its own noise: sigma from the first fit's residuals, then refit.
  std::array<double, 3> ss;
  std::array<std::size_t, 3> cnt;
  evaluate(m, theta, segs, ss, cnt);
  bool reweighted = false;
  for (int c = 0; c < 3; ++c)
    if (cnt[c] > 0 && ss[c] > 0) {
      m.sigma[c] = std::sqrt(ss[c] / static_cast<double>(cnt[c]));
      reweighted = reweighted || c > 0;
    }
  if (reweighted) res.iterations += solve_reseeded(m, theta, segs, o.max_iterations, threads).iterations;

  // Identifiability: fix what the data cannot determine, refit the rest, until all are.
  std::vector<ParameterEstimate> est(static_cast<std::size_t>(p_all));
  for (int k = 0; k < p_all; ++k) {
    const auto i = static_cast<std::size_t>(m.active[static_cast<std::size_t>(k)]);
    est[static_cast<std::size_t>(k)].name = table[i].name;
    est[static_cast<std::size_t>(k)].unit = table[i].unit;
    est[static_cast<std::size_t>(k)].start = param_value(base.spec.plant, static_cast<int>(i));
    est[static_cast<std::size_t>(k)].lo = table[i].lo;
    est[static_cast<std::size_t>(k)].hi = table[i].hi;
  }
  std::vector<int> live(static_cast<std::size_t>(p_all));  // positions in est of the active parameters
  for (int k = 0; k < p_all; ++k) live[static_cast<std::size_t>(k)] = k;
  Eigen::MatrixXd cov;
  while (true) {
    double rss = 0;
    std::size_t nres = 0;
    const int p = static_cast<int>(theta.size());
    if (p == 0) break;
    const Eigen::MatrixXd S = reduced_information(m, theta, segs, rss, nres, threads);
    const double dof = static_cast<double>(nres) - p - static_cast<double>(segs.size()) * m.n_state();
    const double s2 = dof > 0 ? rss / dof : rss;
    int drop = -1;
    std::string note;
    const Eigen::VectorXd d = S.diagonal();
    const double dmax = d.maxCoeff();
    for (int k = 0; k < p && drop < 0; ++k)
      if (!(d[k] > 1e-20 * dmax) || !(d[k] > 0)) {
        drop = k;
        note = "the data do not depend on it";
      }
    if (drop < 0) {
      Eigen::VectorXd isd = d.cwiseSqrt().cwiseInverse();
      const Eigen::MatrixXd R = isd.asDiagonal() * S * isd.asDiagonal();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(R);
      if (es.eigenvalues()[0] < 1e-10 * es.eigenvalues()[p - 1]) {
        const Eigen::VectorXd v = es.eigenvectors().col(0).cwiseAbs();
        int a = 0, b = -1;
        v.maxCoeff(&a);
        for (int k = 0; k < p; ++k)
          if (k != a && (b < 0 || v[k] > v[b])) b = k;
        drop = a;
        note = "confounded with " + (b >= 0 ? est[static_cast<std::size_t>(live[static_cast<std::size_t>(b)])].name : std::string("the others")) +
               " (the data determine only a combination of them)";
      } else {
        cov = s2 * S.inverse();
        double worst = 0;
        for (int k = 0; k < p; ++k) {
          const auto i = static_cast<std::size_t>(m.active[static_cast<std::size_t>(k)]);
          const double value = m.p0[i] + m.scale[i] * theta[static_cast<std::size_t>(k)];
          const double se = m.scale[i] * std::sqrt(std::max(0.0, cov(k, k)));
          const double rel = se / std::max(std::fabs(value), table[i].zero_scale * 1e-3);
          if (rel > o.max_relative_se && rel > worst) worst = rel, drop = k;
        }
        if (drop >= 0) note = "relative standard error " + format_g(100 * worst, 3) + " % (the data hardly determine it)";
      }
    }
    if (drop < 0) break;
    ParameterEstimate& e = est[static_cast<std::size_t>(live[static_cast<std::size_t>(drop)])];
    e.identifiable = false;
    e.note = note;
    // Held at its start value; the others refitted without it.
    const int idx = m.active[static_cast<std::size_t>(drop)];
    param_ref(m.base, idx) = m.p0[static_cast<std::size_t>(idx)];
    m.active.erase(m.active.begin() + drop);
    theta.erase(theta.begin() + drop);
    live.erase(live.begin() + drop);
    cov.resize(0, 0);
    if (!theta.empty()) res.iterations += solve_reseeded(m, theta, segs, o.max_iterations, threads).iterations;
  }

  // Estimates, standard errors, correlation.
  const PlantParams fitted = m.params(theta.data());
  for (auto& e : est) {
    const int i = param_index(e.name);
    e.estimate = e.identifiable ? param_value(fitted, i) : e.start;
    e.std_error = std::numeric_limits<double>::quiet_NaN();
  }
  const int p = static_cast<int>(theta.size());
  res.correlation.assign(static_cast<std::size_t>(p), std::vector<double>(static_cast<std::size_t>(p), 0.0));
  for (int k = 0; k < p; ++k) {
    const auto i = static_cast<std::size_t>(m.active[static_cast<std::size_t>(k)]);
    ParameterEstimate& e = est[static_cast<std::size_t>(live[static_cast<std::size_t>(k)])];
    e.std_error = m.scale[i] * std::sqrt(std::max(0.0, cov(k, k)));
    e.at_bound = e.estimate <= e.lo * (1 + 1e-9) + 1e-300 || e.estimate >= e.hi * (1 - 1e-9);
    for (int l = 0; l < p; ++l)
      res.correlation[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)] =
          cov(k, l) / std::sqrt(cov(k, k) * cov(l, l));
  }
  res.parameters = est;
  res.fitted = base;
  res.fitted.spec.plant = fitted;
  res.fitted.spec.model = NominalModel(fitted);

  // Fit residuals and traces.
  auto channels = [&](const std::array<double, 3>& sq, const std::array<std::size_t, 3>& n,
                      const std::vector<const Record*>& recs) {
    std::vector<ChannelFit> out;
    for (int c = 0; c < 3; ++c) {
      if (n[c] == 0) continue;
      ChannelFit f;
      f.channel = kChannel[c];
      f.unit = kChannelUnit[c];
      f.samples = n[c];
      f.rms = std::sqrt(sq[c] / static_cast<double>(n[c]));
      double s = 0, s2 = 0;
      std::size_t k = 0;
      for (const Record* r : recs) {
        const auto& y = c == kX ? r->x : c == kV ? r->v : r->PL;
        for (double v : y) s += v, s2 += v * v, ++k;
      }
      const double mean = s / static_cast<double>(k);
      f.signal_rms = std::sqrt(std::max(0.0, s2 / static_cast<double>(k) - mean * mean));
      out.push_back(f);
    }
    return out;
  };
  auto traces = [&](const std::vector<Segment>& sg, const std::vector<std::vector<double>>& mx,
                    const std::vector<std::vector<double>>& mv, const std::vector<std::vector<double>>& mp,
                    const char* part) {
    const Record* cur = nullptr;
    for (std::size_t k = 0; k < sg.size(); ++k) {
      if (sg[k].rec != cur) {
        cur = sg[k].rec;
        res.traces.push_back({cur->file, part, {}, {}, {}, {}, {}, {}, {}});
      }
      FitTrace& tr = res.traces.back();
      const std::size_t step = std::max<std::size_t>(1, cur->size() / 2000);
      for (std::size_t i = sg[k].i0; i < sg[k].i1; ++i)
        if ((i % step) == 0) {
          tr.t.push_back(cur->t[i]);
          tr.x.push_back(cur->x[i]);
          tr.x_model.push_back(mx[k][i - sg[k].i0]);
          if (!cur->v.empty()) tr.v.push_back(cur->v[i]), tr.v_model.push_back(mv[k][i - sg[k].i0]);
          if (!cur->PL.empty()) tr.PL.push_back(cur->PL[i]), tr.PL_model.push_back(mp[k][i - sg[k].i0]);
        }
    }
  };
  {
    std::vector<std::vector<double>> mx(segs.size()), mv(segs.size()), mp(segs.size());
    evaluate(m, theta, segs, ss, cnt, &mx, &mv, &mp);
    res.fit = channels(ss, cnt, fit_ptrs);
    traces(segs, mx, mv, mp, "fit");
  }
  // Validation: the fitted plant held fixed, only the held-out segments' states estimated.
  if (!val_ptrs.empty()) {
    std::vector<Segment> vs = make_segments(val_ptrs, o.segment_s, fitted.u_max);
    std::vector<double> th = theta;
    solve_states(m, th, vs, o.max_iterations, threads);
    std::vector<std::vector<double>> mx(vs.size()), mv(vs.size()), mp(vs.size());
    evaluate(m, th, vs, ss, cnt, &mx, &mv, &mp);
    res.validation = channels(ss, cnt, val_ptrs);
    traces(vs, mx, mv, mp, "validation");
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  return res;
}

std::string IdentifyResult::brief_report() const {
  int ident = 0;
  for (const auto& p : parameters) ident += p.identifiable ? 1 : 0;
  std::ostringstream os;
  os << "identify: " << parameters.size() << " free, " << ident << " identifiable; ";
  for (const auto& f : fit) os << f.channel << " residual " << format_g(f.rms, 3) << " " << f.unit << " RMS (" << format_g(f.percent(), 3) << " % of signal); ";
  for (const auto& f : validation) os << "validation " << f.channel << " " << format_g(f.rms, 3) << " " << f.unit << "; ";
  os << segments << " segments, " << start_costs.size() << " starts, " << iterations << " iterations, "
     << format_g(wall_time_s, 3) << " s";
  return os.str();
}

nlohmann::json to_json(const IdentifyResult& r, const IdentifyOptions& o) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json params = json::array();
  std::vector<std::string> names;
  for (const auto& p : r.parameters) {
    json j = {{"name", p.name}, {"unit", p.unit}, {"start", p.start}, {"estimate", p.estimate},
              {"std_error", num(p.std_error)}, {"identifiable", p.identifiable}, {"bounds", {p.lo, p.hi}}};
    if (p.identifiable) {
      j["relative_std_error"] = num(p.std_error / std::max(std::fabs(p.estimate), 1e-300));
      j["at_bound"] = p.at_bound;
      names.push_back(p.name);
    } else {
      j["note"] = p.note;
    }
    params.push_back(j);
  }
  auto fits = [](const std::vector<ChannelFit>& f) {
    json a = json::object();
    for (const auto& c : f)
      a[c.channel] = {{"unit", c.unit}, {"samples", c.samples}, {"rms", c.rms}, {"signal_rms", c.signal_rms},
                      {"percent_of_signal", c.percent()}};
    return a;
  };
  json traces = json::array();
  for (const auto& t : r.traces) {
    json j = {{"file", t.file}, {"part", t.part}, {"t", t.t}, {"x", t.x}, {"x_model", t.x_model}};
    if (!t.v.empty()) j["v"] = t.v, j["v_model"] = t.v_model;
    if (!t.PL.empty()) j["PL"] = t.PL, j["PL_model"] = t.PL_model;
    traces.push_back(j);
  }
  json cfg = to_json(r.fitted);
  // A robust sample over the identified uncertainty: estimate ± 2 standard errors, in bounds.
  json ranges = json::object();
  for (const auto& p : r.parameters)
    if (p.identifiable && std::isfinite(p.std_error) && p.std_error > 0)
      ranges["plant." + p.name] = {std::max(p.lo, p.estimate - 2 * p.std_error), std::min(p.hi, p.estimate + 2 * p.std_error)};
  json scen = {{"train", {{"sample", {{"count", std::max(o.scenarios, 8)}, {"seed", o.seed}, {"ranges", ranges}}}}},
               {"include_nominal", true},
               {"aggregate", "mean"}};
  if (o.scenarios > 0 && !ranges.empty()) cfg["scenarios"] = scen;
  json id = {{"free", o.free},
             {"input_hold", o.hold == InputHold::linear ? "linear" : "zero_order"},
             {"segment_s", o.segment_s},
             {"segments", r.segments},
             {"parameters", params},
             {"correlation", {{"names", names}, {"matrix", r.correlation}}},
             {"fit", fits(r.fit)},
             {"validation", fits(r.validation)},
             {"validation_source", r.validation_source},
             {"starts", o.starts},
             {"start_costs", r.start_costs},
             {"best_start", r.best_start},
             {"iterations", r.iterations},
             {"robust_scenarios", scen},
             {"traces", traces},
             {"wall_time_s", r.wall_time_s}};
  return {{"tool", std::string("ehstune identify ") + EHS_VERSION}, {"config", cfg}, {"identification", id}};
}

double jacobian_check(const Config& base, const Record& r, const IdentifyOptions& o, double segment_index_fraction) {
  std::string why;
  if (!o.is_valid(&why)) throw ConfigError(why);
  Model m = make_model(base, o);
  std::vector<Segment> segs = make_segments({&r}, o.segment_s, m.base.u_max);
  Segment& s = segs[std::min(segs.size() - 1, static_cast<std::size_t>(segment_index_fraction * segs.size()))];
  std::vector<double> theta(m.active.size(), 0.01);
  std::unique_ptr<ceres::CostFunction> cf(make_cost(m, s, static_cast<int>(theta.size()), false));
  // Autodiff Jacobian, then central differences with a step of 1e-6 of each value's magnitude.
  const int nr = cf->num_residuals();
  const int nb[2] = {static_cast<int>(theta.size()), m.n_state()};
  double* blocks[2] = {theta.data(), s.init.data()};
  std::vector<double> r0(static_cast<std::size_t>(nr)), rp(r0), rm(r0);
  std::vector<std::vector<double>> J(2);
  double* jac[2];
  for (int b = 0; b < 2; ++b) J[static_cast<std::size_t>(b)].resize(static_cast<std::size_t>(nr * nb[b])), jac[b] = J[static_cast<std::size_t>(b)].data();
  cf->Evaluate(blocks, r0.data(), jac);
  double worst = 0;
  for (int b = 0; b < 2; ++b)
    for (int c = 0; c < nb[b]; ++c) {
      double& v = blocks[b][c];
      const double v0 = v, h = 1e-6 * std::max(std::fabs(v0), b == 0 ? 1.0 : 1e-3);
      v = v0 + h;
      cf->Evaluate(blocks, rp.data(), nullptr);
      v = v0 - h;
      cf->Evaluate(blocks, rm.data(), nullptr);
      v = v0;
      double scale = 0, diff = 0;
      for (int k = 0; k < nr; ++k) {
        const double a = J[static_cast<std::size_t>(b)][static_cast<std::size_t>(k * nb[b] + c)];
        const double n = (rp[static_cast<std::size_t>(k)] - rm[static_cast<std::size_t>(k)]) / (2 * h);
        scale = std::max(scale, std::fabs(a));
        diff = std::max(diff, std::fabs(a - n));
      }
      if (scale > 0) worst = std::max(worst, diff / scale);
    }
  return worst;
}

std::vector<double> replay_positions(const PlantParams& p, const Record& r, InputHold hold, double dt,
                                     const std::array<double, 3>& x0) {
  Model m;
  m.base = p;
  m.hold = hold;
  m.dt = dt;
  m.friction = p.coulomb_friction_N != 0.0;
  m.valve = p.valve_time_constant_s > 0.0;
  Segment s{&r, 0, r.size(), {x0[0], x0[1], x0[2], saturate(r.u[0], p.u_max)}};
  std::vector<double> out;
  m.run(s, plant_as<double>(p), s.init.data(), [&](std::size_t, const PlantState<double>& X, const PlantCoefficients&) { out.push_back(X[0]); });
  return out;
}

}  // namespace ehs
