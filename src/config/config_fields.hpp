#pragma once
/// \file
/// Private to the config: the field lists of the top level, `trajectory` and `simulation`, which
/// config.cpp parses (its number keys read through these rows).

#include <cmath>
#include <vector>

#include "field_list.hpp"

namespace ehs::fields {

namespace trajectory {
inline constexpr NumberRange kMetres{-1e6, 1e6, false, false};
inline constexpr NumberField amplitude{"amplitude", "m", 0.5, kMetres, "amplitude A of the reference x_d = offset + A sin(omega t)"};
inline constexpr NumberField omega{"omega", "rad/s", 0.1, NumberRange::positive(), "angular frequency of x_d (A omega^3 must stay finite)"};
inline constexpr NumberField offset{"offset", "m", 0.0, kMetres, "offset of x_d"};
}  // namespace trajectory

namespace simulation {
inline constexpr NumberField dt{"dt", "s", 1e-3, NumberRange::positive(),
                                "RK4 step of the plant; must divide the controller period (Tc = m dt, 1 <= m <= 1e6)"};
inline constexpr NumberField controller_rate_hz{"controller_rate_hz", "Hz", 500.0, NumberRange::positive(),
                                                "controller sampling rate (zero-order hold between samples)"};
/// horizon_s: its default is one period of x_d (2 pi / omega), so its row is written by hand below.
inline constexpr NumberRange kHorizon = NumberRange::positive();
inline constexpr NumberField t_start{"t_start", "s", 0.0, NumberRange::non_negative(),
                                     "start of the metric window (below horizon_s)"};
// Bounded so that the metric sums stay finite (e^2, u^2 over up to 1e8 samples).
inline constexpr NumberField x_limit{"x_limit", "m", 10.0, {0.0, 1e6, true, false}, "|x| beyond this ends the run as diverged"};
inline constexpr NumberField u_limit{"u_limit", "V", 1e6, {0.0, 1e12, true, false},
                                     "|u| (commanded) beyond this ends the run as diverged"};
}  // namespace simulation

inline std::vector<ConfigField> top_rows() {
  return {
      row("/name", "string", "", "the file stem", "any string", "display name in tables and reports", "\"\"", "\"all keys\""),
      row("/description", "any", "", "none", "any JSON value (not read)", "free text for people; ignored", "\"\"",
          "\"every key of the configuration reference\""),
      row("/plant", "object", "", "the study's plant", "an object", "the valve-controlled cylinder (docs/MODEL.md section 1)", "{}"),
      row("/trajectory", "object", "", "the study's sine", "an object", "the reference x_d", "{}"),
      row("/simulation", "object", "", "1 kHz RK4, 500 Hz controller", "an object", "integration, sampling and the horizon", "{}"),
      row("/controller", "object", "", "required", "an object with `type`", "the control law (docs/MODEL.md sections 2-3)", "",
          "{}"),
      row("/fuzzy", "object or null", "", "null", "an object, or null", "the TSK compensator; absent or null: no compensation", "null",
          "{}"),
      row("/reference", "object or null", "", "none", "an object with the keys of `fuzzy`, or null",
          "a second fuzzy set (e.g. the study's heuristic one) reported beside the tuned one and usable as a constraint basis",
          "null", "{}"),
      row("/tuning", "object", "", "the `study` profile", "an object", "what is tuned, how, and under which constraints", "{}"),
      row("/scenarios", "object or null", "", "none", "an object, or null",
          "plant, trajectory or timing variations for robust tuning and held-out checks", "null", "{}"),
  };
}

inline std::vector<ConfigField> trajectory_rows() {
  using namespace trajectory;
  return {number_row("/trajectory", amplitude), number_row("/trajectory", omega), number_row("/trajectory", offset)};
}

inline std::vector<ConfigField> simulation_rows() {
  using namespace simulation;
  ConfigField horizon = row("/simulation/horizon_s", "number", "s", "2π/omega (one period of x_d)", range_text(kHorizon),
                            "horizon T of the run and of the metrics", "", "62.83185307179586");
  return {number_row("/simulation", dt), number_row("/simulation", controller_rate_hz), horizon,
          number_row("/simulation", t_start), number_row("/simulation", x_limit), number_row("/simulation", u_limit)};
}

}  // namespace ehs::fields
