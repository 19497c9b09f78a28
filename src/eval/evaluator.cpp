#include "ehs/eval/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <omp.h>

#include "ehs/sim/lanes.hpp"

namespace ehs {

double scenario_cost(const Metrics& m, const ObjectiveSpec& o, double horizon_s) {
  if (m.diverged) {
    const double frac = std::clamp(m.diverged_at_s / horizon_s, 0.0, 1.0);
    return o.divergence_penalty * (2.0 - frac);
  }
  const double c = m.mse + o.w_chattering * m.chattering + o.w_effort * m.effort;
  return std::isfinite(c) ? c : 2.0 * o.divergence_penalty;
}

namespace {

/// Sum in order, divided by the count (the one mean of costs and of replicas).
double mean_of(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

double aggregate_costs(std::span<const double> costs, const ObjectiveSpec& o) {
  if (costs.empty()) return 0.0;
  switch (o.aggregate) {
    case Aggregate::mean: return mean_of(costs);
    case Aggregate::max: return *std::max_element(costs.begin(), costs.end());
    case Aggregate::cvar: {
      std::vector<double> v(costs.begin(), costs.end());
      std::sort(v.begin(), v.end(), std::greater<>());
      const auto k = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(o.cvar_alpha * v.size() - 1e-12)));
      double s = 0;
      for (std::size_t i = 0; i < k; ++i) s += v[i];
      return s / static_cast<double>(k);
    }
  }
  return 0.0;
}

int default_threads() { return std::max(1, omp_get_num_procs()); }

SimSpec perturb_kv(const SimSpec& spec, double rel) {
  SimSpec s = spec;
  s.plant.kv *= (1.0 + rel);
  s.model = NominalModel(s.plant);
  return s;
}

namespace {

double uniform_pm(std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  const std::uint64_t z = splitmix64(splitmix64(splitmix64(seed) ^ (0xD1B54A32D192ED03ULL * (stream + 1))) + i);
  return 2.0 * (static_cast<double>(z >> 11) / 9007199254740992.0) - 1.0;  // [-1, 1)
}

constexpr double kReplicaScale = 1e-9;

}  // namespace

std::vector<double> replica_perturbations(int k, std::uint64_t seed) {
  std::vector<double> v{0.0};
  for (int r = 1; r < k; ++r) v.push_back(kReplicaScale * uniform_pm(seed, 0, static_cast<std::uint64_t>(r)));
  return v;
}

std::vector<double> fresh_perturbations(int n, std::uint64_t seed, const std::vector<double>& used) {
  std::vector<double> v;
  for (std::uint64_t i = 0; static_cast<int>(v.size()) < n; ++i) {
    const double d = kReplicaScale * uniform_pm(seed, 1, i);
    if (d == 0.0 || std::find(used.begin(), used.end(), d) != used.end() || std::find(v.begin(), v.end(), d) != v.end())
      continue;
    v.push_back(d);
  }
  return v;
}

double aggregate_replicas(std::span<const double> v, ReplicaAggregate a) {
  if (v.empty()) return 0.0;
  switch (a) {
    case ReplicaAggregate::mean: return mean_of(v);
    case ReplicaAggregate::max: return *std::max_element(v.begin(), v.end());
    case ReplicaAggregate::median: {
      std::vector<double> w(v.begin(), v.end());
      std::sort(w.begin(), w.end());
      const std::size_t n = w.size();
      return n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
    }
  }
  return 0.0;
}

Evaluator::Evaluator(Parameterization par, std::vector<SimSpec> scenarios, ObjectiveSpec objective, int threads,
                     ReplicaSpec replicas)
    : par_(std::move(par)), scenarios_(std::move(scenarios)), objective_(objective),
      threads_(threads > 0 ? threads : default_threads()), replicas_(std::move(replicas)) {
  if (replicas_.kv_relative.empty()) replicas_.kv_relative = {0.0};
  // Tables are 2 MB per scenario of the default horizon: worth it for the repeated runs of a
  // tuning, capped so that sweeps over thousands of scenarios do not hold gigabytes.
  // A spec that already carries tables (a sweep shares the nominal's among the samples that do
  // not change them) keeps them.
  if (scenarios_.size() <= 64)
    for (auto& s : scenarios_)
      if (!s.tables) s.tables = make_tables(s);
  if (replicas_.kv_relative.size() > 1 || replicas_.kv_relative[0] != 0.0)
    for (double d : replicas_.kv_relative)
      for (const auto& s : scenarios_) runs_.push_back(d == 0.0 ? s : perturb_kv(s, d));
}

Metrics Evaluator::simulate_one(std::span<const double> x, std::size_t scenario) const {
  const FuzzySpec f = par_.to_spec(x);
  const TskCompensator<double> comp = f.make();
  return simulate_metrics(scenarios_[scenario], &comp);
}

double Evaluator::objective_of(std::span<const Metrics> per_scenario) const {
  std::vector<double> costs(per_scenario.size());
  for (std::size_t s = 0; s < per_scenario.size(); ++s)
    costs[s] = scenario_cost(per_scenario[s], objective_, scenarios_[s].sim.horizon_s);
  return aggregate_costs(costs, objective_);
}

namespace {

/// Runs `n` (spec, compensator) tasks in lane batches across threads; task i writes out[i].
/// Batches hold ceil(n / threads) tasks (at most kMaxLanes) so that every thread gets work.
/// `variant` (not null): every task with a compensator runs it in that precision, on the scalar
/// simulator (the lanes evaluate in double only).
void run_tasks(std::size_t n, int threads, bool lanes_ok, const std::function<const SimSpec*(std::size_t)>& spec_of,
               const std::function<const TskCompensator<double>*(std::size_t)>& comp_of, Metrics* out,
               const CompensatorVariant* variant = nullptr) {
  if (variant) {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (n > 1)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
      out[i] = comp_of(i) ? simulate_metrics(*spec_of(i), *variant) : simulate_metrics(*spec_of(i), nullptr);
    return;
  }
  if (!lanes_ok) {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (n > 1)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) out[i] = simulate_metrics(*spec_of(i), comp_of(i));
    return;
  }
  const std::size_t per = std::clamp<std::size_t>((n + threads - 1) / std::max(threads, 1), 1, kMaxLanes);
  const std::size_t chunks = (n + per - 1) / per;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (chunks > 1)
  for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(chunks); ++c) {
    const std::size_t lo = static_cast<std::size_t>(c) * per, hi = std::min(n, lo + per);
    const SimSpec* specs[kMaxLanes];
    const TskCompensator<double>* comps[kMaxLanes];
    for (std::size_t i = lo; i < hi; ++i) {
      specs[i - lo] = spec_of(i);
      comps[i - lo] = comp_of(i);
    }
    simulate_lanes(specs, comps, out + lo, static_cast<int>(hi - lo));
  }
}

}  // namespace

bool Evaluator::lanes_ok() const {
  for (const auto& s : scenarios_)
    if (!lane_compatible(scenarios_.front(), s)) return false;
  return true;
}

std::vector<Evaluation> Evaluator::evaluate_comps(const std::vector<const TskCompensator<double>*>& comps,
                                                  const CompensatorVariant* variant) const {
  const std::vector<SimSpec>& runs = runs_.empty() ? scenarios_ : runs_;
  const std::size_t S = scenarios_.size(), R = runs.size(), K = R / S, n = comps.size() * R;
  std::vector<Metrics> all(n);
  run_tasks(
      n, threads_, lanes_ok(), [&](std::size_t i) { return &runs[i % R]; }, [&](std::size_t i) { return comps[i / R]; },
      all.data(), variant);
  std::vector<Evaluation> out(comps.size());
  for (std::size_t c = 0; c < comps.size(); ++c) {
    Evaluation& e = out[c];
    const Metrics* base = all.data() + c * R;
    e.scenarios.assign(base, base + S);
    for (std::size_t r = 0; r < K; ++r) {
      const std::span<const Metrics> per(base + r * S, S);
      for (const Metrics& m : per) e.any_diverged |= m.diverged;
      e.replica_objectives.push_back(objective_of(per));
      e.replica_metrics.push_back(mean_metrics(per.data(), per.size()));
    }
    // One replica: exactly the nominal objective (no aggregation step at all).
    e.objective = K == 1 ? e.replica_objectives[0] : aggregate_replicas(e.replica_objectives, replicas_.aggregate);
  }
  return out;
}

std::vector<Evaluation> Evaluator::evaluate(const std::vector<std::vector<double>>& xs) const {
  // Compensators are built once per candidate, before the parallel region, and only read there.
  std::vector<TskCompensator<double>> comps;
  comps.reserve(xs.size());
  for (const auto& x : xs) comps.push_back(par_.to_spec(x).make());
  std::vector<const TskCompensator<double>*> ptrs;
  for (const auto& c : comps) ptrs.push_back(&c);
  return evaluate_comps(ptrs);
}

Evaluation Evaluator::evaluate_replicas(const FuzzySpec* f) const {
  const TskCompensator<double> comp = f ? f->make() : TskCompensator<double>();
  if (f && f->precision != Precision::f64) {
    const CompensatorVariant v = f->make_variant();
    return evaluate_comps({&comp}, &v).front();
  }
  return evaluate_comps({f ? &comp : nullptr}).front();
}

Evaluation Evaluator::evaluate(std::span<const double> x) const {
  return evaluate(std::vector<std::vector<double>>{std::vector<double>(x.begin(), x.end())}).front();
}

std::vector<Metrics> Evaluator::evaluate_spec(const FuzzySpec* f) const {
  std::vector<Metrics> out(scenarios_.size());
  const TskCompensator<double> comp = f ? f->make() : TskCompensator<double>();
  const bool reduced = f && f->precision != Precision::f64;
  const CompensatorVariant v = reduced ? f->make_variant() : CompensatorVariant();
  run_tasks(
      scenarios_.size(), threads_, lanes_ok(), [&](std::size_t s) { return &scenarios_[s]; },
      [&](std::size_t) { return f ? &comp : nullptr; }, out.data(), reduced ? &v : nullptr);
  return out;
}

}  // namespace ehs
