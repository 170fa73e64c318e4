// A small C++ lexer: enough to tell code from comments and literals.
#include "source_text.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

namespace poecal::architecture {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

namespace {

// Blanks text[from, to) in `out`, newlines kept.
void blank(std::string& out, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < out.size(); ++i)
    if (out[i] != '\n') out[i] = ' ';
}

// The word that ends at `end` (exclusive): "u8R" in `u8R"(`.
std::string_view word_before(std::string_view text, std::size_t end) {
  std::size_t start = end;
  while (start > 0 && is_word_char(text[start - 1])) --start;
  return text.substr(start, end - start);
}

// `'` inside a number is a digit separator (1'000), not a character literal.
bool is_digit_separator(std::string_view text, std::size_t quote) {
  std::size_t start = quote;
  while (start > 0 && (is_word_char(text[start - 1]) || text[start - 1] == '\'' || text[start - 1] == '.')) --start;
  return start < quote && std::isdigit(static_cast<unsigned char>(text[start]));
}

bool starts_raw_string(std::string_view text, std::size_t i) {
  if (text.compare(i, 2, "R\"") != 0) return false;
  const std::string_view word = word_before(text, i + 1);
  return word == "R" || word == "u8R" || word == "uR" || word == "UR" || word == "LR";
}

// Each returns the offset after what it masked; `i` is where it starts.
std::size_t mask_line_comment(std::string& out, std::string_view text, std::size_t i) {
  std::size_t end = i;
  while (end < text.size() && !(text[end] == '\n' && text[end - 1] != '\\')) ++end;
  blank(out, i, end);
  return end;
}

std::size_t mask_block_comment(std::string& out, std::string_view text, std::size_t i) {
  const std::size_t close = text.find("*/", i + 2);
  const std::size_t end = close == std::string_view::npos ? text.size() : close + 2;
  blank(out, i, end);
  return end;
}

std::size_t mask_raw_string(std::string& out, std::string_view text, std::size_t i) {
  const std::size_t open = text.find('(', i + 2);
  if (open == std::string_view::npos) return i + 2;
  std::string close(")");  // )delimiter", built by appending: see violation.cpp on GCC 12's -Wrestrict
  close.append(text.substr(i + 2, open - i - 2)).append("\"");
  const std::size_t at = text.find(close, open);
  const std::size_t end = at == std::string_view::npos ? text.size() : at + close.size() - 1;
  blank(out, i + 2, end);
  return std::min(end + 1, text.size());
}

// A "..." or '...' literal; an unterminated one ends at its line's end.
std::size_t mask_quoted(std::string& out, std::string_view text, std::size_t i) {
  const char quote = text[i];
  std::size_t end = i + 1;
  while (end < text.size() && text[end] != quote && text[end] != '\n') end += text[end] == '\\' ? 2 : 1;
  end = std::min(end, text.size());
  blank(out, i + 1, end);
  return end < text.size() && text[end] == quote ? end + 1 : end;
}

}  // namespace

std::string mask_code(std::string_view text) {
  std::string out(text);
  std::size_t i = 0;
  while (i < text.size()) {
    if (text.compare(i, 2, "//") == 0) {
      i = mask_line_comment(out, text, i);
    } else if (text.compare(i, 2, "/*") == 0) {
      i = mask_block_comment(out, text, i);
    } else if (starts_raw_string(text, i)) {
      i = mask_raw_string(out, text, i);
    } else if (text[i] == '"' || (text[i] == '\'' && !is_digit_separator(text, i))) {
      i = mask_quoted(out, text, i);
    } else {
      ++i;
    }
  }
  return out;
}

std::string mask_code_and_directives(std::string_view text) {
  std::string out = mask_code(text);
  bool continued = false;  // the line before was a directive ending in a backslash
  for (std::size_t start = 0; start < out.size();) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string_view line = std::string_view(out).substr(start, end - start);
    const std::size_t first = line.find_first_not_of(" \t");
    const bool directive = continued || (first != std::string_view::npos && line[first] == '#');
    const std::size_t last = line.find_last_not_of(" \t\r");
    continued = directive && last != std::string_view::npos && line[last] == '\\';
    if (directive) blank(out, start, end);
    start = end + 1;
  }
  return out;
}

std::vector<Include> includes_of(std::string_view text) {
  static const std::regex directive(R"(^[ \t]*#[ \t]*include[ \t]*([<"]))");
  const std::string masked = mask_code(text);
  std::vector<Include> found;
  std::size_t start = 0;
  for (std::size_t line = 1; start < masked.size(); ++line) {
    std::size_t end = masked.find('\n', start);
    if (end == std::string::npos) end = masked.size();
    std::smatch match;
    const std::string masked_line = masked.substr(start, end - start);
    if (masked_line.find('#') != std::string::npos && std::regex_search(masked_line, match, directive)) {
      const std::size_t open = static_cast<std::size_t>(match.position(1));
      const bool angled = masked_line[open] == '<';
      const std::size_t close = masked_line.find(angled ? '>' : '"', open + 1);
      if (close != std::string::npos)
        found.push_back({line, std::string(text.substr(start + open + 1, close - open - 1)), angled});
    }
    start = end + 1;
  }
  return found;
}

std::size_t line_count(std::string_view text) {
  const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return newlines + (!text.empty() && text.back() != '\n' ? 1 : 0);
}

LineIndex::LineIndex(std::string_view text) : starts_{0} {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts_.push_back(i + 1);
}

std::size_t LineIndex::line_of(std::size_t offset) const {
  return static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), offset) - starts_.begin());
}

}  // namespace poecal::architecture
