// `ehstune report`: a folder with report.md, report.html (images inline) and gnuplot PNG/SVG plots.
#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ehs/config/config.hpp"
#include "ehs/report/document.hpp"
#include "ehs/report/report.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/tune/summary.hpp"
#include "ehs/tune/tuner.hpp"
#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string paper(const std::string& name) { return std::string(EHS_SOURCE_DIR) + "/configs/paper/" + name; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto a = cur.find_first_not_of(' '), b = cur.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cur.substr(a, b - a + 1));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return cells;
}

/// The rows of the first Markdown table after `heading`.
std::vector<std::vector<std::string>> table_after(const std::string& md, const std::string& heading) {
  std::istringstream in(md.substr(md.find(heading)));
  std::string line;
  std::vector<std::vector<std::string>> rows;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '|') {
      in_table = true;
      rows.push_back(split_row(line));
    } else if (in_table) {
      break;
    }
  }
  if (rows.size() >= 2) rows.erase(rows.begin() + 1);  // the |---| line
  return rows;
}

/// `printed` (a number, maybe with " %") equals `value` to the precision it is printed with:
/// within half a unit of its last significant digit.
::testing::AssertionResult equals_printed(const std::string& printed, double value) {
  std::string s = printed;
  double scale = 1;
  if (s.size() > 2 && s.substr(s.size() - 2) == " %") {
    s = s.substr(0, s.size() - 2);
    scale = 100;
  }
  char* end = nullptr;
  const double p = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end) return ::testing::AssertionFailure() << "\"" << printed << "\" is not a number";
  // Significant digits printed: the mantissa's digits without leading zeros.
  std::string mant = s.substr(0, s.find_first_of("eE"));
  int digits = 0;
  bool lead = true;
  int last_exp = 0;  // decimal exponent of the last printed digit
  const auto dot = mant.find('.');
  int pos = 0;  // position relative to the decimal point
  const int int_len = static_cast<int>(dot == std::string::npos ? mant.size() : dot) - (mant[0] == '-' ? 1 : 0);
  for (char ch : mant) {
    if (ch == '-' || ch == '.') continue;
    const int exp10 = int_len - 1 - pos;
    ++pos;
    if (lead && ch == '0') continue;
    lead = false;
    ++digits;
    last_exp = exp10;
  }
  if (digits == 0) last_exp = -static_cast<int>(mant.size());
  int e = 0;
  if (const auto epos = s.find_first_of("eE"); epos != std::string::npos) e = std::atoi(s.c_str() + epos + 1);
  const double tol = 0.5 * std::pow(10.0, last_exp + e) * (1 + 1e-9) + 1e-300;
  if (std::fabs(p - scale * value) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "printed \"" << printed << "\" but the file holds " << scale * value
                                       << " (tolerance " << tol << ")";
}

TEST(PrintedPrecision, Helper) {
  EXPECT_TRUE(equals_printed("0.0026515", 0.00265152529));
  EXPECT_FALSE(equals_printed("0.0026516", 0.00265152529));
  EXPECT_TRUE(equals_printed("1.2074e-06", 1.207361e-06));
  EXPECT_FALSE(equals_printed("1.2073e-06", 1.207361e-06));
  EXPECT_TRUE(equals_printed("39.84 %", 0.398414));
  EXPECT_TRUE(equals_printed("122", 121.97));
  EXPECT_FALSE(equals_printed("122", 121.3));
}

bool valid_png(const std::string& b, int* w = nullptr, int* h = nullptr) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 33 || std::memcmp(b.data(), sig, 8) != 0 || b.substr(12, 4) != "IHDR") return false;
  auto be32 = [&](std::size_t o) {
    return (static_cast<unsigned char>(b[o]) << 24) | (static_cast<unsigned char>(b[o + 1]) << 16) |
           (static_cast<unsigned char>(b[o + 2]) << 8) | static_cast<unsigned char>(b[o + 3]);
  };
  if (be32(8) != 13) return false;
  if (w) *w = static_cast<int>(be32(16));
  if (h) *h = static_cast<int>(be32(20));
  return be32(16) > 0 && be32(20) > 0 && b.find("IEND") != std::string::npos;
}

/// XML-ish: an <svg ...> root closed by </svg>, and every element balanced.
::testing::AssertionResult valid_svg(const std::string& s) {
  if (s.find("<svg") == std::string::npos || s.find("</svg>") == std::string::npos)
    return ::testing::AssertionFailure() << "no <svg ...> ... </svg>";
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = s.find('<', i)) != std::string::npos) {
    if (s.compare(i, 4, "<!--") == 0) {
      i = s.find("-->", i);
      if (i == std::string::npos) return ::testing::AssertionFailure() << "unterminated comment";
      continue;
    }
    const std::size_t j = s.find('>', i);
    if (j == std::string::npos) return ::testing::AssertionFailure() << "unterminated tag at " << i;
    const std::string tag = s.substr(i + 1, j - i - 1);
    i = j + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "</" << name << "> closes " << (stack.empty() ? "nothing" : stack.back());
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
    }
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> never closed";
  return ::testing::AssertionSuccess();
}

/// One report for the suite: a quick tuned result (cobyla, 10 evaluations) on the SM preset, and
/// the plain FL and SM (sign) configs; with SVG plots and the gnuplot sources kept (`--svg
/// --gnuplot`), so the tests can read the plotted data. ReportDefault checks the default folder.
class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("ehs_report_test_" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    const ehs::Config c = ehs::load_config(paper("sm_sat_equal.json"));
    ehs::TuneOptions o;
    o.method = "cobyla";
    o.threads = 2;
    o.stop.max_evals = 10;
    json doc = ehs::tune(c, o);
    doc["start"].erase("fuzzy");  // as a result written before start.fuzzy: the report recovers the start set
    tuned_file_ = new std::string((*dir_ / "sm_sat_equal.cobyla.json").string());
    std::ofstream(*tuned_file_) << doc.dump(2);
    files_ = new std::vector<std::string>{*tuned_file_, paper("fl.json"), paper("sm_sign.json")};
    ehs::ReportOptions all;
    all.svg = all.gnuplot = true;
    ehs::write_report(*files_, (*dir_ / "report").string(), all);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
    delete tuned_file_;
    delete files_;
  }
  static fs::path out() { return *dir_ / "report"; }

  static fs::path* dir_;
  static std::string* tuned_file_;
  static std::vector<std::string>* files_;
};
fs::path* Report::dir_ = nullptr;
std::string* Report::tuned_file_ = nullptr;
std::vector<std::string>* Report::files_ = nullptr;

/// Targets of Markdown links and images "](file.png)" / "](file.svg)".
std::vector<std::string> image_refs(const std::string& md) {
  std::vector<std::string> refs;
  for (std::size_t i = md.find("]("); i != std::string::npos; i = md.find("](", i + 2)) {
    const std::size_t j = md.find(')', i);
    if (j == std::string::npos) break;
    const std::string t = md.substr(i + 2, j - i - 2);
    if (t.ends_with(".png") || t.ends_with(".svg")) refs.push_back(t);
  }
  return refs;
}

/// Every src="..." value (no std::regex: the page is megabytes of base64).
std::vector<std::string> src_values(const std::string& html) {
  std::vector<std::string> v;
  for (std::size_t i = html.find("src=\""); i != std::string::npos; i = html.find("src=\"", i + 5)) {
    const std::size_t j = html.find('"', i + 5);
    v.push_back(html.substr(i + 5, j - i - 5));
  }
  return v;
}

TEST_F(Report, EveryReferencedImageExistsAndIsValid) {
  const std::string md = slurp(out() / "report.md");
  const auto refs = image_refs(md);
  int png = 0, svg = 0;
  for (const auto& r : refs) {
    const fs::path p = out() / r;
    ASSERT_TRUE(fs::is_regular_file(p)) << r;
    ASSERT_GT(fs::file_size(p), 1000u) << r;
    const std::string b = slurp(p);
    if (r.ends_with(".png")) {
      int w = 0, h = 0;
      EXPECT_TRUE(valid_png(b, &w, &h)) << r;
      EXPECT_EQ(w, 900) << r;
      EXPECT_GE(h, 400) << r;
      EXPECT_LE(h, 1000) << r;
      ++png;
    } else {
      EXPECT_TRUE(valid_svg(b)) << r;
      ++svg;
    }
  }
  // 3 inputs x (tracking, error, control, phase) + 1 membership + convergence + sign vs sat + the
  // MSE-chattering headline.
  EXPECT_EQ(png, 16);
  EXPECT_EQ(svg, png);
  // Stable names.
  for (const char* f : {"tracking_sm_sat_equal.cobyla.png", "error_sm_sat_equal.cobyla.svg",
                        "control_sm_sat_equal.cobyla.png", "phase_sm_sat_equal.cobyla.png",
                        "membership_sm_sat_equal.cobyla.png", "tracking_fl.png", "convergence.png",
                        "switching_sign_vs_sat.png", "mse_chattering.png", "report.gp"})
    EXPECT_TRUE(fs::exists(out() / f)) << f;
}

TEST_F(Report, HtmlIsSelfContainedWithTheImagesInline) {
  const std::string html = slurp(out() / "report.html");
  const std::string md = slurp(out() / "report.md");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  // Every src is a data URI, one per PNG of the Markdown, each the same bytes as the file.
  const std::vector<std::string> srcs = src_values(html);
  std::vector<std::string> pngs;
  for (const auto& r : image_refs(md))
    if (r.ends_with(".png")) pngs.push_back(r);
  ASSERT_EQ(srcs.size(), pngs.size());
  for (std::size_t i = 0; i < srcs.size(); ++i) {
    ASSERT_TRUE(srcs[i].starts_with("data:image/png;base64,")) << srcs[i].substr(0, 60);
    EXPECT_EQ(srcs[i].substr(22), ehs::report::base64(slurp(out() / pngs[i]))) << pngs[i];
  }
  // Same content: every Markdown heading is an HTML heading.
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line))
    if (line.starts_with("## ")) {
      EXPECT_NE(html.find("<h2>" + ehs::report::html_escape(line.substr(3)) + "</h2>"), std::string::npos) << line;
    }
}

TEST_F(Report, Table1NumbersComeFromTheResultFiles) {
  const std::string md = slurp(out() / "report.md");
  const auto rows = table_after(md, "## Table 1");
  ASSERT_GE(rows.size(), 8u);
  const auto& h = rows[0];
  ASSERT_EQ(h[0], "row");
  ASSERT_EQ(h[2], "MSE study (m²)");
  ASSERT_EQ(h[3], "MSE ehstune (m²)");
  ASSERT_EQ(h[5], "improvement ehstune");
  ASSERT_EQ(h[7], "std of x ehstune (m)");
  ASSERT_EQ(h[8], "chattering (V/s)");
  ASSERT_EQ(h[9], "effort (V²)");

  const json doc = ehs::load_result(*tuned_file_);
  const double base = doc["uncompensated"]["metrics"]["mse"].get<double>();
  std::map<std::string, ehs::Metrics> plain;
  for (const char* f : {"fl", "sm_sign"}) plain[f] = ehs::run_config(ehs::load_config(paper(std::string(f) + ".json")));

  std::map<std::string, int> seen;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), h.size());
    if (row[1] == "–") continue;  // a study row without an ehstune counterpart
    std::istringstream srcs(row[1]);
    std::string src;
    while (std::getline(srcs, src, ',')) {
      src = src.substr(src.find_first_not_of(' '));
      const std::string label = src.substr(0, src.find(':')), key = src.substr(src.find(": ") + 2);
      ++seen[src];
      if (label == "sm_sat_equal.cobyla") {
        const std::string member = key == "heuristic" ? "reference" : key;
        ASSERT_TRUE(doc.contains(member)) << src;
        const json& m = doc[member]["metrics"];
        EXPECT_TRUE(equals_printed(row[3], m["mse"].get<double>())) << src;
        EXPECT_TRUE(equals_printed(row[7], m["std_x"].get<double>())) << src;
        EXPECT_TRUE(equals_printed(row[8], m["chattering"].get<double>())) << src;
        EXPECT_TRUE(equals_printed(row[9], m["effort"].get<double>())) << src;
        if (key == "uncompensated") EXPECT_EQ(row[5], "–");
        else EXPECT_TRUE(equals_printed(row[5], 1.0 - m["mse"].get<double>() / base)) << src;
      } else {
        ASSERT_EQ(key, "config") << src;
        ASSERT_TRUE(plain.count(label)) << src;
        const ehs::Metrics& m = plain[label];
        EXPECT_TRUE(equals_printed(row[3], m.mse)) << src;
        EXPECT_TRUE(equals_printed(row[7], m.std_x)) << src;
        EXPECT_TRUE(equals_printed(row[8], m.chattering)) << src;
        EXPECT_TRUE(equals_printed(row[9], m.effort)) << src;
      }
    }
  }
  for (const char* s : {"sm_sat_equal.cobyla: uncompensated", "sm_sat_equal.cobyla: start",
                        "sm_sat_equal.cobyla: heuristic", "sm_sat_equal.cobyla: tuned", "fl: config", "sm_sign: config"})
    EXPECT_EQ(seen[s], 1) << s;

  // The study's numbers, as printed, on their rows.
  std::map<std::string, std::vector<std::string>> study;
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (rows[r][2] != "–") study[rows[r][0]] = {rows[r][2], rows[r][4], rows[r][6]};
  ASSERT_EQ(study.size(), 5u);
  EXPECT_EQ(study["FL"], (std::vector<std::string>{"0.0971", "–", "0.3065"}));
  EXPECT_EQ(study["FL + fuzzy, equal"], (std::vector<std::string>{"0.0730", "24.82 %", "0.3413"}));
  EXPECT_EQ(study["FL + fuzzy, heuristic"], (std::vector<std::string>{"0.0022", "97.73 %", "0.3539"}));
  EXPECT_EQ(study["SM (sat)"], (std::vector<std::string>{"0.0029", "–", "0.3535"}));
  EXPECT_EQ(study["SM (sat) + fuzzy, equal"], (std::vector<std::string>{"0.0018", "38 %", "0.3541"}));
}

TEST_F(Report, StartSetIsRecoveredAndReplaysTheStoredMetrics) {
  const std::string md = slurp(out() / "report.md");
  EXPECT_NE(md.find("Start set: its config file"), std::string::npos);
  EXPECT_NE(md.find("the MSE of uncompensated, start, heuristic, tuned equals the stored value bit for bit"),
            std::string::npos);
}

// Without its config file the start set is rebuilt from the recorded start parameters.
TEST_F(Report, StartSetIsRebuiltFromTheParametersWithoutItsConfigFile) {
  json doc = ehs::load_result(*tuned_file_);
  doc["config_file"] = "no/such/config.json";
  const std::string f = (*dir_ / "orphan.cobyla.json").string();
  std::ofstream(f) << doc.dump(2);
  ehs::write_report({f}, (*dir_ / "orphan").string());
  const std::string md = slurp(*dir_ / "orphan" / "report.md");
  EXPECT_NE(md.find("Start set: rebuilt from the recorded start parameters"), std::string::npos);
  const auto rows = table_after(md, "## Table 1");
  bool found = false;
  for (const auto& r : rows)
    if (r[1] == "orphan.cobyla: start") {
      found = true;
      EXPECT_EQ(r[0], "SM (sat) + fuzzy, equal");  // recognized as the study's equal sets
      EXPECT_TRUE(equals_printed(r[3], doc["start"]["metrics"]["mse"].get<double>()));
    }
  EXPECT_TRUE(found);
}

TEST(ReportErrors, MissingGnuplotIsAOneLineError) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  const fs::path empty = fs::temp_directory_path() / ("ehs_no_gnuplot_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  ::setenv("PATH", empty.c_str(), 1);
  try {
    ehs::write_report({paper("fl.json")}, (empty / "r").string());
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gnuplot"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(fs::exists(empty / "r"));  // failed before writing anything
  fs::remove_all(empty);
}

TEST(ReportErrors, BadInputsAreConfigErrors) {
  EXPECT_THROW(ehs::write_report({}, "unused"), ehs::ConfigError);
  EXPECT_THROW(ehs::write_report({paper("does-not-exist.json")}, "unused"), ehs::ConfigError);
}

TEST(ReportDocument, Base64AndMarkdownTables) {
  EXPECT_EQ(ehs::report::base64(""), "");
  EXPECT_EQ(ehs::report::base64("f"), "Zg==");
  EXPECT_EQ(ehs::report::base64("fo"), "Zm8=");
  EXPECT_EQ(ehs::report::base64("foo"), "Zm9v");
  EXPECT_EQ(ehs::report::base64("foobar"), "Zm9vYmFy");
  ehs::report::Document d;
  d.markdown_table("| a | b |\n|---|---|\n| 1 | x `y` |\n");
  ASSERT_EQ(d.blocks().size(), 1u);
  EXPECT_EQ(d.blocks()[0].header, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(d.blocks()[0].rows, (std::vector<std::vector<std::string>>{{"1", "x `y`"}}));
  EXPECT_NE(d.html("t", ".").find("<td>x <code>y</code></td>"), std::string::npos);
  EXPECT_NE(d.markdown().find("| 1 | x `y` |"), std::string::npos);
}

// ---------------------------------------------------------------- what a reviewer needs

/// The rows of the table after the paragraph "What was optimised" of the section `heading`, as
/// setting -> value.
std::map<std::string, std::string> optimised(const std::string& md, const std::string& heading) {
  const std::size_t at = md.find(heading);
  if (at == std::string::npos) return {};
  std::map<std::string, std::string> m;
  for (const auto& r : table_after(md.substr(at), "What was optimised"))
    if (r.size() == 2) m[r[0]] = r[1];
  return m;
}

TEST_F(Report, EachTunedResultStatesWhatWasOptimised) {
  const std::string md = slurp(out() / "report.md");
  const json doc = ehs::load_result(*tuned_file_);
  const auto m = optimised(md, "## sm_sat_equal.cobyla: ");
  ASSERT_FALSE(m.empty()) << "no 'What was optimised' table in the tuned result's section";
  EXPECT_EQ(m.at("setting"), "value");
  EXPECT_EQ(m.at("objective (minimised)"), "MSE (m²) alone (weights w_chattering = w_effort = 0)");
  EXPECT_EQ(m.at("scenarios"), "the nominal plant only");
  EXPECT_EQ(m.at("rule base"), "paired, t-norm product, 7 sets of e × 7 sets of e', 7 rule outputs");
  EXPECT_TRUE(m.at("free values").starts_with("9 (centres of e, centres of e', rule outputs D)")) << m.at("free values");
  EXPECT_TRUE(m.at("symmetry").starts_with("odd: ")) << m.at("symmetry");
  EXPECT_TRUE(m.at("constraints").starts_with("none beyond the bounds")) << m.at("constraints");
  EXPECT_EQ(m.at("method"), "cobyla, seed 0, 1 start(s); at most 10 evaluations per start, xtol_rel 1e-06, ftol_rel 1e-09");
  // Bounds: 4 × the start's outermost values (the config leaves them at 0), as the tuner has them.
  const double ce = ehs::paper::sm_equal_e().back(), cde = ehs::paper::sm_equal_de().back();
  double dmax = 0;
  for (double d : ehs::paper::sm_outputs()) dmax = std::max(dmax, std::fabs(d));
  const std::string b = m.at("bounds");
  auto g4 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  EXPECT_NE(b.find("outermost centre of e within ±" + g4(4 * ce) + " m (4 × the start's " + g4(ce) + ")"), std::string::npos) << b;
  EXPECT_NE(b.find("outermost centre of e' within ±" + g4(4 * cde) + " m/s"), std::string::npos) << b;
  EXPECT_NE(b.find("every output D within ±" + g4(4 * dmax) + " m/s³"), std::string::npos) << b;
  EXPECT_NE(b.find("at least 0.002 × the bound apart"), std::string::npos) << b;
  // The free values with their bounds, start and tuned value, as the result holds them.
  const std::size_t at = md.find("## sm_sat_equal.cobyla: ");
  const auto rows = table_after(md.substr(at), "| free value |");
  ASSERT_EQ(rows.size(), doc["parameters"].size() + 1);
  for (std::size_t i = 0; i < doc["parameters"].size(); ++i) {
    const json& p = doc["parameters"][i];
    const auto& r = rows[i + 1];
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r[0], "`" + p["name"].get<std::string>() + "`");
    EXPECT_TRUE(equals_printed(r[1], p["lower"].get<double>())) << r[0];
    EXPECT_TRUE(equals_printed(r[2], p["upper"].get<double>())) << r[0];
    EXPECT_TRUE(equals_printed(r[3], p["start"].get<double>())) << r[0];
    EXPECT_TRUE(equals_printed(r[4], p["tuned"].get<double>())) << r[0];
  }
  // The sensitivity of this result in numbers.
  const json& se = doc["sensitivity"];
  char want[160];
  std::snprintf(want, sizeof want, "MSE %.5g to %.5g m² under kv × (1 ± 1e-9)", se["mse_min"].get<double>(),
                se["mse_max"].get<double>());
  EXPECT_TRUE(m.at("kv sensitivity").starts_with(want)) << m.at("kv sensitivity") << " vs " << want;
}

TEST(ReportOptimised, WeightsScenariosAndConstraintsAreStated) {
  // A result tuned with chattering and effort weights, order constraints and scenarios says so.
  const fs::path dir = fs::temp_directory_path() / ("ehs_report_opt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  json cj = ehs::read_json_file(paper("fl_equal.json"));
  cj["tuning"]["w_chattering"] = 1e-7;
  cj["tuning"]["w_effort"] = 2e-6;
  cj["tuning"]["order_constraints"] = true;
  cj["tuning"]["symmetry"] = "free";
  cj["tuning"]["free"] = json::array({"outputs"});
  cj["tuning"]["bounds"]["max_output"] = 50;
  cj["scenarios"] = {{"train", {{"list", json::array({{{"name", "low Ps"}, {"plant", {{"Ps", 6.2e6}}}}})}}},
                     {"include_nominal", true}, {"aggregate", "max"}};
  const ehs::Config c = ehs::parse_config(cj, "weights.json");
  ehs::TuneOptions o;
  o.method = "cobyla";
  o.threads = 2;
  o.stop.max_evals = 3;
  const std::string f = (dir / "weights.cobyla.json").string();
  std::ofstream(f) << ehs::to_json(ehs::tune(c, o)).dump(2);
  ehs::write_report({f}, (dir / "r").string());
  const std::string md = slurp(dir / "r" / "report.md");
  const auto m = optimised(md, "## weights.cobyla: ");
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.at("objective (minimised)"), "MSE (m²) + 1e-07 m²/(V/s) × chattering (V/s) + 2e-06 m²/V² × effort (V²)");
  EXPECT_EQ(m.at("scenarios"), "2 training scenario(s), objective aggregated by max");
  EXPECT_TRUE(m.at("free values").starts_with("7 (rule outputs D)")) << m.at("free values");
  EXPECT_TRUE(m.at("symmetry").starts_with("free: ")) << m.at("symmetry");
  EXPECT_EQ(m.at("bounds"), "every output D within ±50 V (set)");
  EXPECT_TRUE(m.at("constraints").starts_with("the sum of the increments")) << m.at("constraints");
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST_F(Report, SensitivityIsExplainedNextToItsColumn) {
  const std::string md = slurp(out() / "report.md");
  const std::size_t h = md.find("## Tuned results");
  ASSERT_NE(h, std::string::npos);
  const std::size_t t = md.find("| result |", h);
  ASSERT_NE(t, std::string::npos);
  const std::string between = md.substr(h, t - h);  // the paragraph between the heading and the table
  EXPECT_NE(between.find("kv sensitivity (spread): the tuned compensator re-simulated with the valve gain kv changed "
                         "by 8 relative amounts between -1e-9 and +1e-9"),
            std::string::npos)
      << between;
  EXPECT_NE(between.find("spread = (largest - smallest of those 8 MSEs) / the MSE at the nominal kv"), std::string::npos);
  const auto rows = table_after(md, "## Tuned results");
  ASSERT_EQ(rows.size(), 2u);
  // The column itself (the constraints column of constrained tuning follows it).
  EXPECT_NE(std::find(rows[0].begin(), rows[0].end(), "kv sensitivity (spread)"), rows[0].end());
}

/// Blocks of a plot data file: the rows of each gnuplot index, as (x, y) pairs.
std::vector<std::vector<std::pair<double, double>>> dat_blocks(const std::string& text, std::vector<std::string>* titles = nullptr) {
  std::vector<std::vector<std::pair<double, double>>> blocks;
  std::istringstream in(text);
  std::string line;
  int blank = 2;
  while (std::getline(in, line)) {
    if (line.empty()) {
      ++blank;
      continue;
    }
    if (blank >= 2) blocks.emplace_back();
    blank = 0;
    if (line[0] == '#') {
      if (titles) titles->push_back(line.substr(2));
      continue;
    }
    double x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%lf %lf", &x, &y) == 2) blocks.back().push_back({x, y});
  }
  return blocks;
}

TEST_F(Report, HeadlineFigureHasEveryCompensatorInTheMseChatteringPlane) {
  std::vector<std::string> titles;
  const auto blocks = dat_blocks(slurp(out() / "mse_chattering.dat"), &titles);
  ASSERT_EQ(blocks.size(), titles.size());
  std::map<std::string, std::vector<std::pair<double, double>>> by;
  for (std::size_t i = 0; i < blocks.size(); ++i) by[titles[i]] = blocks[i];
  const json doc = ehs::load_result(*tuned_file_);
  auto has = [&](const std::string& series, double mse, double chat) {
    if (!by.count(series)) return ::testing::AssertionFailure() << "no series " << series;
    for (const auto& [x, y] : by[series])
      if (std::fabs(x - mse) <= 1e-6 * mse && std::fabs(y - chat) <= 1e-6 * chat) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << series << " has no point (" << mse << ", " << chat << ")";
  };
  auto m = [&](const char* k, const char* what) { return doc[k]["metrics"][what].get<double>(); };
  EXPECT_TRUE(has("tuned, SM (sat)", m("tuned", "mse"), m("tuned", "chattering")));
  EXPECT_TRUE(has("equal sets (study), SM (sat)", m("start", "mse"), m("start", "chattering")));
  EXPECT_TRUE(has("heuristic sets (study), SM (sat)", m("reference", "mse"), m("reference", "chattering")));
  EXPECT_TRUE(has("uncompensated, SM (sat)", m("uncompensated", "mse"), m("uncompensated", "chattering")));
  const ehs::Metrics fl = ehs::run_config(ehs::load_config(paper("fl.json")));
  const ehs::Metrics sign = ehs::run_config(ehs::load_config(paper("sm_sign.json")));
  EXPECT_TRUE(has("uncompensated, FL", fl.mse, fl.chattering));
  EXPECT_TRUE(has("uncompensated, SM (sign)", sign.mse, sign.chattering));
  // One tuned result: no front to draw; the figure comes right after the inputs table.
  for (const auto& t : titles) EXPECT_EQ(t.find("front"), std::string::npos) << t;
  const std::string md = slurp(out() / "report.md");
  EXPECT_LT(md.find("## MSE against chattering"), md.find("## Table 1"));
  EXPECT_NE(md.find("](mse_chattering.png)"), std::string::npos);
}

TEST(ReportFront, NonDominatedTunedResultsAreJoined) {
  // Three tuned SM results: the committed COBYLA, DIRECT-L and (grid-rule) Ceres ones; the
  // front joins the points no other tuned result beats in both MSE and chattering.
  const fs::path dir = fs::temp_directory_path() / ("ehs_report_front_" + std::to_string(::getpid()));
  const std::string res = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/";
  const std::vector<std::string> files{res + "sm_sat_equal.cobyla.json", res + "sm_sat_equal.direct-l.json",
                                       res + "sm_sat_equal_grid.ceres-lm.json"};
  ehs::ReportOptions o;
  o.gnuplot = true;
  ehs::write_report(files, (dir / "r").string(), o);
  std::vector<std::string> titles;
  const auto blocks = dat_blocks(slurp(dir / "r" / "mse_chattering.dat"), &titles);
  std::vector<std::pair<double, double>> pts, front;
  for (const auto& f : files) {
    const json d = ehs::load_result(f);
    pts.push_back({d["tuned"]["metrics"]["mse"].get<double>(), d["tuned"]["metrics"]["chattering"].get<double>()});
  }
  for (const auto& a : pts) {
    bool dominated = false;
    for (const auto& b : pts) dominated |= b.first <= a.first && b.second <= a.second && b != a;
    if (!dominated) front.push_back(a);
  }
  std::sort(front.begin(), front.end());
  ASSERT_GE(front.size(), 2u);  // direct-l: lowest MSE, ceres-lm (grid rules): lowest chattering
  bool found = false;
  for (std::size_t i = 0; i < titles.size(); ++i)
    if (titles[i] == "front of the tuned SM (sat) results") {
      found = true;
      ASSERT_EQ(blocks[i].size(), front.size());
      for (std::size_t k = 0; k < front.size(); ++k) {
        EXPECT_NEAR(blocks[i][k].first, front[k].first, 1e-6 * front[k].first);
        EXPECT_NEAR(blocks[i][k].second, front[k].second, 1e-6 * front[k].second);
      }
    }
  EXPECT_TRUE(found);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST_F(Report, MembershipPlotsShowTheInnerSetsLabelled) {
  const std::string gp = slurp(out() / "report.gp");
  const std::size_t a = gp.find("set output \"membership_sm_sat_equal.cobyla.png\"");
  ASSERT_NE(a, std::string::npos);
  const std::string mf = gp.substr(a, gp.find("unset output", a) - a);
  // The equal sets are evenly spaced: linear axes. The study's heuristic e sets have gaps from
  // 0.25 to 2.5 mm: an asinh axis whose scale is the smallest gap.
  EXPECT_NE(mf.find("set title \"start (equal sets): e\"\n"), std::string::npos);
  EXPECT_NE(mf.find("set title \"heuristic (reference): e (asinh axis)\"\n"), std::string::npos);
  EXPECT_NE(mf.find("set nonlinear x via asinh(x/0.25) inverse 0.25*sinh(x)"), std::string::npos);
  // Every set is named at its peak, E1..E7 and dE1..dE7, for each of the 3 sets.
  const auto e = ehs::paper::sm_equal_e();
  for (int j = 1; j <= 7; ++j) {
    char lab[96];
    std::snprintf(lab, sizeof lab, "set label %d \"E%d\" at %.17g,1.08", j, j, 1e3 * e[j - 1]);
    EXPECT_NE(mf.find(lab), std::string::npos) << lab;
    std::size_t n = 0;
    for (std::size_t p = mf.find("\"dE" + std::to_string(j) + "\""); p != std::string::npos; p = mf.find("\"dE" + std::to_string(j) + "\"", p + 1)) ++n;
    EXPECT_EQ(n, 3u) << "dE" << j;
  }
  // On the asinh axis each inner triangle is drawn with enough points to look straight where it is.
  std::vector<std::string> titles;
  const auto blocks = dat_blocks(slurp(out() / "membership_sm_sat_equal.cobyla.dat"), &titles);
  ASSERT_EQ(blocks.size(), 3u * 2u * 7u);
  EXPECT_EQ(blocks[0].size(), 9u);                 // start, e: linear, its 9 vertices
  EXPECT_EQ(blocks[2 * 7].size(), 8u * 24u + 1u);  // heuristic, e: asinh, 24 points per segment
}

TEST(ReportPhase, MfBoxIsInsideTheAxes) {
  // The committed COBYLA FL result: its tuned centres reach ±84 mm while the tuned error stays
  // within ±6 mm, so axes fitted to the path alone would clip the box.
  const fs::path dir = fs::temp_directory_path() / ("ehs_report_phase_" + std::to_string(::getpid()));
  ehs::ReportOptions o;
  o.gnuplot = true;
  ehs::write_report({std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/fl_equal.cobyla.json"}, (dir / "r").string(), o);
  const std::string gp = slurp(dir / "r" / "report.gp");
  int boxes = 0;
  for (std::size_t p = gp.find("set object 1 rect from "); p != std::string::npos; p = gp.find("set object 1 rect from ", p + 1)) {
    // The ranges set just before the box.
    const std::size_t xr = gp.rfind("set xrange [", p), yr = gp.rfind("set yrange [", p);
    double x0, x1, y0, y1, bx0, by0, bx1, by1;
    ASSERT_EQ(std::sscanf(gp.c_str() + xr, "set xrange [%lf:%lf]", &x0, &x1), 2);
    ASSERT_EQ(std::sscanf(gp.c_str() + yr, "set yrange [%lf:%lf]", &y0, &y1), 2);
    ASSERT_EQ(std::sscanf(gp.c_str() + p, "set object 1 rect from %lf,%lf to %lf,%lf", &bx0, &by0, &bx1, &by1), 4);
    EXPECT_LT(x0, bx0);
    EXPECT_GT(x1, bx1);
    EXPECT_LT(y0, by0);
    EXPECT_GT(y1, by1);
    ++boxes;
  }
  EXPECT_EQ(boxes, 2);  // the start and tuned panels
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST_F(Report, PlotDataAreDecimatedToWhatAFigureResolves) {
  const std::size_t samples = 31416;  // one period at 500 Hz
  for (const auto& e : fs::directory_iterator(out())) {
    const std::string n = e.path().filename().string();
    if (!n.ends_with(".dat")) continue;
    const auto blocks = dat_blocks(slurp(e.path()));
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (n.starts_with("tracking_") || n.starts_with("error_")) {
        EXPECT_LE(blocks[b].size(), 1600u) << n << " block " << b;  // min + max of 800 buckets
      }
      if (n.starts_with("phase_")) {
        EXPECT_LT(blocks[b].size(), samples / 2) << n << " block " << b;
        EXPECT_GT(blocks[b].size(), 100u) << n << " block " << b;
      }
    }
    if (n.starts_with("control_") || n.starts_with("switching_")) {
      ASSERT_EQ(blocks.size() % 2, 0u) << n;
      for (std::size_t b = 0; b < blocks.size() / 2; ++b) EXPECT_LE(blocks[b].size(), 1600u) << n << " block " << b;
    }
  }
  // Tracking keeps every extreme of the run: the largest |x| of the tuned run is drawn exactly.
  std::vector<ehs::TraceRow> tr;
  ehs::run_config(ehs::load_config(*tuned_file_), tr);
  double xmax = 0;
  for (const auto& r : tr) xmax = std::max(xmax, r.x);
  const auto blocks = dat_blocks(slurp(out() / "tracking_sm_sat_equal.cobyla.dat"));
  double drawn = 0;
  for (const auto& [t, x] : blocks[2]) drawn = std::max(drawn, x);  // uncompensated, start, tuned
  EXPECT_NEAR(drawn, xmax, 1e-6 * xmax);
}

TEST_F(Report, WideTablesScrollInsideThePage) {
  const std::string html = slurp(out() / "report.html");
  EXPECT_NE(html.find(".table-wrap{max-width:100%;overflow-x:auto"), std::string::npos);
  std::size_t tables = 0;
  for (std::size_t p = html.find("<table>"); p != std::string::npos; p = html.find("<table>", p + 1)) {
    ++tables;
    EXPECT_EQ(html.rfind("<div class=\"table-wrap\">\n", p), p - std::string("<div class=\"table-wrap\">\n").size());
  }
  EXPECT_GE(tables, 5u);
}

/// The default folder (no --svg, no --gnuplot): report.md, report.html and the PNGs only.
TEST(ReportDefault, FolderHoldsPngsOnlyAndStaysUnderOneMegabytePerInput) {
  const fs::path dir = fs::temp_directory_path() / ("ehs_report_default_" + std::to_string(::getpid()));
  const std::string res = std::string(EHS_SOURCE_DIR) + "/tests/data/results/paper/";
  const std::vector<std::string> files{res + "fl_equal.cobyla.json", res + "sm_sat_equal.cobyla.json",
                                       paper("sm_sign.json"), paper("sm_sat.json")};
  // A stale source of an earlier --gnuplot run is removed too.
  fs::create_directories(dir / "r");
  std::ofstream(dir / "r" / "tracking_sm_sign.dat") << "1 2\n";
  ehs::write_report(files, (dir / "r").string());
  std::uintmax_t total = 0;
  int png = 0;
  for (const auto& e : fs::directory_iterator(dir / "r")) {
    const std::string n = e.path().filename().string();
    total += e.file_size();
    EXPECT_TRUE(n == "report.md" || n == "report.html" || n.ends_with(".png")) << n;
    png += n.ends_with(".png");
  }
  EXPECT_EQ(png, 4 * 4 + 2 + 3);  // 4 inputs x 4 plots, 2 MF plots, headline, convergence, sign vs sat
  EXPECT_LE(total, files.size() * 1000000u) << total << " bytes";
  const std::string md = slurp(dir / "r" / "report.md");
  EXPECT_EQ(md.find(".svg"), std::string::npos);
  EXPECT_NE(md.find("`ehstune report --svg` adds SVG plots"), std::string::npos);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST(ReportCli, SvgAndGnuplotFlagsAddTheVectorPlotsAndTheSources) {
  ehs_test::TempDir tmp("ehs_report_cli");
  const fs::path cwd = tmp.subdir("w");
  const auto r = ehs_test::run_cli({"report", paper("sm_sign.json"), "--out", "plain"}, cwd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = ehs_test::run_cli({"report", paper("sm_sign.json"), "--out", "full", "--svg", "--gnuplot"}, cwd);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  for (const char* n : {"tracking_sm_sign", "error_sm_sign", "control_sm_sign", "phase_sm_sign", "mse_chattering"}) {
    EXPECT_TRUE(fs::is_regular_file(cwd / "plain" / (std::string(n) + ".png"))) << n;
    EXPECT_FALSE(fs::exists(cwd / "plain" / (std::string(n) + ".svg"))) << n;
    EXPECT_FALSE(fs::exists(cwd / "plain" / (std::string(n) + ".dat"))) << n;
    EXPECT_TRUE(valid_svg(slurp(cwd / "full" / (std::string(n) + ".svg")))) << n;
    EXPECT_TRUE(fs::is_regular_file(cwd / "full" / (std::string(n) + ".dat"))) << n;
  }
  EXPECT_FALSE(fs::exists(cwd / "plain" / "report.gp"));
  EXPECT_TRUE(fs::is_regular_file(cwd / "full" / "report.gp"));
  EXPECT_NE(slurp(cwd / "full" / "report.md").find("([SVG](tracking_sm_sign.svg))"), std::string::npos);
}

}  // namespace

