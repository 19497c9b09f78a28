#pragma once
/// \file
/// Private to src/report: the C text of the TSK activation (the at most two active sets of one
/// input and their memberships, activate() of fuzzy/tsk.hpp) that the double export
/// (export_c.cpp) and the float variant (export_c_precision.cpp) both emit, in either type.

#include <string>

namespace ehs::c_text {

/// The activation's C code for the floating type `real` with its literals `one` and `zero`
/// ("double", "1.0", "0.0" or "float", "1.0f", "0.0f").
inline std::string activation(const std::string& real, const std::string& one, const std::string& zero) {
  std::string t = R"(typedef struct {
  int lo, count;
  @R@ mu_lo, mu_hi;
} ehs_activation;

/* The (at most two) active sets of one input: lo and lo + 1 with memberships mu_lo, mu_hi. */
static ehs_activation ehs_activate(const @R@ *c, int n, @R@ x) {
  ehs_activation a;
  int lo = 0, hi = n - 1;
  @R@ width;
  a.lo = 0;
  a.count = 1;
  a.mu_lo = @ONE@;
  a.mu_hi = @ZERO@;
  if (n == 1 || !(x > c[0])) return a; /* left shoulder (or NaN) */
  if (x >= c[n - 1]) {
    a.lo = n - 1;
    return a; /* right shoulder */
  }
  while (hi - lo > 1) { /* c[lo] <= x < c[hi] */
    const int mid = lo + (hi - lo) / 2;
    if (x < c[mid])
      hi = mid;
    else
      lo = mid;
  }
  width = c[hi] - c[hi - 1];
  a.lo = hi - 1;
  a.mu_hi = (x - c[hi - 1]) / width;
  a.mu_lo = (c[hi] - x) / width;
  a.count = (a.mu_hi > @ZERO@) ? 2 : 1;
  return a;
}

)";
  const auto put = [&t](const std::string& key, const std::string& v) {
    for (std::size_t at = t.find(key); at != std::string::npos; at = t.find(key, at + v.size())) t.replace(at, key.size(), v);
  };
  put("@R@", real);
  put("@ONE@", one);
  put("@ZERO@", zero);
  return t;
}

}  // namespace ehs::c_text
