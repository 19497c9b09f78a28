#pragma once
/// \file
/// The config's names of every enum, one table each: to_json writes them, the parser reads them
/// (JsonReader::enumeration: an unknown name is the standard "is "x" (expected one of ...); did
/// you mean ..." error, listing the names in table order).

#include <string>
#include <vector>

#include "ehs/config/json_reader.hpp"
#include "ehs/config/scenarios.hpp"
#include "ehs/config/tuning_spec.hpp"
#include "ehs/control/controller.hpp"
#include "ehs/fuzzy/precision.hpp"
#include "ehs/fuzzy/tsk.hpp"
#include "ehs/plant/plant.hpp"

namespace ehs {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

inline constexpr EnumName<ControllerType> kControllerTypeNames[] = {{ControllerType::fl, "fl"}, {ControllerType::sm, "sm"}};
inline constexpr EnumName<Switching> kSwitchingNames[] = {{Switching::sign, "sign"}, {Switching::sat, "sat"}};
inline constexpr EnumName<RuleBase> kRuleBaseNames[] = {{RuleBase::paired, "paired"}, {RuleBase::grid, "grid"}};
inline constexpr EnumName<TNorm> kTNormNames[] = {{TNorm::product, "product"}, {TNorm::min, "min"}};
inline constexpr EnumName<Precision> kPrecisionNames[] = {
    {Precision::f64, "double"}, {Precision::f32, "float"}, {Precision::q31, "q31"}, {Precision::q15, "q15"}};
inline constexpr EnumName<FluctuationProfile> kFluctuationProfileNames[] = {{FluctuationProfile::none, "none"},
                                                                            {FluctuationProfile::constant, "constant"},
                                                                            {FluctuationProfile::sine, "sine"},
                                                                            {FluctuationProfile::random, "random"}};
inline constexpr EnumName<Aggregate> kAggregateNames[] = {
    {Aggregate::mean, "mean"}, {Aggregate::max, "max"}, {Aggregate::cvar, "cvar"}};
inline constexpr EnumName<ReplicaAggregate> kReplicaAggregateNames[] = {
    {ReplicaAggregate::median, "median"}, {ReplicaAggregate::mean, "mean"}, {ReplicaAggregate::max, "max"}};
inline constexpr EnumName<TuningProfile> kTuningProfileNames[] = {{TuningProfile::study, "study"},
                                                                  {TuningProfile::deploy, "deploy"}};

/// The name of `v` in `table` (the first entry's when absent, which no table allows).
template <class E, std::size_t N>
constexpr const char* name_in(const EnumName<E> (&table)[N], E v) {
  for (const auto& e : table)
    if (e.value == v) return e.name;
  return table[0].name;
}

/// Reads `key` of `r` as one of the names of `table` (`def` when absent).
template <class E, std::size_t N>
E read_enum(JsonReader& r, const std::string& key, E def, const EnumName<E> (&table)[N]) {
  std::vector<std::string> names;
  for (const auto& e : table) names.push_back(e.name);
  const std::string s = r.choice(key, name_in(table, def), names);
  for (const auto& e : table)
    if (s == e.name) return e.value;
  return def;  // not reached: choice accepts only the table's names
}

inline const char* name_of(ControllerType t) { return name_in(kControllerTypeNames, t); }
inline const char* name_of(Switching s) { return name_in(kSwitchingNames, s); }
inline const char* name_of(RuleBase r) { return name_in(kRuleBaseNames, r); }
inline const char* name_of(TNorm t) { return name_in(kTNormNames, t); }
inline const char* name_of(Precision p) { return name_in(kPrecisionNames, p); }
inline const char* name_of(FluctuationProfile p) { return name_in(kFluctuationProfileNames, p); }
inline const char* name_of(ReplicaAggregate a) { return name_in(kReplicaAggregateNames, a); }
inline const char* name_of(Aggregate a) { return name_in(kAggregateNames, a); }

}  // namespace ehs
