#include "ehs/report/export.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>

#include "ehs/core/format.hpp"
#include "ehs/io/atomic_file.hpp"

namespace ehs {

namespace {

constexpr double kFisRangeFactor = 1e9;
/// FLL input units: set widths and non-zero centres are at least this many units (fll_exponent).
constexpr double kFllMinUnits = 68719476736.0;  // 2^36

/// Shortest text that reads back as the same double.
std::string num(double v) { return format_shortest(v); }

/// An identifier both formats accept: [A-Za-z0-9_], not starting with a digit.
std::string ident(const std::string& s) {
  std::string r;
  for (char ch : s) r += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') ? ch : '_';
  std::string out;  // collapse runs of '_' and trim them
  for (char ch : r)
    if (ch != '_' || (!out.empty() && out.back() != '_')) out += ch;
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "fis_" + out;
  return out;
}

/// Output terms: the config's values (a vector, or a grid table) with their names.
struct OutputTerms {
  std::vector<std::string> names;
  std::vector<double> values;
};

OutputTerms output_terms(const FuzzySpec& f) {
  OutputTerms t;
  t.values = f.outputs;
  const std::size_t nde = f.centers_de.size();
  for (std::size_t k = 0; k < f.outputs.size(); ++k) {
    if (f.rules == RuleBase::grid && f.table)
      t.names.push_back("D" + std::to_string(k / nde + 1) + "_" + std::to_string(k % nde + 1));
    else
      t.names.push_back("D" + std::to_string(k + 1));
  }
  return t;
}

struct Rule {
  int e, de, out;  // 0-based term indices
};

/// The rules in the compensator's summation order.
std::vector<Rule> rules_of(const FuzzySpec& f) {
  std::vector<Rule> r;
  const int ne = static_cast<int>(f.centers_e.size()), nde = static_cast<int>(f.centers_de.size());
  if (f.rules == RuleBase::paired) {
    for (int i = 0; i < ne; ++i) r.push_back({i, i, i});
    return r;
  }
  const int n = static_cast<int>(f.outputs.size());
  for (int i = 0; i < ne; ++i)
    for (int j = 0; j < nde; ++j)
      r.push_back({i, j, f.table ? i * nde + j : std::clamp(i + j - (n - 1) / 2, 0, n - 1)});
  return r;
}

double output_bound(const FuzzySpec& f) {
  double m = 0;
  for (double d : f.outputs) m = std::max(m, std::fabs(d));
  return m > 0 ? m : 1.0;
}

void check(const FuzzySpec& f) {
  if (f.centers_e.size() < 2 || f.centers_de.size() < 2)
    throw ConfigError("fuzzy: export needs at least 2 centres per input");
  const std::size_t want = f.rules == RuleBase::paired ? f.centers_e.size()
                           : f.table                   ? f.centers_e.size() * f.centers_de.size()
                                                       : f.centers_e.size();
  if (f.outputs.size() != want || (f.rules == RuleBase::paired && f.centers_de.size() != f.centers_e.size()) ||
      (f.rules == RuleBase::grid && !f.table && f.centers_de.size() != f.centers_e.size()))
    throw ConfigError("fuzzy: outputs do not match the rule base (expected a validated fuzzy section)");
}

/// Binary exponent k of the FLL input unit 2^-k (k >= 0): the smallest with every set width
/// and every non-zero centre at least 2^36 units. Then fuzzylite's 1e-6 vertex tolerance cannot
/// snap an input to a vertex other than 0 (the doubles around a vertex >= 2^36 are > 1e-6
/// apart), and snapping next to 0 moves a membership by < 2^-54 (rounds away). Scaling by a
/// power of two is exact, so fuzzylite computes the very memberships ehstune does.
int fll_exponent(const std::vector<double>& c) {
  double m = c[1] - c[0];
  for (std::size_t j = 0; j + 1 < c.size(); ++j) m = std::min(m, c[j + 1] - c[j]);
  for (double v : c)
    if (v != 0) m = std::min(m, std::fabs(v));
  int k = 0;
  while (k < 900 && std::ldexp(m, k) < kFllMinUnits) ++k;
  return k;
}

void fll_input(std::ostream& os, const std::string& var, const std::string& prefix, const std::string& what,
               const std::vector<double>& c_si, double scale, const std::string& unit, double height) {
  const std::size_t n = c_si.size();
  std::vector<double> c;
  for (double v : c_si) c.push_back(scale * v);
  const std::string h = " " + num(height);
  os << "InputVariable: " << var << "\n"
     << "  description: " << what << " in " << unit << " (the value to set is " << num(scale) << " times "
     << var << " in SI units)\n"
     << "  enabled: true\n"
     << "  range: " << num(c.front()) << " " << num(c.back()) << "\n"
     << "  lock-range: false\n";
  for (std::size_t j = 0; j < n; ++j) {
    os << "  term: " << prefix << j + 1 << " ";
    if (j == 0)
      os << "Ramp " << num(c[1]) << " " << num(c[0]) << h;  // falling: 1 at and below c_1
    else if (j == n - 1)
      os << "Ramp " << num(c[n - 2]) << " " << num(c[n - 1]) << h;  // rising: 1 at and above c_N
    else
      os << "Triangle " << num(c[j - 1]) << " " << num(c[j]) << " " << num(c[j + 1]) << h;
    os << "\n";
  }
}

/// Half-width of a .fis input range: a power of ten at least 1e9 times the outermost centre.
/// Octave's evalfis refuses inputs outside the range (MATLAB warns), so it must hold every value
/// the loop can produce; the shoulders are flat out to it and beyond (see fis_input).
double fis_range(const std::vector<double>& c) {
  const double m = std::max(std::fabs(c.front()), std::fabs(c.back()));
  // Capped at 1e300 (centres beyond 1e291 m are not a servo's), so the range stays finite.
  return std::min(1e300, std::pow(10.0, std::ceil(std::log10(kFisRangeFactor * m))));
}

/// trapmf text [a b c d] (a < b <= c < d, as the toolkits require).
std::string trapmf(double a, double b, double c, double d) {
  return "'trapmf',[" + num(a) + " " + num(b) + " " + num(c) + " " + num(d) + "]";
}

void fis_input(std::ostream& os, int index, const std::string& var, const std::string& prefix,
               const std::vector<double>& c, bool catch_all) {
  const std::size_t n = c.size();
  const double r = fis_range(c), big = std::numeric_limits<double>::max();
  os << "[Input" << index << "]\n"
     << "Name='" << var << "'\n"
     << "Range=[" << num(-r) << " " << num(r) << "]\n"
     << "NumMFs=" << (catch_all ? 3 * n - 2 : n) << "\n";
  // Shoulders: trapmf whose outer foot is at -+DBL_MAX. (x - a)/(b - a) >= 1 for every x >= b
  // (rounding is monotone), so the membership is exactly 1 from the range end to c_1.
  for (std::size_t j = 0; j < n; ++j) {
    os << "MF" << j + 1 << "='" << prefix << j + 1 << "':";
    if (j == 0)
      os << trapmf(-big, -r, c[0], c[1]);
    else if (j == n - 1)
      os << trapmf(c[n - 2], c[n - 1], r, big);
    else
      os << "'trimf',[" << num(c[j - 1]) << " " << num(c[j]) << " " << num(c[j + 1]) << "]";
    os << "\n";
  }
  if (catch_all) {
    // Indicator sets of the no-rule catch-all rules: <prefix>k_or_less is > 0 exactly where
    // x <= c_k (its falling edge ends at the next double), <prefix>k_or_more where x >= c_k.
    std::size_t mf = n;
    for (std::size_t k = 0; k + 1 < n; ++k)
      os << "MF" << ++mf << "='" << prefix << k + 1 << "_or_less':"
         << trapmf(-big, -r, c[k], std::nextafter(c[k], big)) << "\n";
    for (std::size_t k = 1; k < n; ++k)
      os << "MF" << ++mf << "='" << prefix << k + 1 << "_or_more':"
         << trapmf(std::nextafter(c[k], -big), c[k], r, big) << "\n";
  }
  os << "\n";
}

}  // namespace

void export_fll(const FuzzySpec& f, std::ostream& os, const std::string& name) {
  check(f);
  const OutputTerms out = output_terms(f);
  const FllScaling sc = fll_scaling(f);
  const double m = output_bound(f);
  os << "# Zero-order TSK fuzzy compensator exported by ehstune " << EHS_VERSION << " (docs/MODEL.md section 4).\n"
     << "# d = sum(w_r*D_r)/sum(w_r), d = 0 where no rule fires; shoulders stay at 1 beyond the outermost centres.\n"
     << "# Inputs are in scaled units: e in 2^-" << sc.exp_e << " m (set e = " << num(sc.scale_e)
     << " * e[m]), de in 2^-" << sc.exp_de << " m/s\n# (set de = " << num(sc.scale_de)
     << " * de[m/s]); d is in the controller's units. Powers of two scale exactly, and\n"
     << "# fuzzylite's default tolerance (1e-6) then cannot snap an input to a vertex (except within 1e-6 of 0,\n"
     << "# which moves a membership by < 2^-54). Every input term has height " << num(sc.height) << "\n"
     << "# (a power of two: activations scale exactly, the weighted average does not change), so that no rule\n"
     << "# ehstune fires falls below fuzzylite's 1e-6 activation cut.\n"
     << "Engine: " << ident(name) << "\n"
     << "  description: ehstune " << name_of(f.rules) << " rule base, t-norm " << name_of(f.tnorm) << "\n";
  fll_input(os, "e", "E", "tracking error e = x - x_d", f.centers_e, sc.scale_e, "2^-" + std::to_string(sc.exp_e) + " m",
            sc.height);
  fll_input(os, "de", "dE", "error derivative e'", f.centers_de, sc.scale_de,
            "2^-" + std::to_string(sc.exp_de) + " m/s", sc.height);
  os << "OutputVariable: d\n"
     << "  description: compensation d added to the control law\n"
     << "  enabled: true\n"
     << "  range: " << num(-m) << " " << num(m) << "\n"
     << "  lock-range: false\n"
     << "  aggregation: none\n"
     << "  defuzzifier: WeightedAverage TakagiSugeno\n"
     << "  default: 0\n"
     << "  lock-previous: false\n";
  for (std::size_t k = 0; k < out.values.size(); ++k)
    os << "  term: " << out.names[k] << " Constant " << num(out.values[k]) << "\n";
  os << "RuleBlock: rules\n"
     << "  enabled: true\n"
     << "  conjunction: " << (f.tnorm == TNorm::product ? "AlgebraicProduct" : "Minimum") << "\n"
     << "  disjunction: none\n"
     << "  implication: none\n"
     << "  activation: General\n";
  for (const Rule& r : rules_of(f))
    os << "  rule: if e is E" << r.e + 1 << " and de is dE" << r.de + 1 << " then d is " << out.names[r.out] << "\n";
}

FllScaling fll_scaling(const FuzzySpec& f) {
  check(f);
  FllScaling s;
  s.exp_e = fll_exponent(f.centers_e);
  s.exp_de = fll_exponent(f.centers_de);
  s.scale_e = std::ldexp(1.0, s.exp_e);
  s.scale_de = std::ldexp(1.0, s.exp_de);
  // Product: activations up to 2^960; min: up to 2^900 (room for |D| and the scaled widths).
  const int h = f.tnorm == TNorm::product ? 480 : 900;
  s.height = std::ldexp(1.0, h);
  // fuzzylite computes height*(x - a) and sums activation*D: both must stay finite.
  const double we = s.scale_e * (f.centers_e.back() - f.centers_e.front());
  const double wd = s.scale_de * (f.centers_de.back() - f.centers_de.front());
  const int act = f.tnorm == TNorm::product ? 2 * h : h;
  if (std::log2(std::max(we, wd)) + h > 1000 || std::log2(output_bound(f)) + act + 4 > 1020)
    throw ConfigError("fuzzy: sets or outputs too spread for an exact FLL (expected centre spans and outputs "
                      "within ~1e30 of the narrowest set width)");
  return s;
}

void export_fis(const FuzzySpec& f, std::ostream& os, const std::string& name) {
  check(f);
  const OutputTerms out = output_terms(f);
  const std::vector<Rule> rules = rules_of(f);
  const double m = output_bound(f);
  const bool prod = f.tnorm == TNorm::product;
  // Paired rules leave regions where no rule fires (e and e' in sets of different rules);
  // ehstune gives 0 there. Octave's toolkit fails and MATLAB warns when no rule fires, so
  // 2(N-1) catch-all rules fire exactly there, with the extra output term `none` = 0:
  // no rule fires <=> max(sets of e) < min(sets of e') or the mirror <=> for some k,
  // e <= c_k and e' >= c'_{k+1} (or e' <= c'_k and e >= c_{k+1}).
  const bool catch_all = f.rules == RuleBase::paired;
  const std::size_t n = f.centers_e.size();
  const std::size_t n_rules = rules.size() + (catch_all ? 2 * (n - 1) : 0);
  os << "[System]\n"
     << "Name='" << ident(name) << "'\n"
     << "Type='sugeno'\n"
     << "Version=2.0\n"
     << "NumInputs=2\n"
     << "NumOutputs=1\n"
     << "NumRules=" << n_rules << "\n"
     << "AndMethod='" << (prod ? "prod" : "min") << "'\n"
     << "OrMethod='" << (prod ? "probor" : "max") << "'\n"
     << "ImpMethod='prod'\n"
     << "AggMethod='sum'\n"
     << "DefuzzMethod='wtaver'\n\n";
  fis_input(os, 1, "e", "E", f.centers_e, catch_all);
  fis_input(os, 2, "de", "dE", f.centers_de, catch_all);
  // Should no rule fire anyway, MATLAB returns the middle of the output range: [-M, M] gives 0.
  os << "[Output1]\n"
     << "Name='d'\n"
     << "Range=[" << num(-m) << " " << num(m) << "]\n"
     << "NumMFs=" << out.values.size() + (catch_all ? 1 : 0) << "\n";
  for (std::size_t k = 0; k < out.values.size(); ++k)
    os << "MF" << k + 1 << "='" << out.names[k] << "':'constant',[" << num(out.values[k]) << "]\n";
  if (catch_all) os << "MF" << out.values.size() + 1 << "='none':'constant',[0]\n";
  os << "\n[Rules]\n";
  for (const Rule& r : rules) os << r.e + 1 << " " << r.de + 1 << ", " << r.out + 1 << " (1) : 1\n";
  if (catch_all) {
    const std::size_t none = out.values.size() + 1, le = n, ge = 2 * n - 1;  // MF k_or_less = le + k
    for (std::size_t k = 1; k < n; ++k) {
      os << le + k << " " << ge + k << ", " << none << " (1) : 1\n";  // e <= c_k, e' >= c'_{k+1}
      os << ge + k << " " << le + k << ", " << none << " (1) : 1\n";  // e >= c_{k+1}, e' <= c'_k
    }
  }
}

std::string fll_string(const FuzzySpec& f, const std::string& name) {
  std::ostringstream os;
  export_fll(f, os, name);
  return os.str();
}

std::string fis_string(const FuzzySpec& f, const std::string& name) {
  std::ostringstream os;
  export_fis(f, os, name);
  return os.str();
}

std::string export_string(const FuzzySpec& f, ExportFormat fmt, const std::string& name) {
  if (fmt == ExportFormat::c) throw ConfigError("--format c: writes two files (expected --out FOLDER)");
  return fmt == ExportFormat::fll ? fll_string(f, name) : fis_string(f, name);
}

ExportFormat parse_export_format(const std::string& s) {
  if (s == "fll") return ExportFormat::fll;
  if (s == "fis") return ExportFormat::fis;
  if (s == "c") return ExportFormat::c;
  throw ConfigError("--format: \"" + s + "\" is not an export format (expected \"fll\", \"fis\" or \"c\")");
}

void write_export_file(const FuzzySpec& f, ExportFormat fmt, const std::string& path, const std::string& name) {
  write_file_atomic(path, export_string(f, fmt, name));
}

FuzzySpec load_fuzzy_for_export(const std::string& file, std::string* name) {
  const Config c = load_config(file);
  if (!c.fuzzy) throw ConfigError(file + ": /fuzzy: is null (expected a fuzzy section to export)");
  if (name) *name = c.name.empty() ? std::filesystem::path(file).stem().string() : c.name;
  return *c.fuzzy;
}

}  // namespace ehs
