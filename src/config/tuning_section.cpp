#include "ehs/config/enum_names.hpp"
#include "sections.hpp"
#include "tuning_fields.hpp"

#include <limits>

namespace ehs {

/// One limit of tuning.constraints: a number > 0, "reference", "start", {"reference": F} /
/// {"start": F} with a factor F > 0, or false (no limit); absent: `def` (the profile's).
static ConstraintLimit parse_limit(JsonReader& r, const std::string& key, const char* unit, bool has_reference,
                                   const ConstraintLimit& def) {
  ConstraintLimit l;
  if (!r.has_value(key)) {
    r.accept(key);
    return def;
  }
  const std::string expected = std::string("expected a number > 0 in ") + unit +
                               ", \"reference\", \"start\", {\"reference\": F} / {\"start\": F} with F > 0, or false";
  const nlohmann::json& v = r.raw(key);
  if (v.is_boolean() && !v.get<bool>()) {
    r.accept(key);
    return l;
  }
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

/// The built-in value of every key the profile sets (see TuningProfile).
static TuningSpec profile_defaults(TuningProfile p, const TuningContext& cx) {
  TuningSpec t;
  t.profile = p;
  if (p == TuningProfile::deploy) {
    // results/deploy/README.md: free symmetry wins every odd/free pair; the chattering and
    // effort limits make the tuned set one an engineer would deploy; the paired loops are
    // chaotic (8 kv replicas, median); FL + paired rules reaches the chattering limit far
    // better by climbing from the uncompensated loop (5 levels), SM's searches end on the effort
    // limit either way and one search is better there.
    t.odd = false;
    const auto basis = cx.has_reference ? ConstraintLimit::Basis::reference : ConstraintLimit::Basis::start;
    t.chattering_max = {basis, 1.0};
    t.effort_max = {basis, 1.1};
    t.replicas = cx.paired ? 8 : 1;
    t.continuation = cx.paired && cx.fl ? 6 : 0;
  }
  return t;
}

TuningSpec parse_tuning(JsonReader r, const TuningContext& cx) {
  const bool has_reference = cx.has_reference;
  const TuningSpec d = profile_defaults(read_enum(r, "profile", TuningProfile::study, kTuningProfileNames), cx);
  TuningSpec t = d;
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
                          did_you_mean(near));
      }
    }
  } else {
    r.accept("free");
  }
  t.odd = r.choice("symmetry", d.odd ? "odd" : "free", {"odd", "free"}) == "odd";
  {
    JsonReader b = r.object("bounds");
    t.max_center_e = read_number(b, fields::tuning::bounds::max_center_e);
    t.max_center_de = read_number(b, fields::tuning::bounds::max_center_de);
    t.max_output = read_number(b, fields::tuning::bounds::max_output);
    t.min_gap_fraction = read_number(b, fields::tuning::bounds::min_gap_fraction);
    b.finish();
  }
  t.order_constraints = r.boolean("order_constraints", false);
  t.w_chattering = read_number(r, fields::tuning::w_chattering);
  t.w_effort = read_number(r, fields::tuning::w_effort);
  t.divergence_penalty = read_number(r, fields::tuning::divergence_penalty);
  // Each limit given replaces the profile's, each one left out keeps it (so a batch's merge patch
  // of one limit keeps the others); false removes one, "constraints": false all of them.
  if (r.has_value("constraints") && r.raw("constraints").is_boolean() && !r.raw("constraints").get<bool>()) {
    r.accept("constraints");
    t.chattering_max = t.effort_max = t.max_abs_e_max = ConstraintLimit{};
  } else if (r.has_value("constraints")) {
    if (!r.raw("constraints").is_object())
      r.fail("constraints", "is " + json_type_name(r.raw("constraints")) +
                                " (expected an object of chattering_max, effort_max, max_abs_e_max, or false for none)");
    JsonReader k = r.object("constraints");
    t.chattering_max = parse_limit(k, "chattering_max", "V/s", has_reference, d.chattering_max);
    t.effort_max = parse_limit(k, "effort_max", "V^2", has_reference, d.effort_max);
    t.max_abs_e_max = parse_limit(k, "max_abs_e_max", "m", has_reference, d.max_abs_e_max);
    k.finish();
    t.limits_from_profile = (d.chattering_max.set() && !k.has_value("chattering_max")) ||
                            (d.effort_max.set() && !k.has_value("effort_max")) ||
                            (d.max_abs_e_max.set() && !k.has_value("max_abs_e_max"));
  } else {
    r.accept("constraints");
    t.limits_from_profile = d.has_constraints();
  }
  {
    const std::uint64_t k = r.unsigned_integer("replicas", static_cast<std::uint64_t>(d.replicas));
    if (k < 1 || k > 64) r.fail("replicas", "is " + std::to_string(k) + " (expected an integer from 1 to 64)");
    t.replicas = static_cast<int>(k);
    t.replicas_from_profile = t.replicas != 1 && !r.has_value("replicas");
  }
  {
    const std::uint64_t n = r.unsigned_integer("continuation", static_cast<std::uint64_t>(d.continuation));
    if (n == 1 || n > 100) r.fail("continuation", "is " + std::to_string(n) + " (expected 0 = off, or 2 to 100 levels)");
    t.continuation = static_cast<int>(n);
    if (!r.has_value("continuation") && !t.chattering_max.set()) t.continuation = 0;  // the profile's, without its limit
    else if (n > 0 && !t.chattering_max.set())
      r.fail("continuation", "is " + std::to_string(n) + " without a chattering limit (expected /tuning/constraints/chattering_max too)");
  }
  t.replica_aggregate = read_enum(r, "replica_aggregate", ReplicaAggregate::median, kReplicaAggregateNames);
  if (r.has_value("ceres_continuation")) {
    const nlohmann::json& v = r.raw("ceres_continuation");
    if (v.is_boolean()) {
      if (!v.get<bool>()) t.ceres_first_horizon_s = 0;
    } else if (v.is_object()) {
      JsonReader k = r.object("ceres_continuation");
      t.ceres_first_horizon_s = read_number(k, fields::tuning::ceres::first_horizon_s);
      t.ceres_horizon_factor = read_number(k, fields::tuning::ceres::factor);
      k.finish();
    } else {
      r.fail("ceres_continuation", "is " + json_type_name(v) +
                                       " (expected true, false, or {\"first_horizon_s\": s > 0, \"factor\": f > 1})");
    }
  } else {
    r.accept("ceres_continuation");
  }
  r.finish();
  return t;
}

nlohmann::json tuning_json(const TuningSpec& u) {
  nlohmann::json free = nlohmann::json::array();
  if (u.free_centers_e) free.push_back("centers_e");
  if (u.free_centers_de) free.push_back("centers_de");
  if (u.free_outputs) free.push_back("outputs");
  nlohmann::json j = {{"free", free}, {"symmetry", u.odd ? "odd" : "free"},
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
    j["constraints"] = k;
  }
  if (u.replicas != 1) j["replicas"] = u.replicas;
  if (u.continuation != 0) j["continuation"] = u.continuation;
  if (u.replica_aggregate != ReplicaAggregate::median) j["replica_aggregate"] = name_of(u.replica_aggregate);
  if (u.ceres_first_horizon_s <= 0)
    j["ceres_continuation"] = false;
  else if (u.ceres_first_horizon_s != TuningSpec::kCeresFirstHorizonS || u.ceres_horizon_factor != TuningSpec::kCeresHorizonFactor)
    j["ceres_continuation"] = {{"first_horizon_s", u.ceres_first_horizon_s}, {"factor", u.ceres_horizon_factor}};
  return j;
}

}  // namespace ehs
