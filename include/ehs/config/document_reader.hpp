#pragma once
/// \file
/// Reading back a document ehstune wrote (a tuned result, a sweep): every member it reads is
/// checked, and a wrong document is a ConfigError naming the file, the JSON path and what was
/// there: `r.json: /seed: is a string, not an integer (expected the JSON that `ehstune tune`
/// writes)`. The config's own reader (JsonReader) is the one for files users write; this one
/// is strict in the other direction (the writer's exact types, null for a non-finite number).

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/config/json_reader.hpp"
#include "ehs/sim/metrics.hpp"

namespace ehs {

class DocumentReader {
 public:
  /// `writer` names the command whose output this is ("`ehstune tune`"); it ends every message.
  DocumentReader(const nlohmann::json& j, const std::string& file, std::string path, const char* writer)
      : j_(j), file_(file), path_(std::move(path)), writer_(writer) {}

  bool has(const std::string& k) const { return j_.is_object() && j_.contains(k); }
  DocumentReader at(const std::string& k) const {
    if (!j_.is_object()) fail("", "is " + json_type_name(j_) + ", not an object");
    if (!j_.contains(k)) fail(k, "missing");
    return {j_.at(k), file_, path_ + "/" + pointer_escape(k), writer_};
  }
  DocumentReader at(std::size_t i) const { return {j_.at(i), file_, path_ + "/" + std::to_string(i), writer_}; }
  std::size_t size() const {
    if (!j_.is_array()) fail("", "is " + json_type_name(j_) + ", not an array");
    return j_.size();
  }
  /// A number; null reads as NaN (the writer's non-finite value).
  double num() const {
    if (j_.is_null()) return NAN;
    if (!j_.is_number()) fail("", "is " + json_type_name(j_) + ", not a number");
    return j_.get<double>();
  }
  double num(const std::string& k) const { return at(k).num(); }
  std::optional<double> opt_num(const std::string& k) const {
    return has(k) ? std::optional<double>(num(k)) : std::nullopt;
  }
  std::vector<double> nums(const std::string& k) const {
    const DocumentReader a = at(k);
    std::vector<double> v;
    for (std::size_t i = 0; i < a.size(); ++i) v.push_back(a.at(i).num());
    return v;
  }
  /// A number as the writer wrote it (an integer stays an integer).
  nlohmann::json number_value() const {
    if (!j_.is_number()) fail("", "is " + json_type_name(j_) + ", not a number");
    return j_;
  }
  template <class Int>
  Int integer(const std::string& k) const {
    const DocumentReader v = at(k);
    if (!v.j_.is_number_integer()) v.fail("", "is " + json_type_name(v.j_) + ", not an integer");
    return v.j_.get<Int>();
  }
  std::size_t index() const {
    if (!j_.is_number_unsigned() && !(j_.is_number_integer() && j_.get<std::int64_t>() >= 0))
      fail("", "is " + json_type_name(j_) + ", not a whole number");
    return j_.get<std::size_t>();
  }
  std::size_t index(const std::string& k) const { return at(k).index(); }
  bool boolean(const std::string& k) const {
    const DocumentReader v = at(k);
    if (!v.j_.is_boolean()) v.fail("", "is " + json_type_name(v.j_) + ", not true or false");
    return v.j_.get<bool>();
  }
  std::string str() const {
    if (!j_.is_string()) fail("", "is " + json_type_name(j_) + ", not a string");
    return j_.get<std::string>();
  }
  std::string str(const std::string& k) const { return at(k).str(); }

  const nlohmann::json& raw() const { return j_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& k, const std::string& what) const {
    throw ConfigError(file_ + ": " + (path_.empty() && k.empty() ? std::string("/") : path_) +
                      (k.empty() ? "" : "/" + pointer_escape(k)) + ": " + what + " (expected the JSON that " +
                      writer_ + " writes)");
  }

 private:
  const nlohmann::json& j_;
  const std::string& file_;
  std::string path_;
  const char* writer_;
};

/// Metrics as to_json(Metrics) writes them.
inline Metrics read_metrics(const DocumentReader& r) {
  Metrics m;
  m.mse = r.num("mse");
  m.rmse = r.num("rmse");
  m.std_x = r.num("std_x");
  m.max_abs_e = r.num("max_abs_e");
  m.iae = r.num("iae");
  m.effort = r.num("effort");
  m.chattering = r.num("chattering");
  m.max_abs_u = r.num("max_abs_u");
  m.samples = r.index("samples");
  m.diverged = r.boolean("diverged");
  if (m.diverged) m.diverged_at_s = r.num("diverged_at_s");
  return m;
}

}  // namespace ehs
