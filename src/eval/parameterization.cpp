#include "ehs/eval/parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ehs {

namespace {

const char* group_key(Parameterization::Group g) {
  switch (g) {
    case Parameterization::Group::centers_e: return "centers_e";
    case Parameterization::Group::centers_de: return "centers_de";
    case Parameterization::Group::outputs: return "outputs";
  }
  return "";
}

bool is_odd(const std::vector<double>& v) {
  const std::size_t L = v.size();
  double scale = 0;
  for (double x : v) scale = std::max(scale, std::fabs(x));
  for (std::size_t k = 0; k < L; ++k)
    if (std::fabs(v[k] + v[L - 1 - k]) > 1e-12 * std::max(scale, 1e-300)) return false;
  return true;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

Parameterization::Parameterization(const FuzzySpec& start, const TuningSpec& t, const std::string& file)
    : base_(start) {
  auto fail = [&](Group g, const std::string& what) -> void {
    throw ConfigError(file + ": /fuzzy/" + group_key(g) + ": " + what);
  };
  auto add_centres = [&](Group g, const std::vector<double>& c, double bound_cfg) {
    Block b;
    b.group = g;
    b.odd = t.odd;
    b.size = c.size();
    const double outer = std::max(std::fabs(c.front()), std::fabs(c.back()));
    b.bound = bound_cfg > 0 ? bound_cfg : 4.0 * outer;
    if (outer > b.bound * (1 + 1e-12))
      fail(g, "outermost centre " + num(outer) + " lies beyond the tuning bound " + num(b.bound) +
                  " (expected /tuning/bounds/max_center_" + (g == Group::centers_e ? "e" : "de") + " >= " + num(outer) + ")");
    b.gap = t.min_gap_fraction * b.bound;
    b.offset = x0_.size();
    if (b.odd) {
      if (c.size() % 2 == 0)
        fail(g, "has " + std::to_string(c.size()) + " centres (expected an odd count for symmetry \"odd\", or /tuning/symmetry \"free\")");
      if (!is_odd(c)) fail(g, "is not odd-symmetric (expected c[N-1-k] = -c[k] for /tuning/symmetry \"odd\", or \"free\")");
      const std::size_t m = c.size() / 2;
      b.count = m;
      for (std::size_t k = 0; k < m; ++k) {
        const double g_k = c[m + 1 + k] - c[m + k];
        lower_.push_back(b.gap);
        upper_.push_back(b.bound - (m - 1) * b.gap);
        x0_.push_back(g_k);
      }
    } else {
      b.count = c.size();
      lower_.push_back(-b.bound);
      upper_.push_back(b.bound - (c.size() - 1) * b.gap);
      x0_.push_back(c[0]);
      for (std::size_t k = 1; k < c.size(); ++k) {
        lower_.push_back(b.gap);
        upper_.push_back(2.0 * b.bound - (c.size() - 2) * b.gap);
        x0_.push_back(c[k] - c[k - 1]);
      }
    }
    const std::string bound_key = std::string("/tuning/bounds/max_center_") + (g == Group::centers_e ? "e" : "de");
    for (std::size_t i = b.offset; i < x0_.size(); ++i) {
      if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i]))
        fail(g, "the tuning bound " + num(b.bound) + " overflows the search interval of free value " +
                    std::to_string(i - b.offset) + " (expected " + bound_key + " of sensible magnitude)");
      if (lower_[i] > upper_[i])
        fail(g, "has " + std::to_string(c.size()) + " centres, too many for the tuning bound " + num(b.bound) +
                    " with gaps of " + num(b.gap) + ": free value " + std::to_string(i - b.offset) + " would need " +
                    num(lower_[i]) + " <= x <= " + num(upper_[i]) + " (expected a larger " + bound_key +
                    " or a smaller /tuning/bounds/min_gap_fraction)");
    }
    for (std::size_t i = b.offset; i < x0_.size(); ++i)
      if (x0_[i] < lower_[i] * (1 - 1e-12) || x0_[i] > upper_[i] * (1 + 1e-12))
        fail(g, "start value " + num(x0_[i]) + " (free value " + std::to_string(i - b.offset) + ") is outside [" +
                    num(lower_[i]) + ", " + num(upper_[i]) +
                    "] (expected neighbouring centres at least min_gap_fraction*bound apart)");
    blocks_.push_back(b);
  };
  if (t.free_centers_e) add_centres(Group::centers_e, start.centers_e, t.max_center_e);
  if (t.free_centers_de) add_centres(Group::centers_de, start.centers_de, t.max_center_de);
  if (t.free_outputs) {
    Block b;
    b.group = Group::outputs;
    b.odd = t.odd;
    b.size = start.outputs.size();
    double dmax = 0;
    for (double d : start.outputs) dmax = std::max(dmax, std::fabs(d));
    b.bound = t.max_output > 0 ? t.max_output : 4.0 * dmax;
    if (!(b.bound > 0)) fail(Group::outputs, "are all 0 (expected /tuning/bounds/max_output > 0 to tune them)");
    if (dmax > b.bound * (1 + 1e-12))
      fail(Group::outputs, "largest |D| " + num(dmax) + " lies beyond /tuning/bounds/max_output " + num(b.bound));
    b.offset = x0_.size();
    if (b.odd) {
      if (!is_odd(start.outputs))
        fail(Group::outputs, "are not odd-symmetric (expected D[L-1-k] = -D[k] for /tuning/symmetry \"odd\", or \"free\")");
      const std::size_t L = b.size, h = L / 2;
      b.count = h;
      for (std::size_t k = 0; k < h; ++k) x0_.push_back(start.outputs[L - h + k]);
    } else {
      b.count = b.size;
      x0_.insert(x0_.end(), start.outputs.begin(), start.outputs.end());
    }
    if (!std::isfinite(b.bound))
      fail(Group::outputs, "give the tuning bound " + num(b.bound) + " (expected /tuning/bounds/max_output of sensible magnitude)");
    for (std::size_t k = 0; k < b.count; ++k) {
      lower_.push_back(-b.bound);
      upper_.push_back(b.bound);
    }
    blocks_.push_back(b);
  }
  if (blocks_.empty()) throw ConfigError(file + ": /tuning/free: selects nothing (expected at least one group)");
  // Clamp rounding residue of the start (e.g. increments of 0.04 - 0.0 computed as 0.0399999...).
  for (std::size_t i = 0; i < x0_.size(); ++i) x0_[i] = std::clamp(x0_[i], lower_[i], upper_[i]);
}

std::vector<std::string> Parameterization::names() const {
  std::vector<std::string> n;
  for (const Block& b : blocks_) {
    const std::string g = group_key(b.group);
    for (std::size_t k = 0; k < b.count; ++k) {
      if (b.group == Group::outputs) {
        n.push_back(g + "[" + std::to_string(b.odd ? b.size - b.count + k : k) + "]");
      } else if (b.odd) {
        const std::size_t m = b.size / 2;
        n.push_back(g + "[" + std::to_string(m + 1 + k) + "]-[" + std::to_string(m + k) + "]");
      } else {
        n.push_back(k == 0 ? g + "[0]" : g + "[" + std::to_string(k) + "]-[" + std::to_string(k - 1) + "]");
      }
    }
  }
  return n;
}

FuzzySpec Parameterization::to_spec(std::span<const double> x) const {
  FuzzySpec f = base_;
  apply(x.data(), f.centers_e, f.centers_de, f.outputs);
  return f;
}

std::vector<double> Parameterization::from_spec(const FuzzySpec& f) const {
  std::vector<double> x(dim());
  for (const Block& b : blocks_) {
    const std::vector<double>& v =
        b.group == Group::centers_e ? f.centers_e : (b.group == Group::centers_de ? f.centers_de : f.outputs);
    double* p = x.data() + b.offset;
    if (b.group == Group::outputs) {
      if (!b.odd) std::copy(v.begin(), v.end(), p);
      else
        for (std::size_t k = 0; k < b.count; ++k) p[k] = v[b.size - b.count + k];
    } else if (b.odd) {
      const std::size_t m = b.size / 2;
      for (std::size_t k = 0; k < b.count; ++k) p[k] = v[m + 1 + k] - v[m + k];
    } else {
      p[0] = v[0];
      for (std::size_t k = 1; k < b.size; ++k) p[k] = v[k] - v[k - 1];
    }
  }
  return x;
}

std::size_t Parameterization::num_constraints() const {
  std::size_t n = 0;
  for (const Block& b : blocks_)
    if (b.group != Group::outputs) n += b.odd ? 1 : 2;
  return n;
}

void Parameterization::constraints(std::span<const double> x, std::span<double> c) const {
  std::size_t i = 0;
  for (const Block& b : blocks_) {
    if (b.group == Group::outputs) continue;
    double acc = 0;
    if (b.odd) {
      for (std::size_t k = 0; k < b.count; ++k) acc += x[b.offset + k];
      c[i++] = acc - b.bound;  // outermost centre <= C
    } else {
      acc = x[b.offset];
      for (std::size_t k = 1; k < b.count; ++k) acc += x[b.offset + k];
      c[i++] = acc - b.bound;               // c_N <= C
      c[i++] = -x[b.offset] - b.bound;      // c_1 >= -C
    }
  }
}

}  // namespace ehs
