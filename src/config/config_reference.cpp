#include "ehs/config/config_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "config_fields.hpp"
#include "controller_fields.hpp"
#include "ehs/core/format.hpp"
#include "field_list.hpp"
#include "fuzzy_fields.hpp"
#include "plant_fields.hpp"
#include "scenario_fields.hpp"
#include "tuning_fields.hpp"

namespace ehs {

std::string number_text(double v) {
  // The shortest %g text that reads back as v, at any precision ("250", not "2.5e+02"; "100"
  // rather than "1e2"), with the exponent written plainly ("6e-5", "7e8").
  std::string best;
  for (int p = 1; p <= 17; ++p) {
    std::string t = format_g(v, p);
    if (std::strtod(t.c_str(), nullptr) != v) continue;
    const std::size_t e = t.find('e');
    if (e != std::string::npos) {
      std::string mant = t.substr(0, e), ex = t.substr(e + 1);
      const bool neg = ex[0] == '-';
      ex = ex.substr(ex[0] == '-' || ex[0] == '+' ? 1 : 0);
      ex = ex.substr(std::min(ex.find_first_not_of('0'), ex.size() - 1));
      t = mant + "e" + (neg ? "-" : "") + ex;
    }
    const bool plain = t.find('e') == std::string::npos;
    if (best.empty() || t.size() < best.size() || (t.size() == best.size() && plain)) best = t;
  }
  return best;
}

std::string range_text(const NumberRange& r) {
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (lo && hi)
    return std::string(r.lo_open ? "(" : "[") + number_text(r.lo) + ", " + number_text(r.hi) + (r.hi_open ? ")" : "]");
  if (lo) return std::string(r.lo_open ? "> " : ">= ") + number_text(r.lo);
  if (hi) return std::string(r.hi_open ? "< " : "<= ") + number_text(r.hi);
  return "any finite number";
}

static nlohmann::json parse_text(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::logic_error("config field " + path + ": bad JSON text " + text + ": " + e.what());
  }
}

ConfigField row(const std::string& path, const std::string& type, const std::string& unit, const std::string& default_text,
                const std::string& accepted, const std::string& doc, const std::string& default_json,
                const std::string& example) {
  ConfigField f;
  f.path = path;
  f.type = type;
  f.unit = unit;
  f.default_text = default_text;
  f.accepted = accepted;
  f.doc = doc;
  if (!default_json.empty()) f.default_value = parse_text(default_json, path);
  if (!example.empty()) f.example = parse_text(example, path);
  else if (f.default_value) f.example = *f.default_value;
  else throw std::logic_error("config field " + path + ": neither a default nor an example");
  return f;
}

ConfigField number_row(const std::string& parent, const NumberField& n, const std::string& default_text) {
  const std::string def = default_text.empty() ? number_text(n.def) : default_text;
  return row(parent + "/" + n.key, "number", n.unit, def, range_text(n.range), n.doc, nlohmann::json(n.def).dump());
}

ConfigField unsigned_row(const std::string& parent, const UnsignedField& n) {
  return row(parent + "/" + n.key, "integer", "", std::to_string(n.def), n.accepted, n.doc, std::to_string(n.def));
}

std::vector<ConfigField> repeat_under(const std::vector<ConfigField>& block, const std::string& from, const std::string& to) {
  std::vector<ConfigField> out;
  for (ConfigField f : block) {
    if (f.path.rfind(from, 0) != 0) continue;
    if (f.path == from) f.same_as = from;
    f.path = to + f.path.substr(from.size());
    f.repeated = true;
    out.push_back(f);
  }
  return out;
}

std::vector<ConfigField> config_fields() {
  std::vector<ConfigField> all;
  auto add = [&all](const std::vector<ConfigField>& rows) { all.insert(all.end(), rows.begin(), rows.end()); };
  const std::vector<ConfigField> top = fields::top_rows();
  auto top_row = [&](const std::string& path) {
    for (const ConfigField& f : top)
      if (f.path == path) return f;
    throw std::logic_error("config field " + path + ": not in the top level's list");
  };
  for (const ConfigField& f : top)
    if (f.path == "/name" || f.path == "/description") all.push_back(f);
  all.push_back(top_row("/plant"));
  add(fields::plant_rows());
  all.push_back(top_row("/trajectory"));
  add(fields::trajectory_rows());
  all.push_back(top_row("/simulation"));
  add(fields::simulation_rows());
  all.push_back(top_row("/controller"));
  add(fields::controller::rows());
  all.push_back(top_row("/fuzzy"));
  const std::vector<ConfigField> fuzzy = fields::fuzzy::rows("/fuzzy");
  add(fuzzy);
  all.push_back(top_row("/reference"));
  add(repeat_under(fuzzy, "/fuzzy", "/reference"));
  all.push_back(top_row("/tuning"));
  add(fields::tuning::rows());
  all.push_back(top_row("/scenarios"));
  add(fields::scenarios::rows());
  return all;
}

namespace {

/// A table cell: '|' escaped, so the row stays a row; outside `code`, '<', '>' and '*' as
/// entities and escapes, so "x <= 1" and "a * b" read as written.
std::string cell(const std::string& s) {
  std::string out;
  bool code = false;
  for (char c : s) {
    if (c == '`') code = !code;
    if (c == '|') out += "\\|";
    else if (!code && c == '<') out += "&lt;";
    else if (!code && c == '>') out += "&gt;";
    else if (!code && c == '*') out += "\\*";
    else out += c;
  }
  return out;
}

/// "/plant/dead_zone/delta_l" -> "plant.dead_zone.delta_l".
std::string dotted(const std::string& path) {
  std::string s = path.substr(1);
  for (char& c : s)
    if (c == '/') c = '.';
  return s;
}

const char* section_title(const std::string& top) {
  if (top == "plant") return "The plant";
  if (top == "trajectory") return "The reference trajectory";
  if (top == "simulation") return "Integration, sampling and horizon";
  if (top == "controller") return "The controller";
  if (top == "fuzzy") return "The fuzzy compensator";
  if (top == "reference") return "The reference set";
  if (top == "tuning") return "Tuning";
  if (top == "scenarios") return "Scenarios";
  return "The top level";
}

}  // namespace

std::string config_reference_markdown() {
  std::string md =
      "# Configuration reference\n\n"
      "<!-- Generated by scripts/gen-docs.sh from the field lists beside the config parsers\n"
      "     (src/config/*_fields.hpp, BasicPlantParams::zip_fields); do not edit by hand:\n"
      "     tests/config_reference_test.cpp fails when this page and the lists differ. -->\n\n"
      "A config is one JSON object. Every key has a default (the study's values, docs/MODEL.md), so\n"
      "`{\"controller\": {\"type\": \"fl\"}}` is a whole config. The rules for every key:\n\n"
      "- Keys starting with `_` are comments, anywhere. Any other key not listed here is an error,\n"
      "  with a \"did you mean\" for a near miss.\n"
      "- An explicit `null` is refused for every number, string and boolean key: leave the key out\n"
      "  for its default. Numbers are finite decimal JSON numbers.\n"
      "- A tuned result (the JSON `ehstune tune` writes) is a config too: its `config` member is read,\n"
      "  and errors name paths under `/config`.\n"
      "- A key below is written as its dotted path (`plant.dead_zone.delta_l`); the JSON pointer of an\n"
      "  error message is the same path with slashes (`/plant/dead_zone/delta_l`).\n\n"
      "Guides: [the configuration page](../configuration.md) (profiles, scenarios, constraints,\n"
      "replicas, the tuned JSON) and [the model](../MODEL.md) (what each plant and controller value\n"
      "means).\n";
  bool first = true;
  std::string section;
  for (const ConfigField& f : config_fields()) {
    if (f.repeated && f.same_as.empty()) continue;
    const std::size_t slash = f.path.find('/', 1);
    std::string sec = f.path.substr(1, slash == std::string::npos ? std::string::npos : slash - 1);
    if (sec == "name" || sec == "description") sec.clear();
    if (first || sec != section) {
      first = false;
      section = sec;
      md += "\n## " + std::string(section_title(sec)) + (sec.empty() ? "" : " (`" + sec + "`)") + "\n\n";
      md += "| key | type | unit | default | accepted | meaning |\n|---|---|---|---|---|---|\n";
    }
    const std::string accepted = f.same_as.empty() ? f.accepted : "the keys of `" + dotted(f.same_as) + "`";
    md += "| `" + dotted(f.path) + "` | " + cell(f.type) + " | " + cell(f.unit.empty() ? "–" : f.unit) + " | " +
          cell(f.default_text) + " | " + cell(accepted) + " | " + cell(f.doc) + " |\n";
  }
  return md;
}

}  // namespace ehs
