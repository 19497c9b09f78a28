#pragma once
/// \file
/// Numbers and tables as text: printf's `%.*g`, the one formatting the reports, summaries,
/// messages and Dakota files share (`format_g(v, 17)` reads back as the same double), and a
/// Markdown table.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace ehs {

/// What a formatted number reads when it is NaN or infinite.
enum class NonFinite {
  printf_text,  ///< as printf writes it: "nan", "-nan", "inf", "-inf"
  dash,         ///< "–" (U+2013), a table cell with no value
};

/// `v` printed with `%.*g` and `precision` significant digits. Messages quote a file's numbers
/// with 12 digits (what `std::ostream` prints after `precision(12)`), tables with 4 to 6.
inline std::string format_g(double v, int precision, NonFinite non_finite = NonFinite::printf_text) {
  if (non_finite == NonFinite::dash && !std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

/// The shortest `%.*g` text (1 to 17 digits) that reads back as `v`.
inline std::string format_shortest(double v) {
  std::string s;
  for (int prec = 1; prec <= 17; ++prec) {
    s = format_g(v, prec);
    if (std::strtod(s.c_str(), nullptr) == v) break;
  }
  return s;
}

/// A Markdown table: `| h1 | h2 |`, `|---|---|`, one `| c1 | c2 |` line per row. A '|' in a cell
/// is escaped as `\|` and a newline becomes a space, so every row stays one line.
inline std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto cell = [](const std::string& c) {
    std::string r;
    for (char ch : c) r += (ch == '|') ? std::string("\\|") : (ch == '\n' ? std::string(" ") : std::string(1, ch));
    return r;
  };
  std::string s = "|";
  for (const auto& h : header) s += " " + cell(h) + " |";
  s += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + cell(c) + " |";
    s += "\n";
  }
  return s;
}

/// `s` without leading and trailing whitespace (space, \t, \r, \n, \v, \f).
inline std::string trim(const std::string& s) {
  constexpr const char* kSpace = " \t\r\n\v\f";
  const auto b = s.find_first_not_of(kSpace);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

}  // namespace ehs
