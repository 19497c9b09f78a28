#include "ehs/config/json_text.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "ehs/config/json_reader.hpp"
#include "ehs/io/input_file.hpp"

namespace ehs {

namespace {

/// The strict pass over JSON text before the DOM parse (which would accept what it rejects):
/// tracks the JSON pointer of the value being parsed, to say where a syntax error or a number
/// overflow ("1e999") is, and rejects a duplicate key and nesting deeper than kMaxJsonDepth
/// (nlohmann's SAX parser is iterative, so a 70 000-deep document never reaches the recursive
/// DOM code).
class StrictSax final : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string error_path = "/";
  std::string error_what;
  int error_id = 0;  ///< nlohmann's parse error id, or kDuplicate / kTooDeep
  std::string error_token;
  static constexpr int kDuplicate = -1, kTooDeep = -2;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return push(false); }
  bool key(string_t& k) override {
    auto& l = levels_.back();
    l.key = k;
    l.pending = true;
    if (!l.keys.insert(k).second) {
      error_path = path();
      error_id = kDuplicate;
      return false;
    }
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override { return push(true); }
  bool end_array() override {
    levels_.pop_back();
    return value();
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    error_path = path();
    // A number that goes on as something else ("0x10", "1.5.2"): the 0 was taken as the value
    // of the key just read, which is where the error is.
    const std::string msg = ex.what();
    const bool bad_number = !last_token.empty() && (std::isdigit(static_cast<unsigned char>(last_token[0])) || last_token[0] == '-') &&
                            last_token.find_first_not_of("0123456789+-.eE") != std::string::npos &&
                            msg.find("invalid literal") != std::string::npos;
    if (bad_number && !levels_.empty() && !levels_.back().array && !levels_.back().pending && !levels_.back().key.empty())
      error_path = clip((error_path == "/" ? std::string() : error_path) + "/" + pointer_escape(clip(levels_.back().key, 40)), 160);
    error_id = ex.id;
    error_token = clip(last_token);
    error_what = ex.what();
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    if (const auto pos = error_what.find("] "); pos != std::string::npos) error_what = error_what.substr(pos + 2);
    error_what = clip(error_what, 240);
    return false;
  }

 private:
  struct Level {
    bool array;
    std::size_t index;
    std::string key;
    bool pending;  ///< object: a key was read and its value is not complete yet
    std::set<std::string> keys;
  };
  bool push(bool array) {
    if (levels_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      error_path = path();
      error_id = kTooDeep;
      return false;
    }
    levels_.push_back({array, 0, {}, array, {}});
    return true;
  }
  std::string path() const {
    std::string p;
    for (const auto& l : levels_) {
      if (l.array) p += "/" + std::to_string(l.index);
      else if (l.pending) p += "/" + pointer_escape(clip(l.key, 40));
      else break;
    }
    return p.empty() ? "/" : clip(p, 160);
  }
  bool value() {
    if (!levels_.empty()) {
      if (levels_.back().array) ++levels_.back().index;
      else levels_.back().pending = false;
    }
    return true;
  }
  std::vector<Level> levels_;
};

}  // namespace

nlohmann::json read_json_file(const std::string& file) {
  return parse_json_text(read_input_file(file, "a readable JSON file", kMaxJsonBytes), file);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError(file + ": /: is empty (expected a JSON object)");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw ConfigError(file + ":" + std::to_string(line) + ": /: not valid JSON: a NUL byte at offset " + std::to_string(nul) +
                      " (expected UTF-8 text without NUL bytes)");
  }
  StrictSax t;
  if (!nlohmann::json::sax_parse(text, &t)) {
    if (t.error_id == StrictSax::kDuplicate)
      throw ConfigError(file + ": " + t.error_path + ": duplicate key (expected each key at most once in an object)");
    if (t.error_id == StrictSax::kTooDeep)
      throw ConfigError(file + ": " + t.error_path + ": nests deeper than " + std::to_string(kMaxJsonDepth) +
                        " arrays and objects (expected at most " + std::to_string(kMaxJsonDepth) + " levels)");
    if (t.error_id == 406)  // number overflow: 1e999 and the like
      throw ConfigError(file + ": " + t.error_path + ": is not finite: " + t.error_token +
                        " overflows a double (expected a finite number)");
    throw ConfigError(file + ": " + t.error_path + ": not valid JSON: " +
                      (t.error_what.empty() ? std::string("parse error") : t.error_what));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // not reached: the strict pass accepted it
    throw ConfigError(file + ": /: not valid JSON: " + clip(e.what(), 240));
  }
}

}  // namespace ehs
