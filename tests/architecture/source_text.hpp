// C++ source text as the checks read it: comments and literals masked, so that
// an #include in a comment or a brace in a string is not taken for code.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::architecture {

// Comments and the contents of string and character literals (raw strings
// too) become spaces; quotes and newlines stay, so every offset and line
// number of the result is the original's.
std::string mask_code(std::string_view text);

/// A letter, digit or underscore: part of a C++ name.
bool is_word_char(char c);

// mask_code's result with the preprocessor directives blanked as well
// (continuation lines too): a #define's braces are not code's.
std::string mask_code_and_directives(std::string_view text);

struct Include {
  std::size_t line;      // 1-based
  std::string spelling;  // between the quotes or the angle brackets
  bool angled;
};

std::vector<Include> includes_of(std::string_view text);

// Lines as an editor counts them: a final line without a newline counts.
std::size_t line_count(std::string_view text);

// The 1-based line of each offset, by the newlines before it.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  std::size_t line_of(std::size_t offset) const;

 private:
  std::vector<std::size_t> starts_;
};

}  // namespace poecal::architecture
