#pragma once
/// \file
/// Numbers (and cells) as text: printf's `%.*g`, the one formatting the reports, summaries and Dakota files
/// share (`format_g(v, 17)` reads back as the same double).

#include <cstdio>
#include <string>

namespace ehs {

/// `v` printed with `%.*g` and `precision` significant digits ("nan", "inf" as printf writes them).
inline std::string format_g(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

/// `s` without leading and trailing whitespace (space, \t, \r, \n, \v, \f).
inline std::string trim(const std::string& s) {
  constexpr const char* kSpace = " \t\r\n\v\f";
  const auto b = s.find_first_not_of(kSpace);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

}  // namespace ehs
