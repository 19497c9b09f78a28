#include <cmath>

#include "ehs/config/enum_names.hpp"
#include "ehs/core/format.hpp"
#include "controller_fields.hpp"
#include "sections.hpp"

namespace ehs {

ControllerParams parse_controller(JsonReader r) {
  ControllerParams c;
  if (!r.has_value("type")) r.fail_missing("type", "\"fl\" or \"sm\"");
  c.type = read_enum(r, "type", ControllerType::fl, kControllerTypeNames);
  c.lambda = read_number(r, fields::controller::lambda);
  if (!std::isfinite(c.lambda * c.lambda * c.lambda))
    r.fail("lambda", "is " + format_g(c.lambda, 12) + ", so the gain lambda^3 overflows (expected a smaller lambda)");
  c.switching = read_enum(r, "switching", Switching::sat, kSwitchingNames);
  c.K = read_number(r, fields::controller::K);
  c.phi = read_number(r, fields::controller::phi);
  if (r.has_value("gains")) {
    JsonReader g = r.object("gains");
    c.gains_explicit = true;
    c.k0 = g.number_required("k0", fields::controller::kGain);
    c.k1 = g.number_required("k1", fields::controller::kGain);
    c.k2 = g.number_required("k2", fields::controller::kGain);
    if (!(c.k2 * c.k1 > c.k0)) g.fail_here("p^3 + k2 p^2 + k1 p + k0 is not Hurwitz (expected k2*k1 > k0)");
    g.finish();
  } else {
    r.accept("gains");
  }
  r.finish();
  return c;
}

nlohmann::json controller_json(const ControllerParams& k) {
  nlohmann::json j = {{"type", name_of(k.type)}, {"lambda", k.lambda}, {"switching", name_of(k.switching)},
                      {"K", k.K}, {"phi", k.phi}};
  if (k.gains_explicit) j["gains"] = {{"k0", k.k0}, {"k1", k.k1}, {"k2", k.k2}};
  return j;
}

}  // namespace ehs
