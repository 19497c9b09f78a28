#include "ehs/identify/data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ehs/config/json_reader.hpp"
#include "ehs/core/format.hpp"
#include "ehs/io/input_file.hpp"

namespace ehs {

namespace {

constexpr std::size_t kMaxFileBytes = std::size_t{512} << 20;  // 512 MiB

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string quote(const std::string& s) { return "\"" + one_line(clip(s)) + "\""; }

/// A finite decimal number, the whole cell.
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+' || ch == 'e' || ch == 'E'))
      return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

Record parse_record(const std::string& text, const std::string& file) {
  Record r;
  r.file = file;
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  auto fail = [&](std::size_t ln, const std::string& what) -> void {
    throw DataError(file + (ln ? ":" + std::to_string(ln) : std::string()) + ": " + what);
  };
  // Header.
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    ++lineno;
    if (!trim(line).empty()) {
      names = split(line);
      break;
    }
  }
  if (names.empty()) fail(0, "no header row (expected a CSV header naming the columns t, u, x)");
  int ct = -1, cu = -1, cx = -1, cv = -1, cpl = -1, cps = -1;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    int* slot = n == "t" ? &ct : n == "u" ? &cu : n == "x" ? &cx : n == "v" ? &cv : n == "PL" ? &cpl : n == "Ps" ? &cps : nullptr;
    if (!slot) continue;
    if (*slot >= 0) fail(lineno, "column " + quote(n) + " appears twice (expected each column once)");
    *slot = static_cast<int>(i);
  }
  for (auto [c, n] : {std::pair{ct, "t"}, std::pair{cu, "u"}, std::pair{cx, "x"}})
    if (c < 0) fail(lineno, std::string("no column \"") + n + "\" in the header (expected columns t (s), u (V) and x (m); v (m/s), PL (Pa), Ps (Pa) optional)");
  r.from_trace = std::find(names.begin(), names.end(), "x_d") != names.end() &&
                 std::find(names.begin(), names.end(), "de") != names.end();
  if (r.from_trace) cv = -1;  // the trace's v is the valve command
  const std::size_t ncol = names.size();
  std::vector<std::size_t> lines;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != ncol)
      fail(lineno, "has " + std::to_string(cells.size()) + " cells (expected " + std::to_string(ncol) + ", as in the header)");
    auto cell = [&](int c, std::vector<double>& dst) {
      if (c < 0) return;
      double v;
      if (!parse_number(cells[static_cast<std::size_t>(c)], v))
        fail(lineno, names[static_cast<std::size_t>(c)] + ": is " + quote(cells[static_cast<std::size_t>(c)]) +
                         " (expected a finite decimal number)");
      dst.push_back(v);
    };
    cell(ct, r.t);
    cell(cu, r.u);
    cell(cx, r.x);
    cell(cv, r.v);
    cell(cpl, r.PL);
    cell(cps, r.Ps);
    lines.push_back(lineno);
    if (r.t.size() > kMaxSamples) fail(lineno, "over " + std::to_string(kMaxSamples) + " rows (expected a shorter record; split it into files)");
    const std::size_t i = r.t.size() - 1;
    if (i > 0) {
      const double h = r.t[i] - r.t[i - 1];
      if (!(h > 0.0))
        fail(lineno, "t: is " + format_g(r.t[i], 6) + " after " + format_g(r.t[i - 1], 6) + " (expected strictly increasing times)");
      if (h > 1.0 / kMinRateHz + 1e-9)
        fail(lineno, "t: jumps " + format_g(h, 6) + " s from the previous row (expected samples at least " +
                         format_g(kMinRateHz, 6) + " Hz, at most " + format_g(1.0 / kMinRateHz, 6) + " s apart)");
    }
  }
  if (r.t.size() < kMinSamples)
    fail(0, "has " + std::to_string(r.t.size()) + " data rows (expected at least " + std::to_string(kMinSamples) + ")");
  const double mean_h = r.duration_s() / static_cast<double>(r.t.size() - 1);
  if (mean_h < 1e-6)
    fail(0, "t: samples are " + format_g(mean_h, 6) + " s apart on average (expected seconds; is t in milliseconds?)");
  // Units off by orders of magnitude.
  auto worst = [&](const std::vector<double>& a, std::size_t& at) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::fabs(a[i]) > m) m = std::fabs(a[i]), at = i;
    return m;
  };
  std::size_t at = 0;
  if (worst(r.x, at) > 10.0)
    fail(lines[at], "x: is " + format_g(r.x[at], 6) + " (expected metres, |x| <= 10; is it in mm?)");
  if (worst(r.u, at) > 1000.0)
    fail(lines[at], "u: is " + format_g(r.u[at], 6) + " (expected volts, |u| <= 1000)");
  if (!r.v.empty() && worst(r.v, at) > 100.0)
    fail(lines[at], "v: is " + format_g(r.v[at], 6) + " (expected m/s, |v| <= 100; is it in mm/s?)");
  if (!r.PL.empty() && worst(r.PL, at) > 1e9)
    fail(lines[at], "PL: is " + format_g(r.PL[at], 6) + " (expected pascals, |PL| <= 1e9)");
  if (!r.PL.empty() && worst(r.PL, at) < 1e3 && worst(r.PL, at) > 0)
    fail(lines[at], "PL: never exceeds " + format_g(worst(r.PL, at), 6) + " (expected pascals; is it in MPa or bar?)");
  if (!r.Ps.empty()) {
    for (std::size_t i = 0; i < r.Ps.size(); ++i)
      if (!(r.Ps[i] >= 1e4 && r.Ps[i] <= 1e9))
        fail(lines[i], "Ps: is " + format_g(r.Ps[i], 6) + " (expected a supply pressure in pascals, in [1e4, 1e9]; is it in MPa or bar?)");
  }
  return r;
}

Record read_record(const std::string& file) {
  return parse_record(read_input_file(file, "a CSV file", kMaxFileBytes), file);
}

void split_record(const Record& r, double fraction, Record& fit, Record& held_out) {
  const double t_cut = r.t.back() - fraction * r.duration_s();
  std::size_t k = 0;
  while (k < r.size() && r.t[k] < t_cut) ++k;
  auto part = [&](std::size_t b, std::size_t e, Record& o) {
    o = Record{};
    o.file = r.file;
    o.from_trace = r.from_trace;
    auto cut = [&](const std::vector<double>& a, std::vector<double>& d) {
      if (!a.empty()) d.assign(a.begin() + static_cast<long>(b), a.begin() + static_cast<long>(e));
    };
    cut(r.t, o.t), cut(r.u, o.u), cut(r.x, o.x), cut(r.v, o.v), cut(r.PL, o.PL), cut(r.Ps, o.Ps);
  };
  part(0, k, fit);
  part(k > 0 ? k - 1 : 0, r.size(), held_out);  // the held-out part starts where the fit ends
}

}  // namespace ehs
