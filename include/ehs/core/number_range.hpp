#pragma once
/// \file
/// An accepted interval of a number, open or closed at each end: what the config reader enforces
/// and what the plant's field list (BasicPlantParams::zip_fields, plant/plant.hpp) states.

#include <limits>

namespace ehs {

struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  /// (0, inf)
  static constexpr NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  /// [0, inf)
  static constexpr NumberRange non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
};

}  // namespace ehs
