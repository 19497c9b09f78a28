#pragma once
/// \file
/// A small document model rendered to Markdown and to a self-contained HTML page (the same
/// content; images inline as base64 data URIs, no external resources).

#include <string>
#include <string_view>
#include <vector>

namespace ehs::report {

struct Block {
  enum class Kind { heading, paragraph, table, figure, code } kind;
  int level = 2;                               ///< heading level
  std::string text;                            ///< heading / paragraph / code text, figure caption
  std::vector<std::string> header;             ///< table header
  std::vector<std::vector<std::string>> rows;  ///< table rows
  std::string png, svg;                        ///< figure files (relative to the report folder; svg may be "")
};

class Document {
 public:
  void heading(int level, std::string text) { blocks_.push_back({Block::Kind::heading, level, std::move(text), {}, {}, {}, {}}); }
  /// Text with `code` spans (rendered as <code> in HTML); no other Markdown.
  void paragraph(std::string text) { blocks_.push_back({Block::Kind::paragraph, 0, std::move(text), {}, {}, {}, {}}); }
  void code(std::string text) { blocks_.push_back({Block::Kind::code, 0, std::move(text), {}, {}, {}, {}}); }
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
    blocks_.push_back({Block::Kind::table, 0, {}, std::move(header), std::move(rows), {}, {}});
  }
  /// Parses a Markdown table (as results_table prints) into a table block.
  void markdown_table(const std::string& md);
  void figure(std::string png, std::string svg, std::string caption) {
    blocks_.push_back({Block::Kind::figure, 0, std::move(caption), {}, {}, std::move(png), std::move(svg)});
  }

  std::string markdown() const;
  /// `dir` is where the figure files are read from (to inline them).
  std::string html(const std::string& title, const std::string& dir) const;
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

std::string base64(std::string_view bytes);
std::string html_escape(std::string_view s);

}  // namespace ehs::report
