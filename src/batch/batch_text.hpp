#pragma once
// Private to src/batch: the text the batch's parts share (numbers and quotes in messages, the
// unknown-method message, and the cells its summaries read from tuned-result documents).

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

inline const nlohmann::json* at(const nlohmann::json& j, const char* pointer) {
  if (!j.is_object()) return nullptr;
  const nlohmann::json::json_pointer p(pointer);
  if (!j.contains(p)) return nullptr;
  return &j.at(p);
}

inline nlohmann::json number_at(const nlohmann::json& j, const char* pointer) {
  const nlohmann::json* v = at(j, pointer);
  return v && v->is_number() ? *v : nlohmann::json(nullptr);
}

/// The number at `pointer` in a result document, or none (batch summary and Pareto document).
inline std::optional<double> opt_number(const nlohmann::json& res, const char* pointer) {
  const nlohmann::json v = number_at(res, pointer);
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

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
