#include "ehs/optimizers/nlopt_adapter.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ehs {

const std::vector<NloptMethod>& nlopt_methods() {
  // Re-entrancy: the deterministic local methods keep all state on the stack/heap of the call.
  // SBPLX sorts with nlopt_qsort_r, whose portable fallback passes its argument through a
  // global (NLopt issue #348 discusses sbplx/subplex state), and the stochastic methods draw
  // from NLopt's RNG: those multi-starts run one after another, each reseeded.
  static const std::vector<NloptMethod> m = {
      {"cobyla", "local, derivative-free, linear approximations (Powell); supports constraints", false, true, true},
      {"bobyqa", "local, derivative-free, quadratic model with bounds (Powell)", false, false, true},
      {"newuoa", "local, derivative-free, quadratic model (Powell NEWUOA, bound-constrained variant)", false, false, true},
      {"neldermead", "local, derivative-free, Nelder-Mead simplex with bounds", false, false, true},
      {"sbplx", "local, derivative-free, Subplex (Nelder-Mead on subspaces)", false, false, false},
      {"praxis", "local, derivative-free, principal-axis (Brent); randomized", false, false, false},
      {"direct-l", "global, deterministic, locally biased DIRECT (Gablonsky)", true, false, false},
      {"crs2", "global, stochastic, controlled random search with local mutation", true, false, false},
      {"isres", "global, stochastic, improved stochastic ranking evolution; supports constraints", true, true, false},
      {"esch", "global, stochastic, evolutionary (ESCH)", true, false, false},
      {"mlsl", "global, multi-level single-linkage (low-discrepancy) with local BOBYQA", true, false, false},
  };
  return m;
}

const NloptMethod* find_nlopt_method(const std::string& name) {
  for (const auto& m : nlopt_methods())
    if (name == m.name) return &m;
  return nullptr;
}

namespace {

nlopt_algorithm algorithm_of(const std::string& n) {
  if (n == "cobyla") return NLOPT_LN_COBYLA;
  if (n == "bobyqa") return NLOPT_LN_BOBYQA;
  if (n == "newuoa") return NLOPT_LN_NEWUOA_BOUND;
  if (n == "neldermead") return NLOPT_LN_NELDERMEAD;
  if (n == "sbplx") return NLOPT_LN_SBPLX;
  if (n == "praxis") return NLOPT_LN_PRAXIS;
  if (n == "direct-l") return NLOPT_GN_DIRECT_L;
  if (n == "crs2") return NLOPT_GN_CRS2_LM;
  if (n == "isres") return NLOPT_GN_ISRES;
  if (n == "esch") return NLOPT_GN_ESCH;
  if (n == "mlsl") return NLOPT_G_MLSL_LDS;
  throw std::invalid_argument("unknown NLopt method \"" + n + "\"");
}

const char* reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "max evaluations reached";
    case NLOPT_MAXTIME_REACHED: return "max time reached";
    case NLOPT_FAILURE: return "failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "unknown";
  }
}

struct CallbackData {
  const AnyProblem* p;
  const ProgressFn* progress;
  nlopt_opt opt;
  int evals = 0;
  int max_evals = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::vector<HistoryPoint> history;
  std::exception_ptr error;
  bool interrupted = false;
  bool constrained = false;
  std::vector<double> cval;  ///< constraints at the last evaluated point (last_x)
  std::vector<double> last_x;
  // The least infeasible point seen while no feasible one has been: returned if none ever is.
  double least_violation = std::numeric_limits<double>::infinity(), least_f = 0;
  std::vector<double> least_x;
};

constexpr double kFeasibilityTol = 1e-9;

double violation(const std::vector<double>& c) {
  double v = 0;
  for (double x : c) v = std::max(v, x);
  return v;
}

double objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* d = static_cast<CallbackData*>(data);
  try {
    // MLSL and friends may overshoot max_evals in their inner runs: hold the count exactly.
    if (d->max_evals > 0 && d->evals >= d->max_evals) {
      nlopt_force_stop(d->opt);
      return d->best_x.empty() ? d->least_f : d->best;
    }
    const std::span<const double> xs(x, n);
    double f;
    if (d->constrained && d->p->fitness_and_constraints) {
      f = d->p->fitness_and_constraints(xs, d->cval);
      d->last_x.assign(x, x + n);
    } else {
      f = d->p->fitness(xs);
      if (d->constrained) d->p->constraints(xs, d->cval);
    }
    ++d->evals;
    if (!std::isfinite(f)) throw std::runtime_error("objective returned a non-finite value");
    bool feasible = true;
    if (d->constrained) {
      // COBYLA, ISRES and AUGLAG evaluate infeasible points: only a feasible one can be the best.
      const double v = violation(d->cval);
      feasible = v <= kFeasibilityTol;
      if (!feasible && d->best_x.empty() && (v < d->least_violation || (v == d->least_violation && f < d->least_f))) {
        d->least_violation = v;
        d->least_f = f;
        d->least_x.assign(x, x + n);
      }
    }
    if (feasible && f < d->best) {
      d->best = f;
      d->best_x.assign(x, x + n);
      d->history.push_back({d->evals, f});
    }
    if (*d->progress && !(*d->progress)(d->evals, d->best)) {
      d->interrupted = true;
      nlopt_force_stop(d->opt);
    }
    return f;
  } catch (...) {
    d->error = std::current_exception();
    nlopt_force_stop(d->opt);
    return std::numeric_limits<double>::max();
  }
}

void constraint_fn(unsigned m, double* result, unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* d = static_cast<CallbackData*>(data);
  try {
    // NLopt asks for the constraints right after the objective at the same point: reuse them.
    if (d->p->fitness_and_constraints && d->last_x.size() == n && std::equal(x, x + n, d->last_x.begin())) {
      std::copy(d->cval.begin(), d->cval.end(), result);
      return;
    }
    if (d->p->fitness_and_constraints) {
      d->p->fitness_and_constraints(std::span<const double>(x, n), std::span<double>(result, m));
    } else {
      d->p->constraints(std::span<const double>(x, n), std::span<double>(result, m));
    }
  } catch (...) {
    d->error = std::current_exception();
    nlopt_force_stop(d->opt);
  }
}

struct OptHandle {
  nlopt_opt o;
  explicit OptHandle(nlopt_opt x) : o(x) {}
  ~OptHandle() { nlopt_destroy(o); }
  OptHandle(const OptHandle&) = delete;
  OptHandle& operator=(const OptHandle&) = delete;
};

}  // namespace

RunResult nlopt_minimize(const AnyProblem& p, const std::string& method, std::span<const double> x0,
                         const StopCriteria& stop, std::uint64_t seed, bool use_constraints,
                         const ProgressFn& progress) {
  const unsigned n = static_cast<unsigned>(p.dim());
  const NloptMethod* info = find_nlopt_method(method);
  const bool constrained = use_constraints && p.num_constraints > 0;
  // Required constraints and a method without native ones: NLopt's augmented Lagrangian with
  // the method as its subsidiary optimizer (bounds go to the subsidiary; the outer loop owns the
  // objective, the constraints and the budget).
  const bool auglag = constrained && p.constraints_required && !(info && info->constraints);
  OptHandle h(nlopt_create(algorithm_of(method), n));
  if (!h.o) throw std::runtime_error("NLopt could not create method " + method);
  std::unique_ptr<OptHandle> outer;
  if (auglag) {
    outer = std::make_unique<OptHandle>(nlopt_create(NLOPT_AUGLAG, n));
    if (!outer->o) throw std::runtime_error("NLopt could not create AUGLAG");
  }
  nlopt_opt top = auglag ? outer->o : h.o;
  nlopt_srand(seed);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i) step[i] = 0.05 * (p.upper[i] - p.lower[i]);
  for (nlopt_opt o : {h.o, top}) {
    nlopt_set_lower_bounds(o, p.lower.data());
    nlopt_set_upper_bounds(o, p.upper.data());
    nlopt_set_initial_step(o, step.data());
    if (stop.max_evals > 0) nlopt_set_maxeval(o, stop.max_evals);
    if (stop.xtol_rel > 0) nlopt_set_xtol_rel(o, stop.xtol_rel);
    if (stop.ftol_rel > 0) nlopt_set_ftol_rel(o, stop.ftol_rel);
    if (stop.max_time_s > 0) nlopt_set_maxtime(o, stop.max_time_s);
  }

  CallbackData d;
  d.p = &p;
  d.progress = &progress;
  d.opt = top;
  d.max_evals = stop.max_evals;
  nlopt_set_min_objective(top, objective, &d);
  if (constrained) {
    d.constrained = true;
    d.cval.assign(p.num_constraints, 0.0);
    std::vector<double> tol(p.num_constraints, 0.0);
    nlopt_add_inequality_mconstraint(top, static_cast<unsigned>(p.num_constraints), constraint_fn, &d, tol.data());
  }
  if (method == "mlsl") {
    OptHandle local(nlopt_create(NLOPT_LN_BOBYQA, n));
    nlopt_set_xtol_rel(local.o, std::max(stop.xtol_rel, 1e-4));
    nlopt_set_ftol_rel(local.o, std::max(stop.ftol_rel, 1e-6));
    nlopt_set_maxeval(local.o, std::max(50, stop.max_evals / 10));
    nlopt_set_initial_step(local.o, step.data());
    nlopt_set_local_optimizer(h.o, local.o);  // copied by NLopt
  }
  if (auglag) nlopt_set_local_optimizer(top, h.o);  // copied by NLopt
  std::vector<double> x(x0.begin(), x0.end());
  for (unsigned i = 0; i < n; ++i) x[i] = std::clamp(x[i], p.lower[i], p.upper[i]);
  double f = 0;
  const nlopt_result r = nlopt_optimize(top, x.data(), &f);
  if (d.error) std::rethrow_exception(d.error);
  RunResult out;
  out.evaluations = d.evals;
  out.history = std::move(d.history);
  out.interrupted = d.interrupted;
  // Our own evaluation cap force-stops the run: that is the budget, not a user's stop.
  const bool budget = r == NLOPT_FORCED_STOP && d.max_evals > 0 && d.evals >= d.max_evals;
  out.stop_reason = d.interrupted ? "interrupted" : budget ? reason(NLOPT_MAXEVAL_REACHED) : reason(r);
  if (auglag) out.stop_reason = "auglag(" + method + "): " + out.stop_reason;
  if (!d.best_x.empty()) {
    out.x = std::move(d.best_x);
    out.f = d.best;
  } else if (!d.least_x.empty()) {  // no feasible point: the least infeasible one, flagged
    out.x = std::move(d.least_x);
    out.f = d.least_f;
    out.feasible = false;
    out.max_violation = d.least_violation;
  } else {  // nothing evaluated (invalid arguments)
    if (r < 0 && r != NLOPT_FORCED_STOP)
      throw std::runtime_error(std::string("NLopt ") + method + " failed: " + reason(r));
    out.x = x;
    out.f = f;
  }
  return out;
}

}  // namespace ehs
