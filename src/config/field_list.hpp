#pragma once
/// \file
/// Private to the config: the building blocks of the section field lists (*_fields.hpp). A
/// numeric key is a `NumberField` that its parser reads through `read_number`, so the key, its
/// default and its accepted range are written once, for the parser and for the reference alike;
/// every other key is a `ConfigField` row next to the parser that reads it.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ehs/config/config_reference.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/core/number_range.hpp"

namespace ehs {

/// A number key with a fixed default.
struct NumberField {
  const char* key;    ///< within its object
  const char* unit;   ///< "" when dimensionless
  double def;         ///< the value when the key is absent
  NumberRange range;  ///< what the parser accepts
  const char* doc;    ///< one line for the reference
};

/// A non-negative integer key with a fixed default.
struct UnsignedField {
  const char* key;
  std::uint64_t def;
  const char* accepted;
  const char* doc;
};

inline double read_number(JsonReader& r, const NumberField& f) { return r.number(f.key, f.def, f.range); }
inline std::uint64_t read_unsigned(JsonReader& r, const UnsignedField& f) { return r.unsigned_integer(f.key, f.def); }

/// The accepted range in words: "> 0", ">= 0", "[-1e+06, 1e+06]", "any finite number".
std::string range_text(const NumberRange& r);
/// A number as the reference prints it (shortest round-trip form).
std::string number_text(double v);

/// Rows: `parent` is the JSON pointer of the object the key lives in ("" for the root).
ConfigField number_row(const std::string& parent, const NumberField& f, const std::string& default_text = "");
ConfigField unsigned_row(const std::string& parent, const UnsignedField& f);
/// A row of any other kind; `default_json` is the JSON text of the default ("" when none spells
/// it), `example` the JSON text of a valid value ("" = the default).
ConfigField row(const std::string& path, const std::string& type, const std::string& unit,
                const std::string& default_text, const std::string& accepted, const std::string& doc,
                const std::string& default_json, const std::string& example = "");

/// The names of an enum table (enum_names.hpp) as the reference lists them: `"a"`, `"b"`.
template <class Table>
std::string names_text(const Table& table) {
  std::string s;
  for (const auto& e : table) s += (s.empty() ? "" : ", ") + std::string("`\"") + e.name + "\"`";
  return s;
}

/// The rows of `block` again under `to` instead of `from`, marked repeated (the reference shows
/// them once): `/reference` has the keys of `/fuzzy`.
std::vector<ConfigField> repeat_under(const std::vector<ConfigField>& block, const std::string& from,
                                      const std::string& to);

}  // namespace ehs
