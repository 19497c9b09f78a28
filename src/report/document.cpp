#include "ehs/report/document.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ehs/core/format.hpp"

namespace ehs::report {

namespace {

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string l = trim(line);
  if (!l.empty() && l.front() == '|') l.erase(0, 1);
  if (!l.empty() && l.back() == '|') l.pop_back();
  std::string cur;
  for (char ch : l) {
    if (ch == '|') {
      cells.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  cells.push_back(trim(cur));
  return cells;
}

/// HTML for text with `code` spans.
std::string inline_html(const std::string& s) {
  std::string r;
  bool code = false;
  std::string cur;
  auto flush = [&] {
    r += code ? "<code>" + html_escape(cur) + "</code>" : html_escape(cur);
    cur.clear();
  };
  for (char ch : s) {
    if (ch == '`') {
      flush();
      code = !code;
    } else {
      cur += ch;
    }
  }
  if (code) cur = "`" + cur;  // unbalanced: keep the backtick
  code = false;
  flush();
  return r;
}

std::string read_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read (expected the rendered image)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kCss =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;"
    "color:#222;line-height:1.45;overflow-wrap:break-word}\n"
    // Wide tables scroll inside the page instead of widening it.
    ".table-wrap{max-width:100%;overflow-x:auto;margin:1em 0}\n"
    "table{border-collapse:collapse;font-size:0.9em}\n"
    "th,td{border:1px solid #bbb;padding:0.25em 0.5em;text-align:left;vertical-align:top}\n"
    "th{background:#eee}\ntr:nth-child(even) td{background:#fafafa}\n"
    "figure{margin:1.5em 0}\nfigure img{max-width:100%;height:auto;border:1px solid #ddd}\n"
    "figcaption{font-size:0.9em;color:#444}\ncode,pre{font-family:'DejaVu Sans Mono',monospace;"
    "background:#f4f4f4}\npre{padding:0.5em;overflow-x:auto}\n";

}  // namespace

std::string base64(std::string_view bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += (i + 1 < bytes.size()) ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string html_escape(std::string_view s) {
  std::string r;
  for (char ch : s) {
    switch (ch) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += ch;
    }
  }
  return r;
}

void Document::markdown_table(const std::string& md) {
  std::istringstream in(md);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int n = 0;
  while (std::getline(in, line)) {
    if (trim(line).empty()) continue;
    if (n == 0) header = split_row(line);
    else if (n > 1) rows.push_back(split_row(line));
    ++n;
  }
  table(std::move(header), std::move(rows));
}

std::string Document::markdown() const {
  std::string s;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading: s += std::string(b.level, '#') + " " + b.text + "\n\n"; break;
      case Block::Kind::paragraph: s += b.text + "\n\n"; break;
      case Block::Kind::code: s += "```\n" + b.text + (b.text.ends_with('\n') ? "" : "\n") + "```\n\n"; break;
      case Block::Kind::table: s += ehs::markdown_table(b.header, b.rows) + "\n"; break;
      case Block::Kind::figure:
        s += "![" + b.text + "](" + b.png + ")\n\n";
        s += "*" + b.text + "*" + (b.svg.empty() ? std::string() : " ([SVG](" + b.svg + "))") + "\n\n";
        break;
    }
  }
  return s;
}

std::string Document::html(const std::string& title, const std::string& dir) const {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  html_escape(title) + "</title>\n<style>\n" + kCss + "</style>\n</head>\n<body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading: {
        const std::string h = "h" + std::to_string(b.level);
        s += "<" + h + ">" + inline_html(b.text) + "</" + h + ">\n";
        break;
      }
      case Block::Kind::paragraph: s += "<p>" + inline_html(b.text) + "</p>\n"; break;
      case Block::Kind::code: s += "<pre>" + html_escape(b.text) + "</pre>\n"; break;
      case Block::Kind::table:
        s += "<div class=\"table-wrap\">\n<table>\n<tr>";
        for (const auto& h : b.header) s += "<th>" + inline_html(h) + "</th>";
        s += "</tr>\n";
        for (const auto& r : b.rows) {
          s += "<tr>";
          for (const auto& c : r) s += "<td>" + inline_html(c) + "</td>";
          s += "</tr>\n";
        }
        s += "</table>\n</div>\n";
        break;
      case Block::Kind::figure:
        s += "<figure>\n<img alt=\"" + html_escape(b.text) + "\" src=\"data:image/png;base64," +
             base64(read_binary(dir + "/" + b.png)) + "\">\n<figcaption>" + inline_html(b.text) +
             (b.svg.empty() ? std::string() : " (" + html_escape(b.svg) + " in the report folder)") +
             "</figcaption>\n</figure>\n";
        break;
    }
  }
  s += "</body>\n</html>\n";
  return s;
}

}  // namespace ehs::report
