#include "ehs/tune/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "ehs/core/format.hpp"
#include "ehs/core/hash.hpp"
#include "ehs/optimizers/ceres_adapter.hpp"
#include "ehs/optimizers/nlopt_adapter.hpp"
#include "ehs/plant/plant.hpp"
#include "ehs/tune/residuals.hpp"

namespace ehs {

namespace {

struct CeresMethod {
  const char* name;
  const char* summary;
  bool dogleg;
  CeresJacobian jac;
};
const CeresMethod kCeresMethods[] = {
    {"ceres-lm", "Ceres Levenberg-Marquardt on the trajectory residuals, autodiff Jacobian through the closed loop", false,
     CeresJacobian::autodiff},
    {"ceres-dogleg", "Ceres dogleg trust region on the trajectory residuals, autodiff Jacobian", true,
     CeresJacobian::autodiff},
    {"ceres-lm-numeric", "Ceres Levenberg-Marquardt with parallel central-difference Jacobians", false,
     CeresJacobian::numeric},
};
const CeresMethod* find_ceres(const std::string& n) {
  for (const auto& m : kCeresMethods)
    if (n == m.name) return &m;
  return nullptr;
}

nlohmann::json point_json(const Evaluator& ev, const std::vector<Metrics>& ms, const std::vector<NamedSpec>& names) {
  nlohmann::json j;
  const double obj = ev.objective_of(ms);
  j["objective"] = std::isfinite(obj) ? nlohmann::json(obj) : nlohmann::json(nullptr);
  j["metrics"] = to_json(mean_metrics(ms.data(), ms.size()));  // mean over the scenarios
  if (ms.size() > 1) {
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t s = 0; s < ms.size(); ++s)
      per.push_back({{"name", s < names.size() ? names[s].name : "scenario" + std::to_string(s)}, {"metrics", to_json(ms[s])}});
    j["scenarios"] = per;
  }
  return j;
}

double improvement(double base, double v) { return base > 0 ? 1.0 - v / base : 0.0; }

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// median, min, max and the values of one metric over the replicas of an evaluation.
nlohmann::json spread_json(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  nlohmann::json vals = nlohmann::json::array();
  for (double x : v) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    vals.push_back(finite_or_null(x));
  }
  return {{"median", finite_or_null(aggregate_replicas(v, ReplicaAggregate::median))},
          {"min", finite_or_null(lo)}, {"max", finite_or_null(hi)}, {"values", vals}};
}

/// A point on the fresh perturbations: objective, mse, chattering, effort, max |e| over them.
nlohmann::json fresh_json(const Evaluation& e) {
  std::vector<double> mse, ch, ef, me;
  for (const Metrics& m : e.replica_metrics) {
    mse.push_back(m.diverged ? INFINITY : m.mse);
    ch.push_back(m.chattering);
    ef.push_back(m.effort);
    me.push_back(m.max_abs_e);
  }
  return {{"objective", spread_json(e.replica_objectives)}, {"mse", spread_json(mse)}, {"chattering", spread_json(ch)},
          {"effort", spread_json(ef)}, {"max_abs_e", spread_json(me)}, {"any_diverged", e.any_diverged}};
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

std::vector<MethodInfo> all_methods() {
  std::vector<MethodInfo> v;
  for (const auto& m : nlopt_methods()) v.push_back({m.name, std::string("NLopt ") + m.summary});
  for (const auto& m : kCeresMethods) v.push_back({m.name, m.summary});
  return v;
}

bool is_method(const std::string& name) { return find_nlopt_method(name) || find_ceres(name); }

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
  obj.aggregate = c.scenarios.aggregate == "max" ? Aggregate::max
                  : c.scenarios.aggregate == "cvar" ? Aggregate::cvar
                                                    : Aggregate::mean;
  obj.cvar_alpha = c.scenarios.cvar_alpha;
  return obj;
}

std::string config_hash(const Config& c) {
  const std::uint64_t h = fnv1a64(to_json(c).dump());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::vector<double>> start_points(const std::vector<double>& x0, const std::vector<double>& lo,
                                              const std::vector<double>& hi, int starts, std::uint64_t seed) {
  std::vector<std::vector<double>> pts{x0};
  for (int k = 1; k < starts; ++k) {
    std::vector<double> x(x0.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::uint64_t z = splitmix64(splitmix64(seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(k))) + i);
      const double u = static_cast<double>(z >> 11) / 9007199254740992.0;
      x[i] = lo[i] + u * (hi[i] - lo[i]);
    }
    pts.push_back(std::move(x));
  }
  return pts;
}

void check_tunable(const Config& c, const std::string& method) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: missing (expected a fuzzy section to start the tuning from)");
  const bool ceres = find_ceres(method) != nullptr;
  if (!ceres && !find_nlopt_method(method))
    throw ConfigError("--method: \"" + method + "\" is not a method (expected one of `ehstune methods`)");
  if (ceres && c.tuning.w_chattering > 0)
    throw ConfigError(c.file + ": /tuning/w_chattering: is not a least-squares term (expected 0 with " + method +
                      "; use an NLopt method to trade chattering)");
  if (ceres && c.tuning.w_effort > 0)
    throw ConfigError(c.file + ": /tuning/w_effort: is not supported by " + method + " (expected 0; use an NLopt method)");
  if (ceres && c.scenarios.aggregate != "mean")
    throw ConfigError(c.file + ": /scenarios/aggregate: is \"" + c.scenarios.aggregate + "\" (expected \"mean\" with " +
                      method + ": least squares minimizes the mean MSE)");
  if (ceres && c.tuning.has_constraints())
    throw ConfigError(c.file + ": /tuning/constraints: are not supported by " + method +
                      " (expected no constraints with a Ceres method; use cobyla, isres or another NLopt method)");
  if (ceres && c.tuning.replicas != 1)
    throw ConfigError(c.file + ": /tuning/replicas: is " + std::to_string(c.tuning.replicas) + ", not supported by " +
                      method + " (expected 1 with a Ceres method; use an NLopt method)");
  const Parameterization par(*c.fuzzy, c.tuning, c.file);  // bounds and gaps
  (void)par;
}

namespace {

/// tuning.continuation = N: the chattering limit L is reached through N-1 constrained searches at
/// levels evenly spaced above the uncompensated loop's chattering c0 (c0 + (L-c0)*i/(N-1),
/// i = 1..N-1, the last one L itself), the first from the start set with its outputs at 0 (the
/// uncompensated loop, feasible at every level), each next one from the previous result. One
/// constrained search from the start set stays in the basin of the start's switching pattern;
/// climbing from the smooth loop finds far better compensators (results/deploy/README.md).
nlohmann::json tune_continuation(const Config& c, const TuneOptions& o) {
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
  nlohmann::json steps = nlohmann::json::array();
  long evals = 0;
  nlohmann::json doc;
  for (int i = 1; i < n; ++i) {
    const bool last = i == n - 1;
    Config ci = base;
    if (!last) ci.tuning.chattering_max = {ConstraintLimit::Basis::value, c0 + (limit - c0) * i / (n - 1)};
    TuneOptions oi = o;
    oi.warm_start = from;
    doc = tune(ci, oi);
    evals += doc["evaluations"].get<long>();
    steps.push_back({{"level", last ? limit : c0 + (limit - c0) * i / (n - 1)},
                     {"mse", doc["tuned"]["metrics"]["mse"]}, {"chattering", doc["tuned"]["metrics"]["chattering"]},
                     {"feasible", doc["feasible"]}, {"evaluations", doc["evaluations"]}});
    if (!doc["complete"].get<bool>()) break;
    if (doc["feasible"].get<bool>()) from = *parse_config(doc, c.file).fuzzy;
  }
  doc["config"]["tuning"]["continuation"] = n;  // the config as given
  doc["config_hash"] = config_hash(c);
  doc["continuation"] = {{"levels", n}, {"uncompensated_chattering", c0}, {"steps", steps}};
  doc["evaluations"] = evals;
  doc["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return doc;
}

}  // namespace

nlohmann::json tune(const Config& c, const TuneOptions& o) {
  check_tunable(c, o.method);
  if (c.tuning.continuation > 0 && !o.warm_start) return tune_continuation(c, o);
  const NloptMethod* nm = find_nlopt_method(o.method);
  const CeresMethod* cm = find_ceres(o.method);
  const int threads = o.threads > 0 ? o.threads : default_threads();
  const auto t0 = std::chrono::steady_clock::now();

  Parameterization par(*c.fuzzy, c.tuning, c.file);
  const ObjectiveSpec obj = objective_spec(c);
  const std::vector<SimSpec> scenarios = training_scenarios(c);
  const ReplicaSpec rs = replica_spec(c, o.seed);
  const Evaluator ev(par, scenarios, obj, threads, rs);
  const std::vector<MetricConstraint> mcs = resolve_constraints(c, ev);
  const bool use_constraints = c.tuning.order_constraints || !mcs.empty();
  const auto starts = start_points(o.warm_start ? par.from_spec(*o.warm_start) : par.start(), par.lower(), par.upper(),
                                   std::max(1, o.starts), o.seed);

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
  std::vector<std::exception_ptr> errors(starts.size());
  auto run_start = [&](std::size_t k, const Evaluator& e) {
    try {
      int last = 0;
      ProgressFn pf = [&](int evals, double best) {
        const int d = evals - last;
        last = evals;
        return combined(d, best);
      };
      const std::uint64_t seed_k = o.seed + static_cast<std::uint64_t>(k);
      if (nm) {
        const TuningProblem prob(e, c.tuning.order_constraints, mcs);
        runs[k] = nlopt_minimize(make_any(prob), o.method, starts[k], o.stop, seed_k, use_constraints, pf);
      } else {
        std::vector<std::shared_ptr<const ScenarioResiduals>> blocks;
        const double S = static_cast<double>(scenarios.size());
        for (const auto& s : scenarios) {
          const std::size_t n = window_samples(s);
          blocks.push_back(std::make_shared<const ScenarioResiduals>(
              ScenarioResiduals{s, par, 1.0 / std::sqrt(static_cast<double>(n) * S), n}));
        }
        CeresOptions co;
        co.dogleg = cm->dogleg;
        co.jacobian = cm->jac;
        co.threads = e.threads();
        co.max_iterations = std::max(1, o.stop.max_evals / 10);
        co.max_time_s = o.stop.max_time_s;
        if (o.stop.ftol_rel > 0) co.function_tolerance = o.stop.ftol_rel;
        // Ceres stops as soon as a projected step vanishes at a bound, which on this non-smooth
        // objective happens early; a fresh solve from where it stopped (trust region reset)
        // keeps going while it still improves, within the iteration budget.
        RunResult acc;
        std::vector<double> x = starts[k];
        int iterations_left = co.max_iterations;
        for (int round = 0; round < 50 && iterations_left > 0; ++round) {
          co.max_iterations = iterations_left;
          std::string report;
          RunResult r = ceres_minimize(blocks, par.lower(), par.upper(), x, co, pf, &report);
          if (std::getenv("EHS_CERES_REPORT")) std::fprintf(stderr, "%s\n", report.c_str());  // diagnostics
          iterations_left -= std::max(1, r.iterations);
          for (auto h : r.history) {
            h.evaluation += acc.evaluations;
            if (acc.history.empty() || h.best < acc.history.back().best) acc.history.push_back(h);
          }
          acc.evaluations += r.evaluations;
          acc.stop_reason = r.stop_reason;
          acc.interrupted = r.interrupted;
          const bool improved = acc.x.empty() || r.f < acc.f * (1.0 - 1e-4);
          if (acc.x.empty() || r.f < acc.f) {
            acc.x = r.x;
            acc.f = r.f;
          }
          x = acc.x;
          if (!improved || r.interrupted) break;
        }
        runs[k] = std::move(acc);
        // Re-score with the plain evaluator: the reported objective is the same number for every method.
        runs[k].f = e.evaluate(runs[k].x).objective;
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  const bool parallel_starts = nm && nm->reentrant && starts.size() > 1 && threads > 1;
  if (parallel_starts) {
    const Evaluator serial_ev(par, scenarios, obj, 1, rs);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(starts.size()); ++k) run_start(k, serial_ev);
  } else {
    for (std::size_t k = 0; k < starts.size(); ++k) {
      run_start(k, ev);
      if (stop_requested) break;
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);

  // Best start (ties: lowest index), fixed order: feasible before infeasible, then the objective
  // (infeasible ones: the least violation).
  std::size_t best_k = 0;
  bool any = false;
  auto better = [](const RunResult& a, const RunResult& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (!a.feasible && a.max_violation != b.max_violation) return a.max_violation < b.max_violation;
    return a.f < b.f;
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].x.empty()) continue;
    if (!any || better(runs[k], runs[best_k])) best_k = k;
    any = true;
  }
  if (!any) throw std::runtime_error("the tuning was stopped before any evaluation");
  const RunResult& best = runs[best_k];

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

  nlohmann::json doc;
  doc["tool"] = {{"name", "ehstune"}, {"version", EHS_VERSION}};
  doc["complete"] = !stop_requested && !best.interrupted;
  doc["method"] = o.method;
  doc["seed"] = o.seed;
  doc["threads"] = threads;
  doc["starts"] = static_cast<int>(starts.size());
  doc["stop_criteria"] = {{"max_evals", o.stop.max_evals}, {"xtol_rel", o.stop.xtol_rel},
                          {"ftol_rel", o.stop.ftol_rel}, {"max_time_s", o.stop.max_time_s}};
  doc["config_file"] = c.file;
  doc["config_hash"] = config_hash(c);
  doc["config"] = to_json(tuned_cfg);
  const auto& tn = c.train;
  doc["start"] = point_json(ev, m_start, tn);
  doc["tuned"] = point_json(ev, m_tuned, tn);
  doc["tuned"]["all_diverged"] = all_diverged;
  const double mse_start = mean_metrics(m_start.data(), m_start.size()).mse;
  const double mse_tuned = mean_metrics(m_tuned.data(), m_tuned.size()).mse;
  doc["tuned"]["improvement_vs_start"] = improvement(mse_start, mse_tuned);
  const std::vector<Metrics> m_none = ev.evaluate_spec(nullptr);
  doc["uncompensated"] = point_json(ev, m_none, tn);
  std::vector<Metrics> m_ref;
  Evaluation e_ref;
  if (c.reference) {
    e_ref = ev.evaluate_replicas(&*c.reference);
    m_ref = e_ref.scenarios;
    doc["reference"] = point_json(ev, m_ref, tn);
    doc["reference"]["fuzzy"] = to_json(*c.reference);
    const double mse_ref = mean_metrics(m_ref.data(), m_ref.size()).mse;
    doc["tuned"]["ratio_to_reference"] = mse_ref > 0 ? mse_tuned / mse_ref : 0.0;
  }
  const bool replicated = rs.kv_relative.size() > 1;
  if (replicated) {
    // The objective the search minimized (the replicas' aggregate); the nominal one next to it.
    auto put = [&](const char* key, const Evaluation& e) {
      doc[key]["objective_nominal"] = doc[key]["objective"];
      doc[key]["objective"] = finite_or_null(e.objective);
    };
    put("start", e_start);
    put("tuned", e_tuned);
    if (c.reference) put("reference", e_ref);
  }
  doc["replicas"] = {{"count", static_cast<int>(rs.kv_relative.size())}, {"aggregate", name_of(rs.aggregate)},
                     {"kv_relative", rs.kv_relative}, {"tuned", fresh_json(e_tuned)}};
  // Constraints: value and margin (limit - value) at the start, the tuned point and the reference,
  // measured as the search measured them (mean over the scenarios, aggregate over the replicas).
  bool feasible = true;
  {
    constexpr double kTol = 1e-9;  // relative, as the NLopt adapter accepts a point
    nlohmann::json items = nlohmann::json::array();
    auto at = [&](const MetricConstraint& m, const Evaluation& e) {
      const double v = m.value(e, rs.aggregate);
      return nlohmann::json{{"value", finite_or_null(v)}, {"margin", finite_or_null(m.limit - v)},
                            {"holds", m.normalized(e, rs.aggregate) <= kTol}};
    };
    for (const auto& m : mcs) {
      nlohmann::json it = {{"name", m.name()}, {"limit", m.limit}, {"start", at(m, e_start)}, {"tuned", at(m, e_tuned)}};
      if (c.reference) it["reference"] = at(m, e_ref);
      const ConstraintLimit& l = m.metric == MetricConstraint::Metric::chattering ? c.tuning.chattering_max
                                 : m.metric == MetricConstraint::Metric::effort   ? c.tuning.effort_max
                                                                                  : c.tuning.max_abs_e_max;
      it["basis"] = l.basis == ConstraintLimit::Basis::reference ? "reference"
                    : l.basis == ConstraintLimit::Basis::start   ? "start"
                                                                 : "value";
      it["factor"] = l.basis == ConstraintLimit::Basis::value ? 1.0 : l.value;
      feasible &= it["tuned"]["holds"].get<bool>();
      items.push_back(it);
    }
    doc["constraints"] = {{"feasible", feasible}, {"relative_tolerance", kTol}, {"items", items}};
    doc["feasible"] = feasible;
  }
  // Fresh perturbations: the tuned point (and the start and reference) on kv perturbations the
  // search never saw. Their median is the figure to quote for a chaotic loop.
  {
    const std::vector<double> fresh = fresh_perturbations(kFreshPerturbations, o.seed, rs.kv_relative);
    const Evaluator fev(par, scenarios, obj, threads, {fresh, rs.aggregate});
    nlohmann::json f = {{"count", kFreshPerturbations}, {"kv_relative", fresh}};
    f["tuned"] = fresh_json(fev.evaluate_replicas(&tuned_spec));
    f["start"] = fresh_json(fev.evaluate_replicas(&*c.fuzzy));
    if (c.reference) {
      f["reference"] = fresh_json(fev.evaluate_replicas(&*c.reference));
      const auto& rm = f["reference"]["mse"]["median"];
      const auto& tm = f["tuned"]["mse"]["median"];
      if (rm.is_number() && tm.is_number() && rm.get<double>() > 0)
        f["tuned_ratio_to_reference"] = tm.get<double>() / rm.get<double>();
    }
    const auto& tm = f["tuned"]["mse"]["median"];
    if (tm.is_number() && mse_tuned > 0) f["median_vs_nominal"] = tm.get<double>() / mse_tuned - 1.0;
    doc["fresh_perturbations"] = f;
  }
  // Held-out scenarios: the same points on conditions the search never saw.
  if (!c.validation.empty()) {
    const Evaluator vev(par, validation_scenarios(c), obj, threads);
    const auto& vn = c.validation;
    nlohmann::json v;
    v["start"] = point_json(vev, vev.evaluate_spec(&*c.fuzzy), vn);
    v["tuned"] = point_json(vev, vev.evaluate_spec(&tuned_spec), vn);
    v["uncompensated"] = point_json(vev, vev.evaluate_spec(nullptr), vn);
    if (c.reference) v["reference"] = point_json(vev, vev.evaluate_spec(&*c.reference), vn);
    // Generalization gap: held-out minus training objective of the tuned point.
    const auto& train_obj = doc["tuned"].contains("objective_nominal") ? doc["tuned"]["objective_nominal"] : doc["tuned"]["objective"];
    v["generalization_gap"] = v["tuned"]["objective"].get<double>() - train_obj.get<double>();
    doc["validation"] = v;
  }
  // Parameters: names, bounds, values.
  {
    nlohmann::json p = nlohmann::json::array();
    const auto names = par.names();
    for (std::size_t i = 0; i < par.dim(); ++i)
      p.push_back({{"name", names[i]}, {"lower", par.lower()[i]}, {"upper", par.upper()[i]},
                   {"start", par.start()[i]}, {"tuned", best.x[i]}});
    doc["parameters"] = p;
  }
  long evals = 0;
  nlohmann::json per_start = nlohmann::json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    evals += runs[k].evaluations;
    if (runs[k].x.empty()) continue;
    per_start.push_back({{"start", k}, {"objective", runs[k].f}, {"evaluations", runs[k].evaluations},
                         {"stop_reason", runs[k].stop_reason}});
  }
  doc["evaluations"] = evals;
  doc["per_start"] = per_start;
  doc["stop_reason"] = best.stop_reason;
  {
    nlohmann::json h = nlohmann::json::array();
    for (const auto& hp : best.history) h.push_back({hp.evaluation, hp.best});
    doc["history"] = h;  // best-so-far of the winning start: [evaluation, objective]
  }
  // Sensitivity: the tuned point under 8 perturbations of kv by up to 1e-9 relative.
  {
    std::vector<SimSpec> perturbed;
    nlohmann::json rel = nlohmann::json::array();
    for (int i = 0; i < 8; ++i) {
      const double d = 1e-9 * (static_cast<double>(i) - 3.5) / 3.5;
      SimSpec s = c.spec;
      s.plant.kv *= (1.0 + d);
      s.model = NominalModel(s.plant);
      perturbed.push_back(s);
      rel.push_back(d);
    }
    const Evaluator pe(par, perturbed, obj, threads);
    const auto ms = pe.evaluate_spec(&tuned_spec);
    const TskCompensator<double> tc = tuned_spec.make();
    const double mse_nominal = simulate_metrics(c.spec, &tc).mse;
    double lo = INFINITY, hi = -INFINITY;
    nlohmann::json v = nlohmann::json::array();
    for (const auto& m : ms) {
      lo = std::min(lo, m.mse);
      hi = std::max(hi, m.mse);
      v.push_back(m.mse);
    }
    doc["sensitivity"] = {{"parameter", "kv"}, {"relative_perturbations", rel}, {"mse", v},
                          {"mse_min", lo}, {"mse_max", hi},
                          {"mse_nominal", mse_nominal},
                          {"relative_spread", mse_nominal > 0 ? (hi - lo) / mse_nominal : 0.0}};
  }
  doc["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return doc;
}

}  // namespace ehs
