#include "ehs/tune/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "ehs/config/enum_names.hpp"
#include "ehs/core/format.hpp"
#include "ehs/core/hash.hpp"
#include "ehs/io/input_file.hpp"  // kMaxThreads
#include "ehs/optimizers/nlopt_adapter.hpp"
#include "ehs/tune/ceres_search.hpp"
#include "ehs/tune/sensitivity.hpp"

namespace ehs {

namespace {

PointResult point_of(const Evaluator& ev, const std::vector<Metrics>& ms, const std::vector<NamedSpec>& names) {
  PointResult p;
  p.objective = ev.objective_of(ms);
  p.metrics = mean_metrics(ms.data(), ms.size());  // mean over the scenarios
  if (ms.size() > 1)
    for (std::size_t s = 0; s < ms.size(); ++s)
      p.scenarios.push_back({s < names.size() ? names[s].name : "scenario" + std::to_string(s), ms[s]});
  return p;
}

double improvement(double base, double v) { return base > 0 ? 1.0 - v / base : 0.0; }

Spread spread_of(const std::vector<double>& v) {
  Spread s{aggregate_replicas(v, ReplicaAggregate::median), INFINITY, -INFINITY, v};
  for (double x : v) {
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  return s;
}

/// A point on perturbed replicas: objective, mse, chattering, effort, max |e| over them.
PerturbedPoint perturbed_of(const Evaluation& e) {
  std::vector<double> mse, ch, ef, me;
  for (const Metrics& m : e.replica_metrics) {
    mse.push_back(m.diverged ? INFINITY : m.mse);
    ch.push_back(m.chattering);
    ef.push_back(m.effort);
    me.push_back(m.max_abs_e);
  }
  return {spread_of(e.replica_objectives), spread_of(mse), spread_of(ch), spread_of(ef), spread_of(me), e.any_diverged};
}

}  // namespace

const char* MetricConstraint::name() const {
  switch (metric) {
    case Metric::chattering: return "chattering_max";
    case Metric::effort: return "effort_max";
    case Metric::max_abs_e: return "max_abs_e_max";
  }
  return "?";
}

double MetricConstraint::value(const Evaluation& e, ReplicaAggregate a) const {
  std::vector<double> v;
  for (const Metrics& m : e.replica_metrics) {
    if (m.diverged) return INFINITY;
    v.push_back(metric == Metric::chattering ? m.chattering : metric == Metric::effort ? m.effort : m.max_abs_e);
  }
  return aggregate_replicas(v, a);
}

double MetricConstraint::normalized(const Evaluation& e, ReplicaAggregate a) const {
  const double v = value(e, a);
  if (!std::isfinite(v)) return 1e3;
  return (v - limit) / (limit > 0 ? limit : 1.0);
}

double TuningProblem::fitness_and_constraints(std::span<const double> x, std::span<double> c) const {
  const Parameterization& par = ev_->parameterization();
  std::size_t i = 0;
  if (order_) {
    par.constraints(x, c.first(par.num_constraints()));
    i = par.num_constraints();
  }
  if (metric_.empty()) return ev_->evaluate(x).objective;
  const Evaluation e = ev_->evaluate(x);
  for (const auto& m : metric_) c[i++] = m.normalized(e, ev_->replicas().aggregate);
  return e.objective;
}

void TuningProblem::constraints(std::span<const double> x, std::span<double> c) const {
  if (metric_.empty()) {
    if (order_) ev_->parameterization().constraints(x, c);
    return;
  }
  fitness_and_constraints(x, c);
}

std::string infeasibility(const nlohmann::json& doc) {
  if (doc.value("feasible", true) || !doc.contains("constraints")) return "";
  std::string what;
  for (const auto& it : doc["constraints"]["items"]) {
    if (it["tuned"]["holds"].get<bool>()) continue;
    const std::string n = it["name"].get<std::string>();
    const char* unit = n == "chattering_max" ? " V/s" : n == "effort_max" ? " V^2" : " m";
    what += (what.empty() ? "" : ", ") + n + " " + format_g(it["limit"].get<double>(), 4) + unit +
            ", the least infeasible point found has " +
            (it["tuned"]["value"].is_number() ? format_g(it["tuned"]["value"].get<double>(), 4) + unit
                                              : std::string("a diverged loop"));
  }
  return "no feasible point found (" + what + ")";
}

ReplicaSpec replica_spec(const Config& c, std::uint64_t seed) {
  return {replica_perturbations(c.tuning.replicas, seed), c.tuning.replica_aggregate};
}

std::vector<MetricConstraint> resolve_constraints(const Config& c, const Evaluator& ev) {
  std::vector<MetricConstraint> out;
  const ReplicaAggregate agg = ev.replicas().aggregate;
  auto add = [&](const ConstraintLimit& l, MetricConstraint::Metric m) {
    if (!l.set()) return;
    MetricConstraint mc{m, l.value};
    if (l.basis != ConstraintLimit::Basis::value) {
      const FuzzySpec* f = l.basis == ConstraintLimit::Basis::reference ? &*c.reference : &*c.fuzzy;
      const double v = mc.value(ev.evaluate_replicas(f), agg);
      if (!std::isfinite(v))
        throw ConfigError(c.file + ": /tuning/constraints/" + mc.name() + ": the " +
                          (l.basis == ConstraintLimit::Basis::reference ? "reference" : "start") +
                          " set diverges, so it gives no limit (expected a number)");
      mc.limit = l.value * v;
    }
    out.push_back(mc);
  };
  add(c.tuning.chattering_max, MetricConstraint::Metric::chattering);
  add(c.tuning.effort_max, MetricConstraint::Metric::effort);
  add(c.tuning.max_abs_e_max, MetricConstraint::Metric::max_abs_e);
  return out;
}

std::vector<SimSpec> training_scenarios(const Config& c) {
  std::vector<SimSpec> v;
  for (const auto& s : c.train) v.push_back(s.spec);
  if (v.empty()) v.push_back(c.spec);
  return v;
}

std::vector<SimSpec> validation_scenarios(const Config& c) {
  std::vector<SimSpec> v;
  for (const auto& s : c.validation) v.push_back(s.spec);
  return v;
}

ObjectiveSpec objective_spec(const Config& c) {
  ObjectiveSpec obj;
  obj.w_chattering = c.tuning.w_chattering;
  obj.w_effort = c.tuning.w_effort;
  obj.divergence_penalty = c.tuning.divergence_penalty;
  obj.aggregate = c.scenarios.aggregate;
  obj.cvar_alpha = c.scenarios.cvar_alpha;
  return obj;
}

std::string config_hash(const Config& c) {
  const std::uint64_t h = fnv1a64(to_json(c).dump());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void check_tunable(const Config& c, const std::string& method) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: missing (expected a fuzzy section to start the tuning from)");
  const MethodInfo* m = find_method(method);
  if (!m) throw ConfigError(unknown_method_message(method));
  // The search evaluates in lanes (double) and Ceres differentiates a Jet compensator; a
  // quantized one is piecewise constant. The precision is for simulating and exporting a result.
  if (c.fuzzy->precision != Precision::f64)
    throw ConfigError(c.file + ": " + c.root + "/fuzzy/precision: is \"" + name_of(c.fuzzy->precision) +
                      "\" (expected \"double\" to tune; set it on the tuned result to simulate that variant)");
  const bool ceres = m->library == MethodLibrary::ceres;
  if (ceres && c.tuning.w_chattering > 0)
    throw ConfigError(c.file + ": /tuning/w_chattering: is not a least-squares term (expected 0 with " + method +
                      "; use an NLopt method to trade chattering)");
  if (ceres && c.tuning.w_effort > 0)
    throw ConfigError(c.file + ": /tuning/w_effort: is not supported by " + method + " (expected 0; use an NLopt method)");
  if (ceres && c.scenarios.aggregate != Aggregate::mean)
    throw ConfigError(c.file + ": /scenarios/aggregate: is \"" + name_of(c.scenarios.aggregate) + "\" (expected \"mean\" with " +
                      method + ": least squares minimizes the mean MSE)");
  // With "profile": "deploy" the limits and replicas may be the profile's: say so, and how to drop them.
  if (ceres && c.tuning.has_constraints())
    throw ConfigError(c.file + ": /tuning/constraints: are not supported by " + method +
                      (c.tuning.limits_from_profile ? ", and \"profile\": \"deploy\" sets them" : std::string()) +
                      " (expected no constraints with a Ceres method; use cobyla, isres or another NLopt method" +
                      (c.tuning.limits_from_profile ? ", or \"constraints\": false" : "") + ")");
  if (ceres && c.tuning.replicas != 1)
    throw ConfigError(c.file + ": /tuning/replicas: is " + std::to_string(c.tuning.replicas) +
                      (c.tuning.replicas_from_profile ? " (the \"deploy\" profile's for paired rules)" : "") +
                      ", not supported by " + method + " (expected 1 with a Ceres method; use an NLopt method" +
                      (c.tuning.replicas_from_profile ? ", or \"replicas\": 1" : "") + ")");
  const Parameterization par(*c.fuzzy, c.tuning, c.file);  // bounds and gaps
  (void)par;
}

bool TuneOptions::is_valid(std::string* error) const {
  auto bad = [error](std::string what) {
    if (error) *error = std::move(what);
    return false;
  };
  auto nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!is_method(method)) return bad(unknown_method_message(method));
  if (starts < 1) return bad("--starts: is " + std::to_string(starts) + " (expected an integer >= 1)");
  if (threads < 0 || threads > kMaxThreads)
    return bad("--threads: is " + std::to_string(threads) + " (expected 0 for every core, or 1 to " +
               std::to_string(kMaxThreads) + ")");
  if (stop.max_evals < 1) return bad("--max-evals: is " + std::to_string(stop.max_evals) + " (expected an integer >= 1)");
  if (!nonneg(stop.xtol_rel)) return bad("--xtol: is " + format_g(stop.xtol_rel, 6) + " (expected a finite number >= 0)");
  if (!nonneg(stop.ftol_rel)) return bad("--ftol: is " + format_g(stop.ftol_rel, 6) + " (expected a finite number >= 0)");
  if (!nonneg(stop.max_time_s))
    return bad("--max-time: is " + format_g(stop.max_time_s, 6) + " (expected a finite number of seconds >= 0)");
  if (error) error->clear();
  return true;
}

namespace {

/// tuning.continuation = N: the chattering limit L is reached through N-1 constrained searches at
/// levels evenly spaced above the uncompensated loop's chattering c0 (c0 + (L-c0)*i/(N-1),
/// i = 1..N-1, the last one L itself), the first from the start set with its outputs at 0 (the
/// uncompensated loop, feasible at every level), each next one from the previous result. One
/// constrained search from the start set stays in the basin of the start's switching pattern;
/// climbing from the smooth loop finds far better compensators (results/deploy/README.md).
TuneResult tune_continuation(const Config& c, const TuneOptions& o) {
  const int threads = o.threads > 0 ? o.threads : default_threads();
  const auto t0 = std::chrono::steady_clock::now();
  Config base = c;
  base.tuning.continuation = 0;
  const Parameterization par(*c.fuzzy, c.tuning, c.file);
  const Evaluator ev(par, training_scenarios(c), objective_spec(c), threads, replica_spec(c, o.seed));
  double limit = 0;
  for (const auto& m : resolve_constraints(c, ev))
    if (m.metric == MetricConstraint::Metric::chattering) limit = m.limit;
  const double c0 = MetricConstraint{MetricConstraint::Metric::chattering, 0}.value(ev.evaluate_replicas(nullptr),
                                                                                    ev.replicas().aggregate);
  FuzzySpec from = *c.fuzzy;
  std::fill(from.outputs.begin(), from.outputs.end(), 0.0);
  const int n = c.tuning.continuation;
  ContinuationSummary cont;
  cont.levels = n;
  cont.uncompensated_chattering = c0;
  // One search of the chain, as the tuned JSON lists it.
  auto step_of = [](double level, const TuneResult& t) {
    return ContinuationStep{level, t.tuned.metrics.mse, t.tuned.metrics.chattering, t.feasible(), t.evaluations};
  };
  long evals = 0;
  TuneResult r;
  for (int i = 1; i < n; ++i) {
    const bool last = i == n - 1;
    const double level = last ? limit : c0 + (limit - c0) * i / (n - 1);
    Config ci = base;  // the last level keeps the config's own limit (its basis, as the JSON reports it)
    if (!last) ci.tuning.chattering_max = {ConstraintLimit::Basis::value, level};
    TuneOptions oi = o;
    oi.warm_start = from;
    r = tune(ci, oi);
    evals += r.evaluations;
    cont.steps.push_back(step_of(level, r));
    if (!r.complete) break;
    if (r.feasible()) from = *parse_config(r.config, c.file).fuzzy;
  }
  // Never worse than a start set that satisfies the limits: when the chain ended above it (a small
  // budget), the last level is searched again from the start set and the better result returned.
  const bool start_holds = r.constraints && std::all_of(r.constraints->items.begin(), r.constraints->items.end(),
                                                        [](const ConstraintItem& k) { return k.start.holds; });
  if (r.complete && start_holds && (!r.feasible() || r.start.objective < r.tuned.objective)) {
    TuneOptions oi = o;
    oi.warm_start = *c.fuzzy;
    TuneResult s = tune(base, oi);
    evals += s.evaluations;
    cont.from_start = step_of(limit, s);
    cont.from_start_returned = s.feasible() && (!r.feasible() || s.tuned.objective < r.tuned.objective);
    if (cont.from_start_returned) r = std::move(s);
  }
  r.config["tuning"]["continuation"] = n;  // the config as given
  r.config_hash = config_hash(c);
  r.continuation = cont;
  r.evaluations = evals;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The constraint limit of the config that `m` was resolved from.
const ConstraintLimit& limit_of(const TuningSpec& t, const MetricConstraint& m) {
  return m.metric == MetricConstraint::Metric::chattering ? t.chattering_max
         : m.metric == MetricConstraint::Metric::effort   ? t.effort_max
                                                          : t.max_abs_e_max;
}

}  // namespace

TuneResult tune(const Config& c, const TuneOptions& o) {
  if (std::string why; !o.is_valid(&why)) throw ConfigError(why);
  check_tunable(c, o.method);
  if (c.tuning.continuation > 0 && !o.warm_start) return tune_continuation(c, o);
  const MethodInfo& method = *find_method(o.method);
  const CeresMethod* cm = find_ceres_method(o.method);
  const int threads = o.threads > 0 ? o.threads : default_threads();
  const auto t0 = std::chrono::steady_clock::now();

  Parameterization par(*c.fuzzy, c.tuning, c.file);
  const ObjectiveSpec obj = objective_spec(c);
  const std::vector<SimSpec> scenarios = training_scenarios(c);
  const ReplicaSpec rs = replica_spec(c, o.seed);
  const auto ev_shared = std::make_shared<const Evaluator>(par, scenarios, obj, threads, rs);
  const Evaluator& ev = *ev_shared;
  const std::vector<MetricConstraint> mcs = resolve_constraints(c, ev);
  const bool use_constraints = c.tuning.order_constraints || !mcs.empty();
  const auto starts = start_points(o.warm_start ? par.from_spec(*o.warm_start) : par.start(), par.lower(), par.upper(),
                                   o.starts, o.seed);

  // Progress across starts (which may run in parallel): totals under a mutex.
  std::mutex mu;
  long total_evals = 0;
  double best_all = INFINITY;
  bool stop_requested = false;
  auto combined = [&](int delta, double best) {
    std::lock_guard<std::mutex> lock(mu);
    total_evals += delta;
    best_all = std::min(best_all, best);
    if (o.progress && !o.progress(static_cast<int>(total_evals), best_all)) stop_requested = true;
    return !stop_requested;
  };

  std::vector<RunResult> runs(starts.size());
  // tuning.ceres_continuation: the stage horizons up to the longest scenario's (none = plain Ceres).
  std::vector<double> horizons;
  std::vector<std::vector<CeresStage>> stages(starts.size());
  if (cm && c.tuning.ceres_first_horizon_s > 0) {
    double T = 0;
    for (const auto& s : scenarios) T = std::max(T, s.sim.horizon_s);
    horizons = continuation_horizons(c.tuning.ceres_first_horizon_s, c.tuning.ceres_horizon_factor, T);
  }
  std::vector<std::exception_ptr> errors(starts.size());
  auto run_start = [&](std::size_t k, const std::shared_ptr<const Evaluator>& e) {
    try {
      int last = 0;
      ProgressFn pf = [&](int evals, double best) {
        const int d = evals - last;
        last = evals;
        return combined(d, best);
      };
      const std::uint64_t seed_k = o.seed + static_cast<std::uint64_t>(k);
      if (!cm) {
        const TuningProblem prob(e, c.tuning.order_constraints, mcs);
        runs[k] = nlopt_minimize(make_any(prob), o.method, starts[k], o.stop, seed_k, use_constraints, pf);
      } else {
        if (!horizons.empty()) {
          // (f is already the plain evaluator's objective: `full` scored every stage with it.)
          const auto full = [&e](const std::vector<double>& x) { return e->evaluate(x).objective; };
          runs[k] = ceres_continuation(*cm, scenarios, par, starts[k], o.stop, e->threads(), pf, horizons, full,
                                       &stages[k]);
        } else {
          runs[k] = ceres_search(*cm, scenarios, par, starts[k], o.stop, e->threads(), pf);
          // Re-score with the plain evaluator: the reported objective is the same number for every method.
          runs[k].f = e->evaluate(runs[k].x).objective;
        }
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  // Only the NLopt starts run side by side: a Ceres solve parallelizes inside its residuals.
  const bool parallel_starts =
      !cm && method.thread_safety != ThreadSafety::none && starts.size() > 1 && threads > 1;
  if (parallel_starts) {
    const auto serial_ev = std::make_shared<const Evaluator>(par, scenarios, obj, 1, rs);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(starts.size()); ++k) run_start(k, serial_ev);
  } else {
    for (std::size_t k = 0; k < starts.size(); ++k) {
      run_start(k, ev_shared);
      if (stop_requested) break;
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);

  const std::optional<std::size_t> best_k = best_run(runs);
  if (!best_k) throw std::runtime_error("the tuning was stopped before any evaluation");
  const RunResult& best = runs[*best_k];

  const FuzzySpec tuned_spec = par.to_spec(best.x);
  // Replica 0 is the nominal loop: its per-scenario metrics are what evaluate_spec gives.
  const Evaluation e_start = ev.evaluate_replicas(&*c.fuzzy);
  const Evaluation e_tuned = ev.evaluate_replicas(&tuned_spec);
  const std::vector<Metrics>& m_start = e_start.scenarios;
  const std::vector<Metrics>& m_tuned = e_tuned.scenarios;
  bool all_diverged = true;
  for (const auto& m : m_tuned) all_diverged &= m.diverged;

  Config tuned_cfg = c;
  tuned_cfg.fuzzy = tuned_spec;

  TuneResult r;
  r.tool_version = EHS_VERSION;
  r.complete = !stop_requested && !best.interrupted;
  r.method = o.method;
  r.seed = o.seed;
  r.threads = threads;
  r.starts = static_cast<int>(starts.size());
  r.stop = o.stop;
  r.config_file = c.file;
  r.config_hash = config_hash(c);
  r.config = to_json(tuned_cfg);
  const auto& tn = c.train;
  r.start = point_of(ev, m_start, tn);
  r.start.fuzzy = *c.fuzzy;
  r.tuned = point_of(ev, m_tuned, tn);
  r.tuned.all_diverged = all_diverged;
  const double mse_start = mean_metrics(m_start.data(), m_start.size()).mse;
  const double mse_tuned = mean_metrics(m_tuned.data(), m_tuned.size()).mse;
  r.tuned.improvement_vs_start = improvement(mse_start, mse_tuned);
  r.uncompensated = point_of(ev, ev.evaluate_spec(nullptr), tn);
  Evaluation e_ref;
  if (c.reference) {
    e_ref = ev.evaluate_replicas(&*c.reference);
    r.reference = point_of(ev, e_ref.scenarios, tn);
    r.reference->fuzzy = *c.reference;
    const double mse_ref = mean_metrics(e_ref.scenarios.data(), e_ref.scenarios.size()).mse;
    r.tuned.ratio_to_reference = mse_ref > 0 ? mse_tuned / mse_ref : 0.0;
  }
  if (rs.kv_relative.size() > 1) {
    // The objective the search minimized (the replicas' aggregate); the nominal one next to it.
    auto put = [](PointResult& p, const Evaluation& e) {
      p.objective_nominal = p.objective;
      p.objective = e.objective;
    };
    put(r.start, e_start);
    put(r.tuned, e_tuned);
    if (c.reference) put(*r.reference, e_ref);
  }
  r.replicas = ReplicaSummary{static_cast<int>(rs.kv_relative.size()), rs.aggregate, rs.kv_relative,
                              perturbed_of(e_tuned)};
  // Constraints: value and margin (limit - value) at the start, the tuned point and the reference,
  // measured as the search measured them (mean over the scenarios, aggregate over the replicas).
  {
    ConstraintSummary cs;
    cs.relative_tolerance = 1e-9;  // as the NLopt adapter accepts a point
    auto at = [&](const MetricConstraint& m, const Evaluation& e) {
      const double v = m.value(e, rs.aggregate);
      return ConstraintAt{v, m.limit - v, m.normalized(e, rs.aggregate) <= cs.relative_tolerance};
    };
    for (const auto& m : mcs) {
      const ConstraintLimit& l = limit_of(c.tuning, m);
      const ConstraintLimit::Basis basis =
          l.basis == ConstraintLimit::Basis::none ? ConstraintLimit::Basis::value : l.basis;
      ConstraintItem it{m.name(), m.limit, basis, basis == ConstraintLimit::Basis::value ? 1.0 : l.value,
                        at(m, e_start), at(m, e_tuned), std::nullopt};
      if (c.reference) it.reference = at(m, e_ref);
      cs.feasible &= it.tuned.holds;
      cs.items.push_back(it);
    }
    r.constraints = cs;
  }
  // Fresh perturbations: the tuned point (and the start and reference) on kv perturbations the
  // search never saw. Their median is the figure to quote for a chaotic loop.
  {
    FreshPerturbations f;
    f.count = kFreshPerturbations;
    f.kv_relative = fresh_perturbations(kFreshPerturbations, o.seed, rs.kv_relative);
    const Evaluator fev(par, scenarios, obj, threads, {f.kv_relative, rs.aggregate});
    f.tuned = perturbed_of(fev.evaluate_replicas(&tuned_spec));
    f.start = perturbed_of(fev.evaluate_replicas(&*c.fuzzy));
    const double tm = f.tuned.mse.median;
    if (c.reference) {
      f.reference = perturbed_of(fev.evaluate_replicas(&*c.reference));
      const double rm = f.reference->mse.median;
      if (std::isfinite(rm) && std::isfinite(tm) && rm > 0) f.tuned_ratio_to_reference = tm / rm;
    }
    if (std::isfinite(tm) && mse_tuned > 0) f.median_vs_nominal = tm / mse_tuned - 1.0;
    r.fresh_perturbations = f;
  }
  // Held-out scenarios: the same points on conditions the search never saw.
  if (!c.validation.empty()) {
    const Evaluator vev(par, validation_scenarios(c), obj, threads);
    const auto& vn = c.validation;
    ValidationSummary v{point_of(vev, vev.evaluate_spec(&*c.fuzzy), vn), point_of(vev, vev.evaluate_spec(&tuned_spec), vn),
                        point_of(vev, vev.evaluate_spec(nullptr), vn), std::nullopt, 0.0};
    if (c.reference) v.reference = point_of(vev, vev.evaluate_spec(&*c.reference), vn);
    // Generalization gap: held-out minus training objective of the tuned point.
    v.generalization_gap = v.tuned.objective - r.tuned.objective_nominal.value_or(r.tuned.objective);
    r.validation = v;
  }
  const auto names = par.names();
  for (std::size_t i = 0; i < par.dim(); ++i)
    r.parameters.push_back({names[i], par.lower()[i], par.upper()[i], par.start()[i], best.x[i]});
  for (std::size_t k = 0; k < runs.size(); ++k) {
    r.evaluations += runs[k].evaluations;
    if (!runs[k].x.empty()) r.per_start.push_back({k, runs[k].f, runs[k].evaluations, runs[k].stop_reason});
  }
  r.stop_reason = best.stop_reason;
  r.history = best.history;
  if (!horizons.empty())
    r.ceres_continuation = CeresContinuationSummary{c.tuning.ceres_first_horizon_s, c.tuning.ceres_horizon_factor,
                                                    stages[*best_k]};
  r.sensitivity = kv_sensitivity(c, par, obj, threads, tuned_spec);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ehs
