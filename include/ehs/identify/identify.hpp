#pragma once
/// \file
/// Plant identification from measured records (`ehstune identify`).
///
/// The recorded valve command u is replayed open loop through the plant of plant.hpp (the same
/// plant_rhs/rk4_step the simulator runs, here with the free parameters as ceres::Jet), held
/// between samples (zero-order hold, as a digital controller outputs it) or interpolated
/// linearly. Each record is cut into segments of `segment_s` (multiple shooting): every segment
/// starts from its own state [x, x', x''] (and the valve spool when the valve has dynamics),
/// estimated with the parameters, so the nearly integrating plant cannot drift over a long
/// record. Ceres' Levenberg-Marquardt minimises
///
///     sum over channels c, samples i:  ((y_c,model(t_i) - y_c,i) / sigma_c)^2
///
/// with c = x (and v, PL where the data have them); sigma_c is re-estimated from the residuals
/// of a first fit, so each channel weighs by its own noise. Parameters are searched as
/// p = p0 + scale*theta inside physical bounds (kParameterTable), from several starts. Each joint
/// solve runs in rounds of a few dozen iterations with every segment's state fitted again from the
/// data between rounds, the better state kept (solve_reseeded in identify.cpp says why: it is
/// what brings far starts to the truth).
///
/// Standard errors come from the Gauss-Newton information at the optimum with the segment
/// states marginalised (Schur complement): cov(theta) = s^2 (J'J)^-1_theta, s^2 = RSS/(N - dof).
/// A parameter whose relative standard error exceeds `max_relative_se`, or that lies in a
/// numerically singular direction of J'J (one that does not change the data, or that is
/// confounded with another), is reported as not identifiable, held at its start value and the
/// others refitted without it.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/identify/data.hpp"

namespace ehs {

/// A parameter `ehstune identify` can fit: its config key and physical bounds.
struct IdentifiableParameter {
  const char* name;    ///< key under "plant" ("kv", "dead_zone.delta_l", ...)
  const char* unit;
  double lo, hi;       ///< physical bounds of the estimate
  double zero_scale;   ///< search scale when the start value is 0
  double zero_start;   ///< start used when the config's value is 0 and 0 is outside the bounds
};
/// Every parameter `--free` accepts, with its bounds (README "Identification").
const std::vector<IdentifiableParameter>& identifiable_parameters();

enum class InputHold { zero_order, linear };

struct IdentifyOptions {
  std::vector<std::string> free = {"kv", "Bt", "Ctp", "beta"};
  InputHold hold = InputHold::zero_order;
  double segment_s = 1.0;          ///< multiple-shooting segment length, s
  int starts = 3;                  ///< starts of the multi-start (the config's values first)
  int threads = 0;                 ///< Ceres threads (0 = hardware)
  int max_iterations = 500;        ///< per Levenberg-Marquardt solve
  double holdout_fraction = 0.2;   ///< last part of each record held out when no validation file
  double max_relative_se = 0.5;    ///< above this a parameter is "not identifiable"
  int scenarios = 0;               ///< > 0: add a robust "scenarios" sample (estimate ± 2 SE)
  std::uint64_t seed = 1;          ///< of that sample
  /// Checks the options; returns false with a one-line message (Ceres' Options::IsValid style).
  bool is_valid(std::string* why) const;
};

struct ParameterEstimate {
  std::string name, unit;
  double start = 0, estimate = 0;
  double std_error = 0;        ///< NaN when not identifiable
  double lo = 0, hi = 0;       ///< bounds
  bool identifiable = true;
  bool at_bound = false;
  std::string note;            ///< why it is not identifiable
};

struct ChannelFit {
  std::string channel, unit;   ///< "x" (m), "v" (m/s), "PL" (Pa)
  std::size_t samples = 0;
  double rms = 0;              ///< of the residual
  double signal_rms = 0;       ///< of the signal about its mean
  double percent() const { return signal_rms > 0 ? 100.0 * rms / signal_rms : 0.0; }
};

/// Measured and fitted signals of one record part (every k-th sample, about 2000 per record, for
/// plots); v and PL (and their model values) only where the record has them.
struct FitTrace {
  std::string file, part;      ///< part: "fit" or "validation"
  std::vector<double> t, x, x_model;
  std::vector<double> v, v_model, PL, PL_model;
};

struct IdentifyResult {
  Config fitted;               ///< the base config with the fitted plant
  std::vector<ParameterEstimate> parameters;
  std::vector<std::vector<double>> correlation;  ///< of the identifiable parameters, in order
  std::vector<ChannelFit> fit, validation;
  std::vector<std::string> validation_source;
  std::vector<FitTrace> traces;
  std::vector<double> start_costs;
  int best_start = 0;
  int segments = 0;
  int iterations = 0;
  double wall_time_s = 0;
  std::string brief_report() const;
};

/// Fits the free parameters of `base`'s plant to `data` (validation records held out whole;
/// when there are none, the last holdout_fraction of each data record). ConfigError on bad
/// options or data that cannot identify anything.
IdentifyResult identify(const Config& base, const std::vector<Record>& data, const std::vector<Record>& validation,
                        const IdentifyOptions& options);

/// The result document: {"tool", "config" (the fitted config), "identification": {...}}; a
/// config loader takes it as the fitted config.
nlohmann::json to_json(const IdentifyResult& r, const IdentifyOptions& o);

/// The autodiff Jacobian of one segment's residuals (the segment at `segment_position` in [0, 1)
/// of record `r`, parameters at 1 % above their start) against central differences (step 1e-6
/// relative): the largest difference relative to the largest entry of its column.
double jacobian_check(const Config& base, const Record& r, const IdentifyOptions& o, double segment_position);

/// Open-loop replay of record `r` from its first sample with the plant `p` (double), every
/// sample's position: for tests and the report (initial state [x0, v0, a0], spool at sat(u0)).
std::vector<double> replay_positions(const PlantParams& p, const Record& r, InputHold hold, double dt,
                                     const std::array<double, 3>& x0);

}  // namespace ehs
