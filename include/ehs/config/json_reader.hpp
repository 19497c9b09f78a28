#pragma once
/// \file
/// A validating reader over one JSON object: every access names its JSON pointer path, every
/// error is one line `FILE: /json/path: what is wrong (expected ...)`, and `finish()` rejects
/// keys nobody read (with a "did you mean" for near misses). Keys starting with '_' are comments.

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehs/core/number_range.hpp"

namespace ehs {

/// A bad input: the message is the whole one-line diagnostic (without the "ehstune: error: ").
/// Control characters in the message (a key or value quoted from the file may hold a newline)
/// are escaped, so the diagnostic is always exactly one line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what);
};

/// `s` with control characters escaped (\n, \t, \u001b, ...): safe inside a one-line message.
std::string one_line(const std::string& s);

/// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

/// Closest candidate within distance 2 (or a case-insensitive match), else "".
std::string closest_name(const std::string& key, const std::vector<std::string>& candidates);

/// `; did you mean "NEAR"?`, or "" when `near` is empty: the one spelling of the hint after an
/// unknown key or name.
std::string did_you_mean(const std::string& near);


class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string file, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  bool has(const std::string& key) const;
  /// Present and not null.
  bool has_value(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;
  /// `key` is required but absent: "missing (expected ...)", or, when an unread key of this
  /// object is a near miss of `key` ("contoller"), "unknown key; did you mean ..." at that key.
  [[noreturn]] void fail_missing(const std::string& key, const std::string& expected) const;
  std::string child_path(const std::string& key) const;

  using Range = NumberRange;
  static constexpr Range positive() { return NumberRange::positive(); }
  static constexpr Range non_negative() { return NumberRange::non_negative(); }

  double number(const std::string& key, double def, Range r = {});
  double number_required(const std::string& key, Range r = {});
  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t def);
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key, const std::string& def);
  std::string choice(const std::string& key, const std::string& def, std::initializer_list<const char*> allowed);
  /// One of `allowed`; otherwise "is "x" (expected one of "a", "b"); did you mean ...".
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& allowed);
  /// A finite number array; empty `def` and missing key gives `def`.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& def);
  /// Sub-object reader (the key must hold an object).
  JsonReader object(const std::string& key);
  const nlohmann::json& raw(const std::string& key);
  /// Marks a key as known without reading it.
  void accept(const std::string& key) { mark(key); }
  /// Rejects every key that was not read.
  void finish() const;

 private:
  const nlohmann::json* find(const std::string& key) const;
  /// `key` is known here (read, defaulted or accepted); also recorded by an active KeyLog.
  void mark(const std::string& key);
  const nlohmann::json& j_;
  std::string file_, path_;
  std::set<std::string> used_;
};

/// Records, while it lives, the JSON pointer of every key that any JsonReader on this thread
/// reads, defaults or accepts: the configuration reference's field lists are checked against it
/// (tests/config_reference_test.cpp). Parsing does not depend on it. Logs nest: the innermost
/// one records.
class KeyLog {
 public:
  KeyLog();
  ~KeyLog();
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;
  const std::set<std::string>& keys() const { return keys_; }
  /// The active log of this thread, or nullptr.
  static KeyLog* active();
  void add(const std::string& pointer) { keys_.insert(pointer); }

 private:
  std::set<std::string> keys_;
  KeyLog* previous_;
};

/// The JSON pointer escape of one key (~ -> ~0, / -> ~1).
std::string pointer_escape(const std::string& key);

/// Describes the JSON type of a value for messages ("a string", "an array", ...).
std::string json_type_name(const nlohmann::json& v);

}  // namespace ehs
