#pragma once
/// \file
/// Maps a flat vector of free values x onto a fuzzy section (centres and rule outputs), so that
/// every x inside the box bounds gives strictly increasing centres (ordering by construction).
///
/// Centres are parameterized by positive increments with a lower bound (the minimum gap):
///   odd symmetry (N odd, centre 0 fixed):  c_{m+k} = g_1 + ... + g_k,  c_{m-k} = -c_{m+k}
///   free:                                   c_0 = x_0,  c_k = c_{k-1} + g_k
/// with g_k in [gap, C - (n_inc - 1)*gap], gap = min_gap_fraction*C, C the outermost-centre bound.
/// A single increment can reach the bound, several together can exceed it: the outermost-centre
/// bound itself is an inequality constraint (sum of increments <= C), enforced by COBYLA/ISRES
/// when `order_constraints` is on.
/// Outputs: odd symmetry keeps v[L-1-k] = -v[k] (a row-major grid table reversed is the point
/// reflection (i, j) -> (N_e-1-i, N_de-1-j), so one rule serves vectors and tables), the middle
/// value 0 when L is odd; free leaves all L values free. Bounds [-Dmax, Dmax].

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"

namespace ehs {

class Parameterization {
 public:
  enum class Group { centers_e, centers_de, outputs };
  /// One group's slice of x.
  struct Block {
    Group group;
    bool odd = false;
    std::size_t offset = 0, count = 0;  ///< slice of x
    std::size_t size = 0;               ///< length of the target vector (N or L)
    double bound = 0;                   ///< C (centres) or Dmax (outputs)
    double gap = 0;                     ///< minimum centre gap
  };

  /// Builds the parameterization of `start` under `t`; throws ConfigError naming `file`'s
  /// JSON path when the start does not fit (not odd-symmetric, outside the bounds, ...).
  Parameterization(const FuzzySpec& start, const TuningSpec& t, const std::string& file);

  /// No free values (for evaluating fixed fuzzy sections through an Evaluator).
  static Parameterization none() { return Parameterization(); }

  std::size_t dim() const { return lower_.size(); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  const std::vector<double>& start() const { return x0_; }
  const std::vector<Block>& blocks() const { return blocks_; }
  const FuzzySpec& base() const { return base_; }
  /// Names of the free values ("centers_e[4]-[3]" for an increment, "outputs[6]" for a value).
  std::vector<std::string> names() const;

  /// Writes the vectors a compensator needs (sizes preset by the caller from base()).
  template <class T>
  void apply(const T* x, std::vector<T>& ce, std::vector<T>& cde, std::vector<T>& out) const {
    for (const Block& b : blocks_) {
      std::vector<T>& v = b.group == Group::centers_e ? ce : (b.group == Group::centers_de ? cde : out);
      const T* p = x + b.offset;
      if (b.group == Group::outputs) {
        if (!b.odd) {
          for (std::size_t i = 0; i < b.size; ++i) v[i] = p[i];
        } else {
          const std::size_t L = b.size, h = L / 2;
          if (L % 2) v[h] = T(0.0);
          for (std::size_t k = 0; k < h; ++k) {
            v[L - h + k] = p[k];
            v[h - 1 - k] = -p[k];
          }
        }
      } else if (b.odd) {
        const std::size_t m = b.size / 2;
        v[m] = T(0.0);
        T acc(0.0);
        for (std::size_t k = 0; k < b.count; ++k) {
          acc = acc + p[k];
          v[m + 1 + k] = acc;
          v[m - 1 - k] = -acc;
        }
      } else {
        T acc = p[0];
        v[0] = acc;
        for (std::size_t k = 1; k < b.size; ++k) {
          acc = acc + p[k];
          v[k] = acc;
        }
      }
    }
  }

  /// The fuzzy section for x (a copy of base() with the free values in place).
  FuzzySpec to_spec(std::span<const double> x) const;
  /// The x that reproduces `f` (inverse of to_spec on the free values).
  std::vector<double> from_spec(const FuzzySpec& f) const;
  /// Outermost-centre constraints c(x) <= 0, one per centre block (for COBYLA/ISRES).
  std::size_t num_constraints() const;
  void constraints(std::span<const double> x, std::span<double> c) const;

 private:
  Parameterization() = default;
  FuzzySpec base_;
  std::vector<Block> blocks_;
  std::vector<double> lower_, upper_, x0_;
};

}  // namespace ehs
