#pragma once
// Private to src/batch: the text the batch's parts share (numbers and quotes in messages, the
// unknown-method message, and the cells of its summaries).

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ehs/core/format.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs::batch_text {

inline std::string g(double v, int prec = 6) { return format_g(v, prec); }

inline std::string dq(const std::string& s) { return "\"" + s + "\""; }

template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

/// A number of a tuned result as the batch summary and the Pareto document hold it: none when
/// not finite (the result document writes such a number as null).
inline std::optional<double> finite_or_none(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

inline std::string cell(const nlohmann::json& v, int prec = 5) {
  if (v.is_number_float()) return g(v.get<double>(), prec);
  if (v.is_number()) return v.dump();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return "–";
}

inline std::string cell(const std::optional<double>& v, int prec = 5) { return v ? g(*v, prec) : cell(nlohmann::json()); }

inline std::string relative_to(const std::string& file, const std::string& dir) {
  std::error_code ec;
  const std::filesystem::path rel = std::filesystem::path(file).lexically_relative(std::filesystem::path(dir));
  return rel.empty() ? file : rel.string();
}

}  // namespace ehs::batch_text
