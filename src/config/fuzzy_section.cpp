#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ehs/config/enum_names.hpp"
#include "ehs/config/fuzzy_spec.hpp"
#include "ehs/config/presets.hpp"
#include "ehs/core/format.hpp"
#include "fuzzy_fields.hpp"

namespace ehs {

std::vector<double> FuzzySpec::rule_outputs() const {
  if (rules == RuleBase::grid && !table) return diagonal_table<double>(outputs);
  return outputs;
}

TskCompensator<double> FuzzySpec::make() const {
  return TskCompensator<double>(rules, tnorm, centers_e, centers_de, rule_outputs());
}

CompensatorVariant FuzzySpec::make_variant() const { return ehs::make_variant(make(), precision); }

static void check_sorted(JsonReader& r, const std::string& key, const std::vector<double>& c) {
  if (c.size() < 2) r.fail(key, "has " + std::to_string(c.size()) + " centres (expected at least 2)");
  if (c.size() > fields::fuzzy::kMaxCenters)
    r.fail(key, "has " + std::to_string(c.size()) + " centres (expected at most " + std::to_string(fields::fuzzy::kMaxCenters) + ")");
  for (std::size_t i = 1; i < c.size(); ++i) {
    if (!(c[i] > c[i - 1])) {
      std::ostringstream os;
      os.precision(12);
      os << "centres are not strictly increasing: element " << i << " (" << c[i] << ") "
         << (c[i] == c[i - 1] ? "duplicates" : "is below") << " element " << i - 1 << " (" << c[i - 1]
         << ") (expected sorted, distinct centres)";
      r.fail(key, os.str());
    }
  }
  if (!std::isfinite(c.back() - c.front()))
    r.fail(key, "spans " + format_g(c.front(), 12) + " .. " + format_g(c.back(), 12) +
                    ", which overflows a double (expected centres of sensible magnitude)");
}

FuzzySpec parse_fuzzy(JsonReader r, ControllerType ctrl) {
  FuzzySpec f;
  f.rules = read_enum(r, "rules", RuleBase::paired, kRuleBaseNames);
  f.tnorm = read_enum(r, "tnorm", TNorm::product, kTNormNames);
  const MfSets defaults = paper::equal_sets(ctrl);
  f.centers_e = r.numbers("centers_e", defaults.centers_e);
  f.centers_de = r.numbers("centers_de", defaults.centers_de);
  check_sorted(r, "centers_e", f.centers_e);
  check_sorted(r, "centers_de", f.centers_de);
  const std::size_t ne = f.centers_e.size(), nde = f.centers_de.size();
  if (f.rules == RuleBase::paired && ne != nde)
    r.fail("centers_de", "has " + std::to_string(nde) + " centres but centers_e has " + std::to_string(ne) +
                             " (expected the same count for paired rules)");
  const auto& out = r.raw("outputs");
  if (out.is_null()) {
    f.outputs = defaults.outputs;
    if (f.outputs.size() != ne || (f.rules == RuleBase::grid && ne != nde))
      r.fail("outputs", "missing (expected " + std::to_string(ne) + " rule outputs: the default set has 7)");
  } else if (out.is_array() && !out.empty() && out[0].is_array()) {
    if (f.rules != RuleBase::grid)
      r.fail("outputs", "is a table (expected a vector of " + std::to_string(ne) + " outputs for paired rules)");
    if (out.size() != ne)
      r.fail("outputs", "has " + std::to_string(out.size()) + " rows (expected " + std::to_string(ne) +
                            ", one per centre of e)");
    f.table = true;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const std::string row = r.child_path("outputs") + "/" + std::to_string(i);
      if (!out[i].is_array() || out[i].size() != nde)
        throw ConfigError(r.file() + ": " + row + ": is " +
                          (out[i].is_array() ? "a row of " + std::to_string(out[i].size()) : json_type_name(out[i])) +
                          " (expected a row of " + std::to_string(nde) + " numbers, one per centre of e')");
      for (std::size_t j = 0; j < nde; ++j) {
        const auto& v = out[i][j];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw ConfigError(r.file() + ": " + row + "/" + std::to_string(j) + ": is " +
                            (v.is_number() ? std::string("not finite") : json_type_name(v)) + " (expected a finite number)");
        f.outputs.push_back(v.get<double>());
      }
    }
  } else {
    f.outputs = r.numbers("outputs", {});
    if (f.rules == RuleBase::grid && ne != nde)
      r.fail("outputs", "is a vector, but centers_e and centers_de differ in size (" + std::to_string(ne) + " vs " +
                            std::to_string(nde) + "): expected a table of " + std::to_string(ne) + " rows of " +
                            std::to_string(nde));
    if (f.outputs.size() != ne)
      r.fail("outputs", "has " + std::to_string(f.outputs.size()) + " values (expected " + std::to_string(ne) +
                            ", one per rule" + (f.rules == RuleBase::grid ? " of the diagonal table)" : ")"));
  }
  f.precision = read_enum(r, "precision", Precision::f64, kPrecisionNames);
  if (f.precision != Precision::f64) {
    try {
      (void)f.make_variant();
    } catch (const std::invalid_argument& e) {
      r.fail("precision", std::string("is \"") + name_of(f.precision) + "\", but " + e.what());
    }
  }
  r.finish();
  return f;
}

nlohmann::json to_json(const FuzzySpec& f) {
  nlohmann::json j;
  j["rules"] = name_of(f.rules);
  j["tnorm"] = name_of(f.tnorm);
  j["centers_e"] = f.centers_e;
  j["centers_de"] = f.centers_de;
  if (f.table) {
    nlohmann::json t = nlohmann::json::array();
    const std::size_t nde = f.centers_de.size();
    for (std::size_t i = 0; i < f.centers_e.size(); ++i)
      t.push_back(std::vector<double>(f.outputs.begin() + i * nde, f.outputs.begin() + (i + 1) * nde));
    j["outputs"] = t;
  } else {
    j["outputs"] = f.outputs;
  }
  if (f.precision != Precision::f64) j["precision"] = name_of(f.precision);
  return j;
}

bool close_vec(const std::vector<double>& a, const std::vector<double>& b, double rel) {
  if (a.size() != b.size()) return false;
  double scale = 0;
  for (double x : b) scale = std::max(scale, std::fabs(x));
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i] - b[i]) > rel * std::max(scale, 1e-300)) return false;
  return true;
}

bool same_set(const FuzzySpec& a, const FuzzySpec& b, double rel) {
  return a.rules == b.rules && a.tnorm == b.tnorm && a.table == b.table && close_vec(a.centers_e, b.centers_e, rel) &&
         close_vec(a.centers_de, b.centers_de, rel) && close_vec(a.outputs, b.outputs, rel);
}

}  // namespace ehs
