#pragma once
/// \file
/// The configuration reference: every key a config may hold, one row each, gathered from the
/// field lists beside the section parsers (src/config/*_fields.hpp; the plant's rows come from
/// `BasicPlantParams::zip_fields`). `scripts/gen-docs.sh` writes docs/reference/config.md from
/// `config_reference_markdown()`, and tests/config_reference_test.cpp holds the lists to the
/// parsers: every listed key is read, every key read is listed, every listed default is the
/// parser's.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ehs {

/// One key of a config.
struct ConfigField {
  std::string path;          ///< JSON pointer from the config root: "/trajectory/amplitude"
  std::string type;          ///< JSON type: "number", "integer", "string", "boolean", "object", "array", ...
  std::string unit;          ///< "" when the value has no unit
  std::string default_text;  ///< the default as the reference prints it ("0.5", "2π/omega", "none")
  std::string accepted;      ///< the values the parser accepts, in words
  std::string doc;           ///< one line
  /// The default spelt as JSON: a config with the key set to it parses exactly as without the key.
  /// Empty when no value spells the default (derived from other keys, or "absent").
  std::optional<nlohmann::json> default_value;
  nlohmann::json example;  ///< a valid value (the all-keys config of the test is made of these)
  /// The value is taken whole: keys inside it are data (a range's config key, a limit's basis),
  /// not config keys of their own.
  bool opaque = false;
  /// The same keys as an earlier block (`/reference` as `/fuzzy`, `/scenarios/validation` as
  /// `/scenarios/train`): listed for the tests, shown once in the reference.
  bool repeated = false;
  /// On the first row of a repeated block: the path of the block it repeats.
  std::string same_as;
};

/// Every key, parents before their children, in the order of the reference.
std::vector<ConfigField> config_fields();

/// docs/reference/config.md.
std::string config_reference_markdown();

}  // namespace ehs
