#include "ehs/dakota/params.hpp"

#include "ehs/io/input_file.hpp"

#include <fstream>
#include <sstream>
#include <utility>

#include "ehs/config/json_reader.hpp"
#include "ehs/core/format.hpp"

namespace ehs::dakota {

namespace {

struct Line {
  std::size_t no;
  std::string text;
};

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> t;
  for (std::string w; is >> w;) t.push_back(w);
  return t;
}

std::string join(const std::vector<std::string>& t, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? " " : "") + t[i];
  return s;
}

/// A whole non-negative decimal number (no sign, no exponent): the counts and ASV codes.
bool parse_count(const std::string& s, std::size_t& out) {
  if (s.empty() || s.size() > 9) return false;
  std::size_t v = 0;
  for (char ch : s) {
    if (ch < '0' || ch > '9') return false;
    v = v * 10 + static_cast<std::size_t>(ch - '0');
  }
  out = v;
  return true;
}

std::string quote(const std::string& s) {
  std::string t = trim(s);
  if (t.size() > 80) t = t.substr(0, 77) + "...";
  return "\"" + t + "\"";
}

/// The non-blank lines of the file, numbered from 1.
class Cursor {
 public:
  Cursor(const std::string& text, std::string file) : file_(std::move(file)) {
    std::size_t no = 0, pos = 0;
    while (pos < text.size()) {  // a final newline ends the last line, it does not start one
      const auto nl = text.find('\n', pos);
      const std::string l = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
      ++no;
      if (!trim(l).empty()) lines_.push_back({no, l});
      if (nl == std::string::npos) break;
      pos = nl + 1;
    }
    last_no_ = no;
  }
  bool done() const { return i_ >= lines_.size(); }
  const Line& peek() const { return lines_[i_]; }
  const Line& next() { return lines_[i_++]; }
  /// Line number of the next line (one past the end at EOF): where something was expected.
  std::size_t here() const { return done() ? last_no_ + 1 : lines_[i_].no; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw ConfigError(file_ + ":" + std::to_string(line) + ": " + what);
  }
  /// The next line, or a "truncated" error naming what was expected.
  const Line& need(const std::string& expected) {
    if (done()) fail(here(), "the file ends here (expected " + expected + "; truncated file?)");
    return next();
  }

 private:
  std::string file_;
  std::vector<Line> lines_;
  std::size_t i_ = 0, last_no_ = 0;
};

/// `TAG_i` or `TAG_i:label`; returns the label (possibly empty), or false on a mismatch.
bool indexed_tag(const std::string& tag, const std::string& prefix, std::size_t i, std::string& label) {
  const std::string head = prefix + "_" + std::to_string(i);
  if (tag.compare(0, head.size(), head) != 0) return false;
  if (tag.size() == head.size()) {
    label.clear();
    return true;
  }
  if (tag[head.size()] != ':') return false;
  label = tag.substr(head.size() + 1);
  return true;
}

// ---- the two formats: how a line is read; everything else is parse_set's ----

/// One `value tag` (standard) or `{ tag = value }` (APREPRO) line.
struct Entry {
  std::string value, tag;
  std::size_t line = 0;
};

/// What differs between the formats: the keywords of the counts and how one line is tokenized.
struct Format {
  const char *variables, *functions, *derivative_variables, *analysis_components, *eval_id, *metadata;
  /// How a line of the format is written, quoted, for "(expected ...)": "\"value tag\"" or "\"{ tag = value }\"".
  std::string (*spelled)(const std::string& tag, const std::string& value);
  /// Reads the count line of a section, a "N keyword" header (the file's own error otherwise).
  std::size_t (*count)(Cursor& c, const std::string& keyword);
  /// Reads one line as an entry; `expected` names it in the error for a malformed line.
  Entry (*entry)(Cursor& c, const std::string& expected);
  /// Whether the next line is the count line of `keyword`.
  bool (*at)(const Cursor& c, const std::string& keyword);
};

// Standard format: `value tag`.

std::string std_spelled(const std::string& tag, const std::string& value) { return "\"" + value + " " + tag + "\""; }

std::size_t std_count(Cursor& c, const std::string& keyword) {
  const std::string expected = std_spelled(keyword, "N");
  const Line& l = c.need(expected);
  const auto t = split_ws(l.text);
  std::size_t n = 0;
  if (t.size() != 2 || t[1] != keyword || !parse_count(t[0], n))
    c.fail(l.no, "is " + quote(l.text) + " (expected " + expected + " with N a whole number)");
  return n;
}

/// One `value tag` line: the tag is the last word, the value everything before it.
Entry std_entry(Cursor& c, const std::string& expected) {
  const Line& l = c.need(expected);
  const auto t = split_ws(l.text);
  if (t.size() < 2) c.fail(l.no, "is " + quote(l.text) + " (expected " + expected + ")");
  return {join(t, t.size() - 1), t.back(), l.no};
}

bool std_at(const Cursor& c, const std::string& keyword) {
  if (c.done()) return false;
  const auto t = split_ws(c.peek().text);
  return t.size() == 2 && t[1] == keyword;
}

// APREPRO format: `{ tag = value }`.

std::string ap_spelled(const std::string& tag, const std::string& value) { return "\"{ " + tag + " = " + value + " }\""; }

Entry ap_entry(Cursor& c, const std::string& expected) {
  const Line& l = c.need(expected);
  const std::string t = trim(l.text);
  const auto eq = t.find('=');
  if (t.size() < 2 || t.front() != '{' || t.back() != '}' || eq == std::string::npos)
    c.fail(l.no, "is " + quote(l.text) + " (expected " + expected + ")");
  std::string tag = trim(t.substr(1, eq - 1));
  std::string value = trim(t.substr(eq + 1, t.size() - eq - 2));
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
    value = value.substr(1, value.size() - 2);
  if (tag.empty() || tag.find_first_of(" \t") != std::string::npos || value.empty())
    c.fail(l.no, "is " + quote(l.text) + " (expected " + expected + ")");
  return {value, tag, l.no};
}

std::size_t ap_count(Cursor& c, const std::string& keyword) {
  const std::string expected = ap_spelled(keyword, "N");
  const Entry e = ap_entry(c, expected);
  std::size_t n = 0;
  if (e.tag != keyword || !parse_count(e.value, n))
    c.fail(e.line, "is " + quote("{ " + e.tag + " = " + e.value + " }") + " (expected " + expected + " with N a whole number)");
  return n;
}

bool ap_at(const Cursor& c, const std::string& keyword) {
  if (c.done()) return false;
  const std::string t = trim(c.peek().text);
  if (t.empty() || t.front() != '{') return false;
  const auto eq = t.find('=');
  return eq != std::string::npos && trim(t.substr(1, eq - 1)) == keyword;
}

const Format kStandard{"variables", "functions", "derivative_variables", "analysis_components", "eval_id", "metadata",
                       std_spelled, std_count, std_entry, std_at};
const Format kAprepro{"DAKOTA_VARS", "DAKOTA_FNS", "DAKOTA_DER_VARS", "DAKOTA_AN_COMPS", "DAKOTA_EVAL_ID", "DAKOTA_METADATA",
                      ap_spelled, ap_count, ap_entry, ap_at};

/// The tag of entry `i` (1-based) of a section is `prefix_i` or `prefix_i:label`; returns the label.
std::string check_tag(const Cursor& c, const Entry& e, const std::string& prefix, std::size_t i, const std::string& label_name) {
  std::string label;
  if (!indexed_tag(e.tag, prefix, i, label))
    c.fail(e.line, "has the tag " + quote(e.tag) + " (expected " + prefix + "_" + std::to_string(i) + ":" + label_name + ")");
  return label;
}

/// One parameter set, in the sections' order; each line is checked as soon as it is read.
ParameterSet parse_set(Cursor& c, const Format& f) {
  ParameterSet s;
  s.line = c.here();
  const auto of = [](std::size_t i, std::size_t n) { return std::to_string(i) + " of " + std::to_string(n); };
  const std::size_t nv = f.count(c, f.variables);
  for (std::size_t i = 1; i <= nv; ++i) {
    const Entry e = f.entry(c, f.spelled("descriptor", "value") + " for variable " + of(i, nv));
    s.variables.push_back({e.tag, e.value, e.line});
  }
  const std::size_t nf = f.count(c, f.functions);
  for (std::size_t i = 1; i <= nf; ++i) {
    const std::string asv_tag = "ASV_" + std::to_string(i) + ":descriptor";
    const Entry e = f.entry(c, f.spelled(asv_tag, "code") + " for response " + of(i, nf));
    Request r;
    r.descriptor = check_tag(c, e, "ASV", i, "descriptor");
    std::size_t asv = 0;
    if (!parse_count(e.value, asv) || asv > 7) c.fail(e.line, "has the active set code " + quote(e.value) + " (expected 0 to 7)");
    r.asv = static_cast<int>(asv);
    r.line = e.line;
    s.functions.push_back(r);
  }
  const std::size_t nd = f.count(c, f.derivative_variables);
  for (std::size_t i = 1; i <= nd; ++i) {
    const Entry e = f.entry(c, f.spelled("DVV_" + std::to_string(i) + ":descriptor", "index"));
    check_tag(c, e, "DVV", i, "descriptor");
    std::size_t k = 0;
    if (!parse_count(e.value, k) || k < 1 || k > nv)
      c.fail(e.line, "has the derivative variable " + quote(e.value) + " (expected an index 1 to " + std::to_string(nv) + ")");
    s.derivative_variables.push_back(k);
  }
  const std::size_t na = f.count(c, f.analysis_components);
  for (std::size_t i = 1; i <= na; ++i) {
    const Entry e = f.entry(c, f.spelled("AC_" + std::to_string(i) + ":driver", "component"));
    check_tag(c, e, "AC", i, "driver");
    s.analysis_components.push_back(e.value);
  }
  if (f.at(c, f.eval_id)) s.eval_id = f.entry(c, f.spelled(f.eval_id, "id")).value;
  if (f.at(c, f.metadata)) {
    s.metadata = f.count(c, f.metadata);
    for (std::size_t i = 1; i <= s.metadata; ++i) f.entry(c, f.spelled("MD_" + std::to_string(i), "name"));
  }
  return s;
}

}  // namespace

ParamsFile parse_params(const std::string& text, const std::string& file) {
  Cursor c(text, file);
  ParamsFile p;
  p.file = file;
  if (c.done()) c.fail(1, "is empty (expected a Dakota parameters file: \"N variables\" or \"{ DAKOTA_VARS = N }\")");
  const std::string first = trim(c.peek().text);
  if (first.front() == '[' || (first.front() == '{' && trim(first.substr(1)).rfind('"', 0) == 0))
    c.fail(c.here(), "is JSON (expected the standard or APREPRO parameters format; Dakota's JSON format is not supported)");
  p.format = first.front() == '{' ? ParamsFormat::aprepro : ParamsFormat::standard;
  const Format& f = p.format == ParamsFormat::aprepro ? kAprepro : kStandard;
  while (!c.done()) {
    if (!p.sets.empty() && !f.at(c, f.variables))
      c.fail(c.here(), "is " + quote(c.peek().text) + " after a complete parameter set (expected the end of the file, or " +
                           f.spelled(f.variables, "N") + " starting the next set of a batch)");
    p.sets.push_back(parse_set(c, f));
  }
  return p;
}

ParamsFile read_params(const std::string& file) {
  return parse_params(read_input_file(file, "a Dakota parameters file", kMaxParamsBytes), file);
}

std::string format_results(const std::vector<EvalResults>& evals, bool batch) {
  std::string out;
  for (const EvalResults& e : evals) {
    if (batch) out += "#\n";
    if (e.failed) {
      out += "FAIL\n";
      continue;
    }
    for (const auto& [name, v] : e.values) out += format_g(v, 17) + " " + name + "\n";
  }
  return out;
}

}  // namespace ehs::dakota
