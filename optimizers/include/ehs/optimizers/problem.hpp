#pragma once
/// \file
/// The optimization problem concept (pagmo-style plain value type, without its boilerplate) and
/// the one type-erased form the adapters take.
///
/// A Problem has `dim()`, `lower()`, `upper()` and `fitness(x)`; it may add inequality
/// constraints c(x) <= 0 through `num_constraints()` and `constraints(x, c)`. Fitness must be
/// finite (the tuner maps divergence to a finite penalty before an optimizer sees it).

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ehs {

template <class P>
concept Problem = requires(const P& p, std::span<const double> x) {
  { p.dim() } -> std::convertible_to<std::size_t>;
  { p.lower() } -> std::convertible_to<std::vector<double>>;
  { p.upper() } -> std::convertible_to<std::vector<double>>;
  { p.fitness(x) } -> std::convertible_to<double>;
};

template <class P>
concept ConstrainedProblem = Problem<P> && requires(const P& p, std::span<const double> x, std::span<double> c) {
  { p.num_constraints() } -> std::convertible_to<std::size_t>;
  p.constraints(x, c);
};

/// A constrained problem whose objective and constraints come from one expensive evaluation
/// (a simulation): `fitness_and_constraints(x, c)` returns f(x) and writes c(x). It may declare
/// its constraints `required()`: an optimizer without native constraints must then honour them
/// some other way (the NLopt adapter wraps it in an augmented Lagrangian).
template <class P>
concept JointProblem = ConstrainedProblem<P> && requires(const P& p, std::span<const double> x, std::span<double> c) {
  { p.fitness_and_constraints(x, c) } -> std::convertible_to<double>;
  { p.required() } -> std::convertible_to<bool>;
};

/// Type-erased problem: what the compiled adapters take.
struct AnyProblem {
  std::vector<double> lower, upper;
  std::function<double(std::span<const double>)> fitness;
  std::size_t num_constraints = 0;
  std::function<void(std::span<const double>, std::span<double>)> constraints;
  /// Optional: f and c from one evaluation (the adapter caches c for the constraint callback).
  std::function<double(std::span<const double>, std::span<double>)> fitness_and_constraints;
  bool constraints_required = false;  ///< the constraints must hold for every method
  std::size_t dim() const { return lower.size(); }
};

/// The erased form owns a copy of `p` (shared by its callbacks), so it never outlives the
/// problem it calls: a problem made in a scope that has ended is still alive in its AnyProblem.
/// A call costs what it did by reference: one std::function call and one pointer dereference.
template <Problem P>
AnyProblem make_any(P p) {
  const auto sp = std::make_shared<const P>(std::move(p));
  AnyProblem a;
  a.lower = sp->lower();
  a.upper = sp->upper();
  a.fitness = [sp](std::span<const double> x) { return static_cast<double>(sp->fitness(x)); };
  if constexpr (ConstrainedProblem<P>) {
    a.num_constraints = sp->num_constraints();
    a.constraints = [sp](std::span<const double> x, std::span<double> c) { sp->constraints(x, c); };
  }
  if constexpr (JointProblem<P>) {
    a.fitness_and_constraints = [sp](std::span<const double> x, std::span<double> c) {
      return static_cast<double>(sp->fitness_and_constraints(x, c));
    };
    a.constraints_required = sp->required();
  }
  return a;
}

/// Stopping criteria shared by every method (0 = not used).
struct StopCriteria {
  int max_evals = 2000;
  double xtol_rel = 1e-6;
  double ftol_rel = 1e-9;
  double max_time_s = 0;
};

struct HistoryPoint {
  int evaluation;  ///< 1-based evaluation count when the best improved
  double best;     ///< best objective so far
};

/// Called after every evaluation with (evaluations so far, best so far); return false to stop.
using ProgressFn = std::function<bool(int, double)>;

struct RunResult {
  std::vector<double> x;  ///< best point found
  double f = 0;           ///< its objective
  int evaluations = 0;
  int iterations = 0;  ///< solver iterations (Ceres)
  std::string stop_reason;
  bool interrupted = false;  ///< stopped by the progress callback (e.g. SIGINT)
  bool feasible = true;      ///< x satisfies the constraints (else: the least infeasible point seen)
  double max_violation = 0;  ///< max(0, c_i(x)) over the constraints at x
  std::vector<HistoryPoint> history;
};

}  // namespace ehs
