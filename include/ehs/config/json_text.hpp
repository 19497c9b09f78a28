#pragma once
/// \file
/// JSON text to a document, strictly: a syntax error, a number overflow (1e999), a duplicate key
/// or nesting deeper than kMaxJsonDepth is a ConfigError naming the JSON pointer where it is.

#include <nlohmann/json.hpp>
#include <string>

namespace ehs {

/// Reads and parses FILE as JSON (ConfigError on failure).
nlohmann::json read_json_file(const std::string& file);
/// Parses `text` (the contents of FILE) as JSON; a syntax error or a number overflow (1e999) is
/// a ConfigError naming the JSON pointer where it occurred.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace ehs
