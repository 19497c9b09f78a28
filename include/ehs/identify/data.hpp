#pragma once
/// \file
/// Measured records for `ehstune identify`: CSV with a header row naming the columns.
///
///     t (s), u (valve command, V), x (position, m)       required
///     v (velocity, m/s), PL (load pressure, Pa), Ps (supply pressure, Pa)   optional
///
/// Other columns are ignored. A file written by `ehstune simulate --trace` (header
/// t,x,x_d,e,de,u,v,Ps) is read as is; there `v` is the valve command, not a velocity, so it is
/// not used. Rows are strictly increasing in t, at least kMinRate apart on average and never
/// more than 1/kMinRate apart; every cell a finite decimal number. Anything else is a
/// DataError "FILE:LINE: column: what (expected ...)".

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehs/config/json_reader.hpp"

namespace ehs {

/// A bad data file: a ConfigError (one line, exit 2 in the CLI).
class DataError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct Record {
  std::string file;
  std::vector<double> t, u, x, v, PL, Ps;  ///< v, PL, Ps empty when the file has no such column
  bool from_trace = false;                 ///< written by `ehstune simulate --trace`
  std::size_t size() const { return t.size(); }
  double duration_s() const { return t.empty() ? 0.0 : t.back() - t.front(); }
};

inline constexpr double kMinRateHz = 100.0;         ///< slowest sample rate accepted
inline constexpr std::size_t kMinSamples = 100;     ///< shortest record accepted
inline constexpr std::size_t kMaxSamples = 5000000;  ///< longest record accepted (5 M rows: 83 min at 1 kHz)

/// Reads and checks one record.
Record read_record(const std::string& file);
/// Parses CSV text (for tests); `file` names it in messages.
Record parse_record(const std::string& text, const std::string& file);

/// The last `fraction` of a record (by time), and the rest: for a held-out validation segment.
void split_record(const Record& r, double fraction, Record& fit, Record& held_out);

}  // namespace ehs
