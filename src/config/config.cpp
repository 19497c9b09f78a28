#include "ehs/config/config.hpp"

#include <cmath>
#include <sstream>

#include "ehs/core/format.hpp"
#include "config_fields.hpp"
#include "sections.hpp"

namespace ehs {

static Config parse_config_at(const nlohmann::json& j, const std::string& file, const std::string& root,
                              bool allow_scenarios) {
  JsonReader r(j, file, root);
  Config c;
  c.file = file;
  c.root = root;
  c.name = r.string("name", "");
  r.accept("description");
  c.spec.plant = parse_plant(r.object("plant"));
  c.spec.model = NominalModel(c.spec.plant);
  {
    JsonReader t = r.object("trajectory");
    c.spec.trajectory.amplitude = read_number(t, fields::trajectory::amplitude);
    c.spec.trajectory.omega = read_number(t, fields::trajectory::omega);
    c.spec.trajectory.offset = read_number(t, fields::trajectory::offset);
    const double w = c.spec.trajectory.omega;
    if (!std::isfinite(std::fabs(c.spec.trajectory.amplitude) * w * w * w))
      t.fail("omega", "is " + format_g(w, 12) + " rad/s, so the third derivative amplitude*omega^3 of x_d overflows "
                      "(expected a smaller omega)");
    t.finish();
  }
  {
    JsonReader s = r.object("simulation");
    auto& sp = c.spec.sim;
    sp.dt = read_number(s, fields::simulation::dt);
    sp.controller_rate_hz = read_number(s, fields::simulation::controller_rate_hz);
    const double tc = 1.0 / sp.controller_rate_hz;
    if (!std::isfinite(tc))
      s.fail("controller_rate_hz", "is " + format_g(sp.controller_rate_hz, 12) +
                                       " Hz, whose period overflows (expected a number > 0 with a finite period)");
    const double ratio = tc / sp.dt;
    const double m = std::round(ratio);
    if (m > 1e6 && std::fabs(m * sp.dt - tc) <= 1e-9 * tc)
      s.fail("dt", "is " + format_g(sp.dt, 12) + " s, over 1e6 plant steps per controller period " + format_g(tc, 12) +
                       " s (expected a larger dt or a faster controller)");
    if (!(m >= 1 && m <= 1e6 && std::fabs(m * sp.dt - tc) <= 1e-9 * tc)) {
      std::ostringstream os;
      os.precision(12);
      os << "is " << sp.dt << " s, which does not divide the controller period " << tc
         << " s (expected dt = Tc/m for a whole m >= 1)";
      s.fail("dt", os.str());
    }
    sp.horizon_s = s.number("horizon_s", 2.0 * M_PI / c.spec.trajectory.omega, fields::simulation::kHorizon);
    // A horizon the file does not give is one period of x_d: its errors blame omega.
    const bool horizon_given = s.has("horizon_s");
    auto fail_horizon = [&](const std::string& tail) {
      if (horizon_given) s.fail("horizon_s", "is " + format_g(sp.horizon_s, 12) + " s, " + tail + ")");
      throw ConfigError(file + ": " + r.child_path("trajectory") + "/omega: is " + format_g(c.spec.trajectory.omega, 12) +
                        " rad/s, so the default horizon_s = 2*pi/omega = " + format_g(sp.horizon_s, 12) + " s is " + tail +
                        ", a larger omega or an explicit horizon_s)");
    };
    if (sp.horizon_s / tc > 1e8) fail_horizon("over 1e8 controller periods (expected a shorter horizon");
    if (std::floor(sp.horizon_s / tc + 1e-9) * m > 1e9)
      fail_horizon("over 1e9 plant steps of dt = " + format_g(sp.dt, 12) + " s (expected a shorter horizon, a larger dt");
    sp.t_start = read_number(s, fields::simulation::t_start);
    if (!(sp.t_start < sp.horizon_s)) {
      std::ostringstream os;
      os << "is " << sp.t_start << " s (expected below horizon_s = " << sp.horizon_s << " s)";
      s.fail("t_start", os.str());
    }
    sp.x_limit = read_number(s, fields::simulation::x_limit);
    sp.u_limit = read_number(s, fields::simulation::u_limit);
    s.finish();
  }
  {
    // The random supply profile draws floor(t/hold_s) as a 64-bit integer.
    const auto& sf = c.spec.plant.supply;
    // sin(2*pi*f*t + phase) over the horizon: 2*pi*f*t must stay finite (f = 1e308 is inf).
    if (sf.profile == FluctuationProfile::sine && !std::isfinite(2.0 * M_PI * sf.frequency_hz * c.spec.sim.horizon_s + sf.phase))
      throw ConfigError(file + ": " + r.child_path("plant") + "/supply_fluctuation/frequency_hz: is " + format_g(sf.frequency_hz, 12) +
                        " Hz, so 2*pi*f*t overflows within horizon_s = " + format_g(c.spec.sim.horizon_s, 12) +
                        " s (expected a frequency of sensible magnitude)");
    if (sf.profile == FluctuationProfile::random && !(c.spec.sim.horizon_s / sf.hold_s < 1e15))
      throw ConfigError(file + ": " + r.child_path("plant") + "/supply_fluctuation/hold_s: is " + format_g(sf.hold_s, 12) +
                        " s, over 1e15 draws in horizon_s = " + format_g(c.spec.sim.horizon_s, 12) +
                        " s (expected a longer hold time)");
  }
  {
    const double tau = c.spec.plant.valve_time_constant_s;
    if (tau > 0.0 && tau < c.spec.sim.dt)
      throw ConfigError(file + ": " + r.child_path("plant") + "/valve_time_constant_s: is " + format_g(tau, 12) +
                        " s, below simulation.dt = " + format_g(c.spec.sim.dt, 12) +
                        " s (expected 0 for an ideal valve, or a time constant of at least dt)");
  }
  if (!r.has_value("controller")) r.fail_missing("controller", "an object with \"type\": \"fl\" or \"sm\"");
  c.spec.controller = parse_controller(r.object("controller"));
  if (r.has_value("fuzzy")) c.fuzzy = parse_fuzzy(r.object("fuzzy"), c.spec.controller.type);
  else r.accept("fuzzy");
  if (r.has_value("reference")) c.reference = parse_fuzzy(r.object("reference"), c.spec.controller.type);
  else r.accept("reference");
  // (Without a fuzzy section nothing is tuned: check_tunable refuses it; "paired" is moot then.)
  c.tuning = parse_tuning(r.object("tuning"), {c.reference.has_value(), !c.fuzzy || c.fuzzy->rules == RuleBase::paired,
                                               c.spec.controller.type == ControllerType::fl});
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

nlohmann::json to_json(const Config& c) {
  nlohmann::json j;
  if (!c.name.empty()) j["name"] = c.name;
  j["plant"] = plant_json(c.spec.plant);
  const auto& t = c.spec.trajectory;
  j["trajectory"] = {{"amplitude", t.amplitude}, {"omega", t.omega}, {"offset", t.offset}};
  const auto& s = c.spec.sim;
  j["simulation"] = {{"dt", s.dt}, {"controller_rate_hz", s.controller_rate_hz}, {"horizon_s", s.horizon_s},
                     {"t_start", s.t_start}, {"x_limit", s.x_limit}, {"u_limit", s.u_limit}};
  j["controller"] = controller_json(c.spec.controller);
  j["fuzzy"] = c.fuzzy ? to_json(*c.fuzzy) : nlohmann::json(nullptr);
  if (c.reference) j["reference"] = to_json(*c.reference);
  j["tuning"] = tuning_json(c.tuning);
  if (!c.scenarios_json.is_null()) j["scenarios"] = c.scenarios_json;
  return j;
}

}  // namespace ehs
