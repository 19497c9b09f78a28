#include "ehs/config/config.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ehs/io/input_file.hpp"

namespace ehs {

const char* name_of(ControllerType t) { return t == ControllerType::fl ? "fl" : "sm"; }
const char* name_of(Switching s) { return s == Switching::sign ? "sign" : "sat"; }
const char* name_of(RuleBase r) { return r == RuleBase::paired ? "paired" : "grid"; }
const char* name_of(TNorm t) { return t == TNorm::product ? "product" : "min"; }
const char* name_of(ReplicaAggregate a) {
  switch (a) {
    case ReplicaAggregate::median: return "median";
    case ReplicaAggregate::mean: return "mean";
    case ReplicaAggregate::max: return "max";
  }
  return "median";
}

const char* name_of(FluctuationProfile p) {
  switch (p) {
    case FluctuationProfile::none: return "none";
    case FluctuationProfile::constant: return "constant";
    case FluctuationProfile::sine: return "sine";
    case FluctuationProfile::random: return "random";
  }
  return "none";
}

std::vector<double> FuzzySpec::rule_outputs() const {
  if (rules == RuleBase::grid && !table) return diagonal_table<double>(outputs);
  return outputs;
}

TskCompensator<double> FuzzySpec::make() const {
  return TskCompensator<double>(rules, tnorm, centers_e, centers_de, rule_outputs());
}

namespace {

std::string fmt_num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

/// The strict pass over JSON text before the DOM parse (which would accept what it rejects):
/// tracks the JSON pointer of the value being parsed, to say where a syntax error or a number
/// overflow ("1e999") is, and rejects a duplicate key and nesting deeper than kMaxJsonDepth
/// (nlohmann's SAX parser is iterative, so a 70 000-deep document never reaches the recursive
/// DOM code).
class StrictSax final : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string error_path = "/";
  std::string error_what;
  int error_id = 0;  ///< nlohmann's parse error id, or kDuplicate / kTooDeep
  std::string error_token;
  static constexpr int kDuplicate = -1, kTooDeep = -2;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return push(false); }
  bool key(string_t& k) override {
    auto& l = levels_.back();
    l.key = k;
    l.pending = true;
    if (!l.keys.insert(k).second) {
      error_path = path();
      error_id = kDuplicate;
      return false;
    }
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override { return push(true); }
  bool end_array() override {
    levels_.pop_back();
    return value();
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    error_path = path();
    // A number that goes on as something else ("0x10", "1.5.2"): the 0 was taken as the value
    // of the key just read, which is where the error is.
    const std::string msg = ex.what();
    const bool bad_number = !last_token.empty() && (std::isdigit(static_cast<unsigned char>(last_token[0])) || last_token[0] == '-') &&
                            last_token.find_first_not_of("0123456789+-.eE") != std::string::npos &&
                            msg.find("invalid literal") != std::string::npos;
    if (bad_number && !levels_.empty() && !levels_.back().array && !levels_.back().pending && !levels_.back().key.empty())
      error_path = clip((error_path == "/" ? std::string() : error_path) + "/" + pointer_escape(clip(levels_.back().key, 40)), 160);
    error_id = ex.id;
    error_token = clip(last_token);
    error_what = ex.what();
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    if (const auto pos = error_what.find("] "); pos != std::string::npos) error_what = error_what.substr(pos + 2);
    error_what = clip(error_what, 240);
    return false;
  }

 private:
  struct Level {
    bool array;
    std::size_t index;
    std::string key;
    bool pending;  ///< object: a key was read and its value is not complete yet
    std::set<std::string> keys;
  };
  bool push(bool array) {
    if (levels_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      error_path = path();
      error_id = kTooDeep;
      return false;
    }
    levels_.push_back({array, 0, {}, array, {}});
    return true;
  }
  std::string path() const {
    std::string p;
    for (const auto& l : levels_) {
      if (l.array) p += "/" + std::to_string(l.index);
      else if (l.pending) p += "/" + pointer_escape(clip(l.key, 40));
      else break;
    }
    return p.empty() ? "/" : clip(p, 160);
  }
  bool value() {
    if (!levels_.empty()) {
      if (levels_.back().array) ++levels_.back().index;
      else levels_.back().pending = false;
    }
    return true;
  }
  std::vector<Level> levels_;
};

}  // namespace

nlohmann::json read_json_file(const std::string& file) {
  return parse_json_text(read_input_file(file, "a readable JSON file", kMaxJsonBytes), file);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError(file + ": /: is empty (expected a JSON object)");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw ConfigError(file + ":" + std::to_string(line) + ": /: not valid JSON: a NUL byte at offset " + std::to_string(nul) +
                      " (expected UTF-8 text without NUL bytes)");
  }
  StrictSax t;
  if (!nlohmann::json::sax_parse(text, &t)) {
    if (t.error_id == StrictSax::kDuplicate)
      throw ConfigError(file + ": " + t.error_path + ": duplicate key (expected each key at most once in an object)");
    if (t.error_id == StrictSax::kTooDeep)
      throw ConfigError(file + ": " + t.error_path + ": nests deeper than " + std::to_string(kMaxJsonDepth) +
                        " arrays and objects (expected at most " + std::to_string(kMaxJsonDepth) + " levels)");
    if (t.error_id == 406)  // number overflow: 1e999 and the like
      throw ConfigError(file + ": " + t.error_path + ": is not finite: " + t.error_token +
                        " overflows a double (expected a finite number)");
    throw ConfigError(file + ": " + t.error_path + ": not valid JSON: " +
                      (t.error_what.empty() ? std::string("parse error") : t.error_what));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // not reached: the strict pass accepted it
    throw ConfigError(file + ": /: not valid JSON: " + clip(e.what(), 240));
  }
}

static constexpr std::size_t kMaxCenters = 1000;

static void check_sorted(JsonReader& r, const std::string& key, const std::vector<double>& c) {
  if (c.size() < 2) r.fail(key, "has " + std::to_string(c.size()) + " centres (expected at least 2)");
  if (c.size() > kMaxCenters)
    r.fail(key, "has " + std::to_string(c.size()) + " centres (expected at most " + std::to_string(kMaxCenters) + ")");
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
    r.fail(key, "spans " + fmt_num(c.front()) + " .. " + fmt_num(c.back()) +
                    ", which overflows a double (expected centres of sensible magnitude)");
}

FuzzySpec parse_fuzzy(JsonReader r, ControllerType ctrl) {
  FuzzySpec f;
  f.rules = r.choice("rules", "paired", {"paired", "grid"}) == "paired" ? RuleBase::paired : RuleBase::grid;
  f.tnorm = r.choice("tnorm", "product", {"product", "min"}) == "product" ? TNorm::product : TNorm::min;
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
  r.finish();
  return f;
}

static SupplyFluctuation parse_supply(JsonReader r) {
  SupplyFluctuation s;
  const std::string p = r.choice("profile", "sine", {"none", "constant", "sine", "random"});
  s.profile = p == "none" ? FluctuationProfile::none
              : p == "constant" ? FluctuationProfile::constant
              : p == "sine" ? FluctuationProfile::sine
                            : FluctuationProfile::random;
  s.amplitude = r.number("amplitude", 0.12, {-1.0, 1.0, true, true});
  if (s.profile != FluctuationProfile::constant && s.amplitude < 0)
    r.fail("amplitude", "is negative (expected a number in [0, 1) for the " + p + " profile)");
  s.frequency_hz = r.number("frequency_hz", 0.05, JsonReader::non_negative());
  s.phase = r.number("phase", 0.0);
  s.hold_s = r.number("hold_s", 1.0, JsonReader::positive());
  s.seed = r.unsigned_integer("seed", 0);
  r.finish();
  return s;
}

static PlantParams parse_plant(JsonReader r) {
  PlantParams p;
  const auto pos = JsonReader::positive();
  const auto nonneg = JsonReader::non_negative();
  p.Mt = r.number("Mt", p.Mt, pos);
  p.Vt = r.number("Vt", p.Vt, pos);
  p.Ap = r.number("Ap", p.Ap, pos);
  p.Ks = r.number("Ks", p.Ks, nonneg);
  p.Bt = r.number("Bt", p.Bt, nonneg);
  p.beta = r.number("beta", p.beta, pos);
  p.Ctp = r.number("Ctp", p.Ctp, nonneg);
  p.Cd = r.number("Cd", p.Cd, pos);
  p.w = r.number("w", p.w, pos);
  p.rho = r.number("rho", p.rho, pos);
  p.Ps = r.number("Ps", p.Ps, pos);
  p.kv = r.number("kv", p.kv, pos);
  p.u_max = r.number("u_max", p.u_max, pos);
  {
    JsonReader dz = r.object("dead_zone");
    p.dead_zone.delta_l = dz.number("delta_l", p.dead_zone.delta_l);
    p.dead_zone.delta_r = dz.number("delta_r", p.dead_zone.delta_r);
    p.dead_zone.m_l = dz.number("m_l", p.dead_zone.m_l, pos);
    p.dead_zone.m_r = dz.number("m_r", p.dead_zone.m_r, pos);
    if (p.dead_zone.delta_l > p.dead_zone.delta_r) {
      std::ostringstream os;
      os << "is " << p.dead_zone.delta_l << ", above delta_r = " << p.dead_zone.delta_r << " (expected delta_l <= delta_r)";
      dz.fail("delta_l", os.str());
    }
    dz.finish();
  }
  p.supply = parse_supply(r.object("supply_fluctuation"));
  // Optional terms of real rigs (plant.hpp), off by default.
  p.valve_time_constant_s = r.number("valve_time_constant_s", p.valve_time_constant_s, {0.0, 10.0, false, false});
  p.coulomb_friction_N = r.number("coulomb_friction_N", p.coulomb_friction_N, {0.0, 1e9, false, false});
  p.coulomb_friction_width_mps = r.number("coulomb_friction_width_mps", p.coulomb_friction_width_mps, {0.0, 1e3, true, false});
  r.finish();
  // Each parameter is positive and finite, but together they can still overflow or underflow
  // (Mt = 1e-320 makes a1 infinite, kv = 1e-320 makes b zero): reject what the model cannot use.
  const PlantCoefficients c = coefficients(p);
  const double b0 = c.b_gain * std::sqrt(p.Ps);
  if (!std::isfinite(c.a0) || !std::isfinite(c.a1) || !std::isfinite(c.a2) || !std::isfinite(c.inv_Ap) ||
      !std::isfinite(b0) || !(b0 > 0.0)) {
    r.fail_here("the derived model coefficients are not all finite (a0 = " + fmt_num(c.a0) + ", a1 = " +
                fmt_num(c.a1) + ", a2 = " + fmt_num(c.a2) + ", b at Ps = " + fmt_num(b0) +
                ") (expected physical parameters of sensible magnitude giving finite a0, a1, a2 and b > 0)");
  }
  return p;
}

static ControllerParams parse_controller(JsonReader r) {
  ControllerParams c;
  const auto pos = JsonReader::positive();
  if (!r.has_value("type")) r.fail_missing("type", "\"fl\" or \"sm\"");
  c.type = r.choice("type", "fl", {"fl", "sm"}) == "fl" ? ControllerType::fl : ControllerType::sm;
  c.lambda = r.number("lambda", 6.0, pos);
  if (!std::isfinite(c.lambda * c.lambda * c.lambda))
    r.fail("lambda", "is " + fmt_num(c.lambda) + ", so the gain lambda^3 overflows (expected a smaller lambda)");
  c.switching = r.choice("switching", "sat", {"sign", "sat"}) == "sign" ? Switching::sign : Switching::sat;
  c.K = r.number("K", 1000.0, JsonReader::non_negative());
  c.phi = r.number("phi", 8.0, pos);
  if (r.has_value("gains")) {
    JsonReader g = r.object("gains");
    c.gains_explicit = true;
    c.k0 = g.number_required("k0", pos);
    c.k1 = g.number_required("k1", pos);
    c.k2 = g.number_required("k2", pos);
    if (!(c.k2 * c.k1 > c.k0)) g.fail_here("p^3 + k2 p^2 + k1 p + k0 is not Hurwitz (expected k2*k1 > k0)");
    g.finish();
  } else {
    r.accept("gains");
  }
  r.finish();
  return c;
}

/// One limit of tuning.constraints: a number > 0, "reference", "start", or {"reference": F} /
/// {"start": F} with a factor F > 0.
static ConstraintLimit parse_limit(JsonReader& r, const std::string& key, const char* unit, bool has_reference) {
  ConstraintLimit l;
  if (!r.has_value(key)) {
    r.accept(key);
    return l;
  }
  const std::string expected = std::string("expected a number > 0 in ") + unit +
                               ", \"reference\", \"start\", or {\"reference\": F} / {\"start\": F} with F > 0";
  const nlohmann::json& v = r.raw(key);
  auto basis_of = [&](const std::string& s, const std::string& at) {
    if (s == "reference") {
      if (!has_reference)
        throw ConfigError(r.file() + ": " + at + ": is \"reference\" but the config has no reference section (expected a "
                          "number, \"start\", or a reference section)");
      return ConstraintLimit::Basis::reference;
    }
    if (s == "start") return ConstraintLimit::Basis::start;
    throw ConfigError(r.file() + ": " + at + ": is \"" + one_line(s) + "\" (" + expected + ")");
  };
  if (v.is_number()) {
    l.basis = ConstraintLimit::Basis::value;
    l.value = r.number(key, 0.0, JsonReader::positive());
  } else if (v.is_string()) {
    l.basis = basis_of(v.get<std::string>(), r.child_path(key));
    l.value = 1.0;
  } else if (v.is_object() && v.size() == 1) {
    JsonReader o = r.object(key);
    const std::string b = v.begin().key();
    l.basis = basis_of(b, r.child_path(key));
    l.value = o.number(b, 1.0, JsonReader::positive());
    o.finish();
  } else {
    r.fail(key, "is " + json_type_name(v) + " (" + expected + ")");
  }
  return l;
}

static nlohmann::json limit_json(const ConstraintLimit& l) {
  switch (l.basis) {
    case ConstraintLimit::Basis::value: return l.value;
    case ConstraintLimit::Basis::reference: return l.value == 1.0 ? nlohmann::json("reference") : nlohmann::json{{"reference", l.value}};
    case ConstraintLimit::Basis::start: return l.value == 1.0 ? nlohmann::json("start") : nlohmann::json{{"start", l.value}};
    case ConstraintLimit::Basis::none: break;
  }
  return nullptr;
}

static TuningSpec parse_tuning(JsonReader r, bool has_reference) {
  TuningSpec t;
  if (r.has_value("free")) {
    const auto& fr = r.raw("free");
    if (!fr.is_array() || fr.empty())
      r.fail("free", (fr.is_array() ? std::string("is an empty array") : "is " + json_type_name(fr)) +
                         " (expected a non-empty array of \"centers_e\", \"centers_de\", \"outputs\")");
    t.free_centers_e = t.free_centers_de = t.free_outputs = false;
    for (std::size_t i = 0; i < fr.size(); ++i) {
      const std::string s = fr[i].is_string() ? fr[i].get<std::string>() : std::string();
      const std::string p = r.child_path("free") + "/" + std::to_string(i);
      for (std::size_t k = 0; k < i && !s.empty(); ++k)
        if (fr[k] == fr[i])
          throw ConfigError(r.file() + ": " + p + ": \"" + s + "\" duplicates element " + std::to_string(k) +
                            " (expected each group at most once)");
      if (s == "centers_e") t.free_centers_e = true;
      else if (s == "centers_de") t.free_centers_de = true;
      else if (s == "outputs") t.free_outputs = true;
      else {
        const std::string near = closest_name(s, {"centers_e", "centers_de", "outputs"});
        throw ConfigError(r.file() + ": " + p + ": is " + (fr[i].is_string() ? "\"" + s + "\"" : json_type_name(fr[i])) +
                          " (expected \"centers_e\", \"centers_de\" or \"outputs\")" +
                          (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
      }
    }
  } else {
    r.accept("free");
  }
  t.odd = r.choice("symmetry", "odd", {"odd", "free"}) == "odd";
  {
    JsonReader b = r.object("bounds");
    t.max_center_e = b.number("max_center_e", 0.0, JsonReader::non_negative());
    t.max_center_de = b.number("max_center_de", 0.0, JsonReader::non_negative());
    t.max_output = b.number("max_output", 0.0, JsonReader::non_negative());
    t.min_gap_fraction = b.number("min_gap_fraction", 0.002, {0.0, 0.5, true, true});
    b.finish();
  }
  t.order_constraints = r.boolean("order_constraints", false);
  t.w_chattering = r.number("w_chattering", 0.0, JsonReader::non_negative());
  t.w_effort = r.number("w_effort", 0.0, JsonReader::non_negative());
  t.divergence_penalty = r.number("divergence_penalty", 1.0, JsonReader::positive());
  if (r.has_value("constraints")) {
    JsonReader k = r.object("constraints");
    t.chattering_max = parse_limit(k, "chattering_max", "V/s", has_reference);
    t.effort_max = parse_limit(k, "effort_max", "V^2", has_reference);
    t.max_abs_e_max = parse_limit(k, "max_abs_e_max", "m", has_reference);
    k.finish();
  } else {
    r.accept("constraints");
  }
  {
    const std::uint64_t k = r.unsigned_integer("replicas", 1);
    if (k < 1 || k > 64) r.fail("replicas", "is " + std::to_string(k) + " (expected an integer from 1 to 64)");
    t.replicas = static_cast<int>(k);
  }
  {
    const std::uint64_t n = r.unsigned_integer("continuation", 0);
    if (n == 1 || n > 100) r.fail("continuation", "is " + std::to_string(n) + " (expected 0 = off, or 2 to 100 levels)");
    t.continuation = static_cast<int>(n);
    if (n > 0 && !t.chattering_max.set())
      r.fail("continuation", "is " + std::to_string(n) + " without a chattering limit (expected /tuning/constraints/chattering_max too)");
  }
  const std::string agg = r.choice("replica_aggregate", "median", {"median", "mean", "max"});
  t.replica_aggregate = agg == "mean" ? ReplicaAggregate::mean : agg == "max" ? ReplicaAggregate::max : ReplicaAggregate::median;
  r.finish();
  return t;
}

static Config parse_config_at(const nlohmann::json& j, const std::string& file, const std::string& root,
                              bool allow_scenarios) {
  JsonReader r(j, file, root);
  Config c;
  c.file = file;
  c.name = r.string("name", "");
  r.accept("description");
  c.spec.plant = parse_plant(r.object("plant"));
  c.spec.model = NominalModel(c.spec.plant);
  {
    JsonReader t = r.object("trajectory");
    const JsonReader::Range metres{-1e6, 1e6, false, false};
    c.spec.trajectory.amplitude = t.number("amplitude", 0.5, metres);
    c.spec.trajectory.omega = t.number("omega", 0.1, JsonReader::positive());
    c.spec.trajectory.offset = t.number("offset", 0.0, metres);
    const double w = c.spec.trajectory.omega;
    if (!std::isfinite(std::fabs(c.spec.trajectory.amplitude) * w * w * w))
      t.fail("omega", "is " + fmt_num(w) + " rad/s, so the third derivative amplitude*omega^3 of x_d overflows "
                      "(expected a smaller omega)");
    t.finish();
  }
  {
    JsonReader s = r.object("simulation");
    auto& sp = c.spec.sim;
    sp.dt = s.number("dt", 1e-3, JsonReader::positive());
    sp.controller_rate_hz = s.number("controller_rate_hz", 500.0, JsonReader::positive());
    const double tc = 1.0 / sp.controller_rate_hz;
    if (!std::isfinite(tc))
      s.fail("controller_rate_hz", "is " + fmt_num(sp.controller_rate_hz) +
                                       " Hz, whose period overflows (expected a number > 0 with a finite period)");
    const double ratio = tc / sp.dt;
    const double m = std::round(ratio);
    if (m > 1e6 && std::fabs(m * sp.dt - tc) <= 1e-9 * tc)
      s.fail("dt", "is " + fmt_num(sp.dt) + " s, over 1e6 plant steps per controller period " + fmt_num(tc) +
                       " s (expected a larger dt or a faster controller)");
    if (!(m >= 1 && m <= 1e6 && std::fabs(m * sp.dt - tc) <= 1e-9 * tc)) {
      std::ostringstream os;
      os.precision(12);
      os << "is " << sp.dt << " s, which does not divide the controller period " << tc
         << " s (expected dt = Tc/m for a whole m >= 1)";
      s.fail("dt", os.str());
    }
    sp.horizon_s = s.number("horizon_s", 2.0 * M_PI / c.spec.trajectory.omega, JsonReader::positive());
    // A horizon the file does not give is one period of x_d: its errors blame omega.
    const bool horizon_given = s.has("horizon_s");
    auto fail_horizon = [&](const std::string& tail) {
      if (horizon_given) s.fail("horizon_s", "is " + fmt_num(sp.horizon_s) + " s, " + tail + ")");
      throw ConfigError(file + ": " + r.child_path("trajectory") + "/omega: is " + fmt_num(c.spec.trajectory.omega) +
                        " rad/s, so the default horizon_s = 2*pi/omega = " + fmt_num(sp.horizon_s) + " s is " + tail +
                        ", a larger omega or an explicit horizon_s)");
    };
    if (sp.horizon_s / tc > 1e8) fail_horizon("over 1e8 controller periods (expected a shorter horizon");
    if (std::floor(sp.horizon_s / tc + 1e-9) * m > 1e9)
      fail_horizon("over 1e9 plant steps of dt = " + fmt_num(sp.dt) + " s (expected a shorter horizon, a larger dt");
    sp.t_start = s.number("t_start", 0.0, JsonReader::non_negative());
    if (!(sp.t_start < sp.horizon_s)) {
      std::ostringstream os;
      os << "is " << sp.t_start << " s (expected below horizon_s = " << sp.horizon_s << " s)";
      s.fail("t_start", os.str());
    }
    // Bounded so that the metric sums stay finite (e^2, u^2 over up to 1e8 samples).
    sp.x_limit = s.number("x_limit", 10.0, {0.0, 1e6, true, false});
    sp.u_limit = s.number("u_limit", 1e6, {0.0, 1e12, true, false});
    s.finish();
  }
  {
    // The random supply profile draws floor(t/hold_s) as a 64-bit integer.
    const auto& sf = c.spec.plant.supply;
    // sin(2*pi*f*t + phase) over the horizon: 2*pi*f*t must stay finite (f = 1e308 is inf).
    if (sf.profile == FluctuationProfile::sine && !std::isfinite(2.0 * M_PI * sf.frequency_hz * c.spec.sim.horizon_s + sf.phase))
      throw ConfigError(file + ": " + r.child_path("plant") + "/supply_fluctuation/frequency_hz: is " + fmt_num(sf.frequency_hz) +
                        " Hz, so 2*pi*f*t overflows within horizon_s = " + fmt_num(c.spec.sim.horizon_s) +
                        " s (expected a frequency of sensible magnitude)");
    if (sf.profile == FluctuationProfile::random && !(c.spec.sim.horizon_s / sf.hold_s < 1e15))
      throw ConfigError(file + ": " + r.child_path("plant") + "/supply_fluctuation/hold_s: is " + fmt_num(sf.hold_s) +
                        " s, over 1e15 draws in horizon_s = " + fmt_num(c.spec.sim.horizon_s) +
                        " s (expected a longer hold time)");
  }
  {
    const double tau = c.spec.plant.valve_time_constant_s;
    if (tau > 0.0 && tau < c.spec.sim.dt)
      throw ConfigError(file + ": " + r.child_path("plant") + "/valve_time_constant_s: is " + fmt_num(tau) +
                        " s, below simulation.dt = " + fmt_num(c.spec.sim.dt) +
                        " s (expected 0 for an ideal valve, or a time constant of at least dt)");
  }
  if (!r.has_value("controller")) r.fail_missing("controller", "an object with \"type\": \"fl\" or \"sm\"");
  c.spec.controller = parse_controller(r.object("controller"));
  if (r.has_value("fuzzy")) c.fuzzy = parse_fuzzy(r.object("fuzzy"), c.spec.controller.type);
  else r.accept("fuzzy");
  if (r.has_value("reference")) c.reference = parse_fuzzy(r.object("reference"), c.spec.controller.type);
  else r.accept("reference");
  c.tuning = parse_tuning(r.object("tuning"), c.reference.has_value());
  if (allow_scenarios && r.has_value("scenarios")) {
    const nlohmann::json base = to_json(c);  // before scenarios_json is set: the nominal config
    c.scenarios_json = r.raw("scenarios");
    const std::string sp = r.child_path("scenarios");
    c.scenarios = parse_scenarios(c.scenarios_json, base, file, sp);
    auto build = [&](const std::vector<Scenario>& group, const std::string& gname, std::vector<NamedSpec>& out) {
      for (std::size_t i = 0; i < group.size(); ++i) {
        out.push_back({group[i].name, scenario_spec(base, group[i].overrides, file, sp + "/" + gname + "/" + std::to_string(i))});
      }
    };
    if (c.scenarios.include_nominal) c.train.push_back({"nominal", c.spec});
    build(c.scenarios.train, "train", c.train);
    build(c.scenarios.validation, "validation", c.validation);
    if (c.train.empty()) c.train.push_back({"nominal", c.spec});
  } else {
    if (!allow_scenarios && r.has_value("scenarios")) r.fail("scenarios", "cannot nest (expected scenarios at the top level only)");
    r.accept("scenarios");
    c.train.push_back({"nominal", c.spec});
  }
  r.finish();
  return c;
}

SimSpec scenario_spec(const nlohmann::json& base, const nlohmann::json& overrides, const std::string& file,
                      const std::string& path) {
  return parse_config_at(apply_overrides(base, overrides), file, path, false).spec;
}

nlohmann::json scenario_base(const Config& c) {
  nlohmann::json j = to_json(c);
  j.erase("scenarios");
  return j;
}

Config parse_config(const nlohmann::json& j_in, const std::string& file) {
  const bool is_result = j_in.is_object() && j_in.contains("config") && j_in.contains("tool");
  const nlohmann::json& j = is_result ? j_in.at("config") : j_in;
  return parse_config_at(j, file, is_result ? "/config" : "", true);
}

Config load_config(const std::string& file) { return parse_config(read_json_file(file), file); }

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
  return j;
}

nlohmann::json to_json(const Config& c) {
  const auto& p = c.spec.plant;
  nlohmann::json j;
  if (!c.name.empty()) j["name"] = c.name;
  j["plant"] = {{"Mt", p.Mt}, {"Vt", p.Vt}, {"Ap", p.Ap}, {"Ks", p.Ks}, {"Bt", p.Bt}, {"beta", p.beta},
                {"Ctp", p.Ctp}, {"Cd", p.Cd}, {"w", p.w}, {"rho", p.rho}, {"Ps", p.Ps}, {"kv", p.kv},
                {"u_max", p.u_max},
                {"dead_zone", {{"delta_l", p.dead_zone.delta_l}, {"delta_r", p.dead_zone.delta_r},
                               {"m_l", p.dead_zone.m_l}, {"m_r", p.dead_zone.m_r}}},
                {"supply_fluctuation", {{"profile", name_of(p.supply.profile)}, {"amplitude", p.supply.amplitude},
                                        {"frequency_hz", p.supply.frequency_hz}, {"phase", p.supply.phase},
                                        {"hold_s", p.supply.hold_s}, {"seed", p.supply.seed}}}};
  // The optional terms only when used, so the study's configs (and their hashes) stay as they were.
  if (!standard_plant(p) || p.coulomb_friction_width_mps != PlantParams{}.coulomb_friction_width_mps) {
    j["plant"]["valve_time_constant_s"] = p.valve_time_constant_s;
    j["plant"]["coulomb_friction_N"] = p.coulomb_friction_N;
    j["plant"]["coulomb_friction_width_mps"] = p.coulomb_friction_width_mps;
  }
  const auto& t = c.spec.trajectory;
  j["trajectory"] = {{"amplitude", t.amplitude}, {"omega", t.omega}, {"offset", t.offset}};
  const auto& s = c.spec.sim;
  j["simulation"] = {{"dt", s.dt}, {"controller_rate_hz", s.controller_rate_hz}, {"horizon_s", s.horizon_s},
                     {"t_start", s.t_start}, {"x_limit", s.x_limit}, {"u_limit", s.u_limit}};
  const auto& k = c.spec.controller;
  j["controller"] = {{"type", name_of(k.type)}, {"lambda", k.lambda}, {"switching", name_of(k.switching)},
                     {"K", k.K}, {"phi", k.phi}};
  if (k.gains_explicit) j["controller"]["gains"] = {{"k0", k.k0}, {"k1", k.k1}, {"k2", k.k2}};
  j["fuzzy"] = c.fuzzy ? to_json(*c.fuzzy) : nlohmann::json(nullptr);
  if (c.reference) j["reference"] = to_json(*c.reference);
  const auto& u = c.tuning;
  nlohmann::json free = nlohmann::json::array();
  if (u.free_centers_e) free.push_back("centers_e");
  if (u.free_centers_de) free.push_back("centers_de");
  if (u.free_outputs) free.push_back("outputs");
  j["tuning"] = {{"free", free}, {"symmetry", u.odd ? "odd" : "free"},
                 {"bounds", {{"max_center_e", u.max_center_e}, {"max_center_de", u.max_center_de},
                             {"max_output", u.max_output}, {"min_gap_fraction", u.min_gap_fraction}}},
                 {"order_constraints", u.order_constraints}, {"w_chattering", u.w_chattering},
                 {"w_effort", u.w_effort}, {"divergence_penalty", u.divergence_penalty}};
  // Written only when used, so that the configs that leave them out keep their config hash.
  if (u.has_constraints()) {
    nlohmann::json k = nlohmann::json::object();
    if (u.chattering_max.set()) k["chattering_max"] = limit_json(u.chattering_max);
    if (u.effort_max.set()) k["effort_max"] = limit_json(u.effort_max);
    if (u.max_abs_e_max.set()) k["max_abs_e_max"] = limit_json(u.max_abs_e_max);
    j["tuning"]["constraints"] = k;
  }
  if (u.replicas != 1) j["tuning"]["replicas"] = u.replicas;
  if (u.continuation != 0) j["tuning"]["continuation"] = u.continuation;
  if (u.replica_aggregate != ReplicaAggregate::median) j["tuning"]["replica_aggregate"] = name_of(u.replica_aggregate);
  if (!c.scenarios_json.is_null()) j["scenarios"] = c.scenarios_json;
  return j;
}

}  // namespace ehs
