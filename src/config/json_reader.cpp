#include "ehs/config/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ehs/core/format.hpp"
#include "ehs/io/input_file.hpp"

namespace ehs {

std::string one_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

// A last guard on the length (every quote is clipped where it is made): 2000 characters.
ConfigError::ConfigError(const std::string& what) : std::runtime_error(clip(one_line(what), 2000)) {}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

static std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string closest_name(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 3;
  for (const auto& c : candidates) {
    if (lower(c) == lower(key)) return c;
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& near) { return near.empty() ? std::string() : "; did you mean \"" + near + "\"?"; }

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string json_type_name(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

namespace {
thread_local KeyLog* g_key_log = nullptr;
}  // namespace

KeyLog::KeyLog() : previous_(g_key_log) { g_key_log = this; }
KeyLog::~KeyLog() { g_key_log = previous_; }
KeyLog* KeyLog::active() { return g_key_log; }

void JsonReader::mark(const std::string& key) {
  used_.insert(key);
  if (g_key_log) g_key_log->add(child_path(key));
}

JsonReader::JsonReader(const nlohmann::json& j, std::string file, std::string path)
    : j_(j), file_(std::move(file)), path_(std::move(path)) {
  if (!j_.is_object()) fail_here("is " + json_type_name(j_) + " (expected an object)");
}

std::string JsonReader::child_path(const std::string& key) const { return path_ + "/" + pointer_escape(clip(key)); }

void JsonReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_ + ": " + child_path(key) + ": " + what);
}

void JsonReader::fail_here(const std::string& what) const {
  throw ConfigError(file_ + ": " + (path_.empty() ? std::string("/") : path_) + ": " + what);
}

void JsonReader::fail_missing(const std::string& key, const std::string& expected) const {
  if (const auto* v = find(key)) fail(key, "is " + json_type_name(*v) + " (expected " + expected + ")");  // e.g. null
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    const std::string& k = it.key();
    if (k.empty() || k[0] == '_' || k == key || used_.count(k)) continue;
    if (closest_name(k, {key}) == key)
      fail(k, "unknown key; did you mean \"" + key + "\"? (" + key + " is missing: expected " + expected + ")");
  }
  fail(key, "missing (expected " + expected + ")");
}

const nlohmann::json* JsonReader::find(const std::string& key) const {
  auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

bool JsonReader::has(const std::string& key) const { return find(key) != nullptr; }
bool JsonReader::has_value(const std::string& key) const {
  const auto* v = find(key);
  return v && !v->is_null();
}

static std::string fmt(double v) { return format_g(v, 12); }

static std::string describe(const JsonReader::Range& r) {
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (lo && !hi) return std::string(r.lo_open ? "a number > " : "a number >= ") + fmt(r.lo);
  if (!lo && hi) return std::string(r.hi_open ? "a number < " : "a number <= ") + fmt(r.hi);
  if (lo && hi)
    return "a number in " + std::string(r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + (r.hi_open ? ")" : "]");
  return "a finite number";
}

static bool in_range(double v, const JsonReader::Range& r) {
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return false;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return false;
  return true;
}

double JsonReader::number_required(const std::string& key, Range r) {
  mark(key);
  const auto* v = find(key);
  if (!v) fail_missing(key, describe(r));
  if (!v->is_number()) fail(key, "is " + json_type_name(*v) + " (expected " + describe(r) + ")");
  const double x = v->get<double>();
  if (!std::isfinite(x)) fail(key, "is not finite (expected " + describe(r) + ")");
  if (!in_range(x, r)) fail(key, "is " + fmt(x) + " (expected " + describe(r) + ")");
  return x;
}

double JsonReader::number(const std::string& key, double def, Range r) {
  if (!has(key)) {
    mark(key);
    return def;
  }
  return number_required(key, r);
}

std::uint64_t JsonReader::unsigned_integer(const std::string& key, std::uint64_t def) {
  mark(key);
  const auto* v = find(key);
  if (!v) return def;
  if (v->is_number_unsigned()) return v->get<std::uint64_t>();
  if (v->is_number_integer() && v->get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(v->get<std::int64_t>());
  if (v->is_number_float()) {
    const double x = v->get<double>();
    if (std::isfinite(x) && x >= 0 && x == std::floor(x) && x < 1.8446744073709552e19) return static_cast<std::uint64_t>(x);
  }
  fail(key, "is " + (v->is_number() ? fmt(v->get<double>()) : json_type_name(*v)) + " (expected a non-negative integer)");
}

bool JsonReader::boolean(const std::string& key, bool def) {
  mark(key);
  const auto* v = find(key);
  if (!v) return def;
  if (!v->is_boolean()) fail(key, "is " + json_type_name(*v) + " (expected true or false)");
  return v->get<bool>();
}

std::string JsonReader::string(const std::string& key, const std::string& def) {
  mark(key);
  const auto* v = find(key);
  if (!v) return def;
  if (!v->is_string()) fail(key, "is " + json_type_name(*v) + " (expected a string)");
  return v->get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::string& def, std::initializer_list<const char*> allowed) {
  return choice(key, def, std::vector<std::string>(allowed.begin(), allowed.end()));
}

std::string JsonReader::choice(const std::string& key, const std::string& def, const std::vector<std::string>& names) {
  const std::string s = string(key, def);
  if (std::find(names.begin(), names.end(), s) != names.end()) return s;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + ("\"" + n + "\"");
  const std::string near = closest_name(s, names);
  fail(key, "is \"" + clip(s) + "\" (expected one of " + list + ")" + did_you_mean(near));
}

std::vector<double> JsonReader::numbers(const std::string& key, const std::vector<double>& def) {
  mark(key);
  const auto* v = find(key);
  if (!v) return def;
  if (!v->is_array()) fail(key, "is " + json_type_name(*v) + " (expected an array of numbers)");
  std::vector<double> out;
  out.reserve(v->size());
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& e = (*v)[i];
    if (!e.is_number()) throw ConfigError(file_ + ": " + child_path(key) + "/" + std::to_string(i) + ": is " + json_type_name(e) + " (expected a number)");
    const double x = e.get<double>();
    if (!std::isfinite(x)) throw ConfigError(file_ + ": " + child_path(key) + "/" + std::to_string(i) + ": is not finite (expected a finite number)");
    out.push_back(x);
  }
  return out;
}

JsonReader JsonReader::object(const std::string& key) {
  mark(key);
  const auto* v = find(key);
  static const nlohmann::json empty = nlohmann::json::object();
  if (!v || v->is_null()) return JsonReader(empty, file_, child_path(key));
  if (!v->is_object()) fail(key, "is " + json_type_name(*v) + " (expected an object)");
  return JsonReader(*v, file_, child_path(key));
}

const nlohmann::json& JsonReader::raw(const std::string& key) {
  mark(key);
  static const nlohmann::json null_value;
  const auto* v = find(key);
  return v ? *v : null_value;
}

void JsonReader::finish() const {
  std::vector<std::string> known(used_.begin(), used_.end());
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    const std::string& k = it.key();
    if (!k.empty() && k[0] == '_') continue;
    if (used_.count(k)) continue;
    const std::string near = k.size() > kMaxQuote ? std::string() : closest_name(k, known);
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    fail(k, "unknown key" + did_you_mean(near) +
                " (expected one of: " + list + ")");
  }
}

}  // namespace ehs
