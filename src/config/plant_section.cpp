#include <cmath>
#include <sstream>

#include "ehs/config/enum_names.hpp"
#include "ehs/core/format.hpp"
#include "ehs/plant/plant.hpp"
#include "plant_fields.hpp"
#include "sections.hpp"

namespace ehs {

static SupplyFluctuation parse_supply(JsonReader r) {
  SupplyFluctuation s;
  s.profile = read_enum(r, "profile", FluctuationProfile::sine, kFluctuationProfileNames);
  const std::string p = name_of(s.profile);
  s.amplitude = read_number(r, fields::supply::amplitude);
  if (s.profile != FluctuationProfile::constant && s.amplitude < 0)
    r.fail("amplitude", "is negative (expected a number in [0, 1) for the " + p + " profile)");
  s.frequency_hz = read_number(r, fields::supply::frequency_hz);
  s.phase = read_number(r, fields::supply::phase);
  s.hold_s = read_number(r, fields::supply::hold_s);
  s.seed = read_unsigned(r, fields::supply::seed);
  r.finish();
  return s;
}

PlantParams parse_plant(JsonReader r) {
  using G = PlantField::Group;
  PlantParams p;
  auto read_fields = [&](JsonReader& from, G group) {
    PlantParams::zip_fields(
        [&](const PlantField& f, double& v) {
          if (f.group == group) v = from.number(f.key(), v, f.range);
        },
        p);
  };
  read_fields(r, G::study);
  {
    JsonReader dz = r.object("dead_zone");
    read_fields(dz, G::dead_zone);
    if (p.dead_zone.delta_l > p.dead_zone.delta_r) {
      std::ostringstream os;
      os << "is " << p.dead_zone.delta_l << ", above delta_r = " << p.dead_zone.delta_r << " (expected delta_l <= delta_r)";
      dz.fail("delta_l", os.str());
    }
    dz.finish();
  }
  p.supply = parse_supply(r.object("supply_fluctuation"));
  read_fields(r, G::optional_term);  // the optional terms of real rigs (plant.hpp), off by default
  r.finish();
  // Each parameter is positive and finite, but together they can still overflow or underflow
  // (Mt = 1e-320 makes a1 infinite, kv = 1e-320 makes b zero): reject what the model cannot use.
  const PlantCoefficients c = coefficients(p);
  const double b0 = c.b_gain * std::sqrt(p.Ps);
  if (!std::isfinite(c.a0) || !std::isfinite(c.a1) || !std::isfinite(c.a2) || !std::isfinite(c.inv_Ap) ||
      !std::isfinite(b0) || !(b0 > 0.0)) {
    r.fail_here("the derived model coefficients are not all finite (a0 = " + format_g(c.a0, 12) + ", a1 = " +
                format_g(c.a1, 12) + ", a2 = " + format_g(c.a2, 12) + ", b at Ps = " + format_g(b0, 12) +
                ") (expected physical parameters of sensible magnitude giving finite a0, a1, a2 and b > 0)");
  }
  return p;
}

nlohmann::json plant_json(const PlantParams& p) {
  using G = PlantField::Group;
  nlohmann::json plant, dead_zone;
  // The optional terms only when used, so the study's configs (and their hashes) stay as they were.
  const bool optional_terms = !standard_plant(p);
  PlantParams::zip_fields(
      [&](const PlantField& f, const double& v) {
        if (f.group == G::dead_zone) dead_zone[f.key()] = v;
        else if (f.group == G::study || optional_terms) plant[f.key()] = v;
      },
      p);
  plant["dead_zone"] = dead_zone;
  plant["supply_fluctuation"] = {{"profile", name_of(p.supply.profile)}, {"amplitude", p.supply.amplitude},
                                 {"frequency_hz", p.supply.frequency_hz}, {"phase", p.supply.phase},
                                 {"hold_s", p.supply.hold_s}, {"seed", p.supply.seed}};
  return plant;
}

}  // namespace ehs
