// The configuration reference's field lists against the parsers (src/config/*_fields.hpp and
// BasicPlantParams::zip_fields): every listed key is read, every key the parsers read or the
// writer writes is listed, every listed default is the parser's, and every object refuses a key
// that is not listed.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "ehs/config/config.hpp"
#include "ehs/config/config_reference.hpp"

using nlohmann::json;
using Pointer = nlohmann::json::json_pointer;

namespace {

const std::vector<ehs::ConfigField>& fields() {
  static const std::vector<ehs::ConfigField> f = ehs::config_fields();
  return f;
}

std::map<std::string, const ehs::ConfigField*> by_path() {
  std::map<std::string, const ehs::ConfigField*> m;
  for (const auto& f : fields()) m[f.path] = &f;
  return m;
}

/// The config that holds every listed key at its example value (parents before children).
json all_keys_config() {
  json j = json::object();
  for (const auto& f : fields()) j[Pointer(f.path)] = f.example;
  return j;
}

std::string parent_of(const std::string& path) { return path.substr(0, path.rfind('/')); }

/// A key is covered when it is listed, or lies inside a listed value that is taken whole.
bool covered(const std::string& path) {
  static const auto m = by_path();
  for (std::string p = path; !p.empty(); p = parent_of(p)) {
    const auto it = m.find(p);
    if (it != m.end()) return p == path || it->second->opaque;
  }
  return false;
}

/// Everything a parsed Config holds that the config file decides (the scenarios as parsed, not
/// as written, since to_json copies the section verbatim).
json canonical(const ehs::Config& c) {
  json j = ehs::to_json(c);
  j.erase("scenarios");
  j["~name"] = c.name;
  j["~from_profile"] = {c.tuning.limits_from_profile, c.tuning.replicas_from_profile};
  auto group = [](const std::vector<ehs::Scenario>& g) {
    json a = json::array();
    for (const auto& s : g) a.push_back({s.name, s.overrides});
    return a;
  };
  j["~scenarios"] = {group(c.scenarios.train),     group(c.scenarios.validation),
                     c.scenarios.include_nominal,  static_cast<int>(c.scenarios.aggregate),
                     c.scenarios.cvar_alpha,       c.train.size(),
                     c.validation.size()};
  return j;
}

ehs::Config parse(const json& j) { return ehs::parse_config(j, "all.json"); }

void erase(json& j, const std::string& path) { j[Pointer(parent_of(path))].erase(path.substr(path.rfind('/') + 1)); }

/// Every object key of `j` as a JSON pointer (arrays are values).
void object_keys(const json& j, const std::string& at, std::set<std::string>& out) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = at + "/" + it.key();
    out.insert(p);
    object_keys(it.value(), p, out);
  }
}

}  // namespace

TEST(ConfigReference, RowsAreWellFormedAndParentsComeFirst) {
  std::set<std::string> seen;
  for (const auto& f : fields()) {
    EXPECT_TRUE(seen.insert(f.path).second) << "listed twice: " << f.path;
    EXPECT_EQ(f.path.front(), '/') << f.path;
    const std::string parent = parent_of(f.path);
    if (!parent.empty()) {
      EXPECT_TRUE(seen.count(parent)) << f.path << " comes before its parent " << parent;
    }
    EXPECT_FALSE(f.type.empty()) << f.path;
    EXPECT_FALSE(f.default_text.empty()) << f.path;
    EXPECT_FALSE(f.accepted.empty()) << f.path;
    EXPECT_FALSE(f.doc.empty()) << f.path;
    EXPECT_FALSE(f.example.is_null() && !f.default_value) << f.path;
  }
  // Every section of the config is there, and every plant parameter of zip_fields.
  for (const char* s : {"/name", "/plant", "/trajectory", "/simulation", "/controller", "/fuzzy", "/reference", "/tuning",
                        "/scenarios", "/plant/supply_fluctuation/seed", "/tuning/ceres_continuation/factor",
                        "/scenarios/validation/sample/ranges"})
    EXPECT_TRUE(seen.count(s)) << s;
  int plant_rows = 0;
  ehs::PlantParams plant;
  ehs::PlantParams::zip_fields(
      [&](const ehs::PlantField& f, const double&) {
        std::string p = std::string("/plant/") + f.name;
        for (char& c : p)
          if (c == '.') c = '/';
        EXPECT_TRUE(seen.count(p)) << p;
        ++plant_rows;
      },
      plant);
  EXPECT_GE(plant_rows, 20);
}

// A config holding every listed key parses (so no listed key is unknown to its parser), and
// every key any parser read, defaulted or accepted on the way is listed.
TEST(ConfigReference, EveryListedKeyIsReadAndEveryKeyReadIsListed) {
  const json all = all_keys_config();
  std::set<std::string> read;
  {
    ehs::KeyLog log;
    ASSERT_NO_THROW(parse(all)) << all.dump(2);
    read = log.keys();
  }
  ASSERT_GT(read.size(), 80u);
  std::set<std::string> listed_and_read;
  for (std::string k : read) {
    // A scenario is the whole config parsed again at /scenarios/GROUP/INDEX: its keys are the
    // config's own.
    static const std::string sc = "/scenarios/";
    if (k.rfind(sc, 0) == 0) {
      const std::size_t g = k.find('/', sc.size());
      const std::size_t i = g == std::string::npos ? g : k.find('/', g + 1);
      if (g != std::string::npos && i != std::string::npos &&
          k.substr(g + 1, i - g - 1).find_first_not_of("0123456789") == std::string::npos)
        k = k.substr(i);
    }
    EXPECT_TRUE(covered(k)) << "the parser reads " << k << ", which the configuration reference does not list";
    listed_and_read.insert(k);
  }
  // The other way: every listed key was read through a JsonReader, except a scenario group's
  // "list" and "sample", which scenarios.cpp checks as raw JSON.
  auto ends_with = [](const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  for (const auto& f : fields()) {
    const bool raw = ends_with(f.path, "/list") || ends_with(f.path, "/sample");
    if (!raw) {
      EXPECT_TRUE(listed_and_read.count(f.path)) << f.path << " is listed but no parser read it";
    }
  }
}

// Whatever the writer puts in a resolved config is listed too.
TEST(ConfigReference, EveryKeyTheWriterWritesIsListed) {
  std::set<std::string> written;
  object_keys(ehs::to_json(parse(all_keys_config())), "", written);
  object_keys(ehs::to_json(parse(json{{"controller", {{"type", "sm"}}}, {"fuzzy", json::object()},
                                      {"tuning", {{"profile", "deploy"}}}})),
              "", written);
  for (const auto& k : written) EXPECT_TRUE(covered(k)) << "to_json writes " << k << ", which is not listed";
}

// Each listed default is the parser's: the key set to it parses exactly as the key left out.
TEST(ConfigReference, ListedDefaultsAreTheParsersDefaults) {
  const json all = all_keys_config();
  int checked = 0;
  for (const auto& f : fields()) {
    if (!f.default_value) continue;
    json without = all;
    erase(without, f.path);
    json with = without;
    with[Pointer(f.path)] = *f.default_value;
    ehs::Config a, b;
    ASSERT_NO_THROW(a = parse(without)) << f.path;
    ASSERT_NO_THROW(b = parse(with)) << f.path << " = " << f.default_value->dump();
    EXPECT_EQ(canonical(a), canonical(b)) << f.path << " = " << f.default_value->dump() << " is not its default";
    ++checked;
  }
  EXPECT_GT(checked, 75);
}

// The example values are not all defaults: each one that differs from its default changes the
// parsed config (so the all-keys config exercises the keys, not only their presence).
TEST(ConfigReference, ExamplesThatDifferFromTheDefaultChangeTheConfig) {
  const json all = all_keys_config();
  const ehs::Config full = parse(all);
  int checked = 0;
  for (const auto& f : fields()) {
    if (!f.default_value || f.example == *f.default_value || f.example.is_object() || f.path == "/description") continue;
    json d = all;
    d[Pointer(f.path)] = *f.default_value;
    EXPECT_NE(canonical(parse(d)), canonical(full)) << f.path << ": " << f.example.dump() << " reads as the default";
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// Every object of the config refuses a key that is not listed, naming it.
TEST(ConfigReference, EveryObjectRefusesAnUnlistedKey) {
  const json all = all_keys_config();
  std::vector<std::string> objects{""};
  for (const auto& f : fields())
    if (!f.opaque && all[Pointer(f.path)].is_object()) objects.push_back(f.path);
  EXPECT_GT(objects.size(), 15u);
  for (const auto& o : objects) {
    json j = all;
    j[Pointer(o + "/not_a_key")] = 1;
    try {
      parse(j);
      ADD_FAILURE() << o << " accepted an unlisted key";
    } catch (const ehs::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("all.json: " + o + "/not_a_key: unknown key"), std::string::npos) << m;
    }
  }
}
