// The brace scan of function_scan.hpp.
#include "function_scan.hpp"

#include "source_text.hpp"

#include <cctype>
#include <regex>

namespace poecal::architecture {
namespace {

std::size_t skip_spaces(std::string_view s, std::size_t i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

std::string_view word_at(std::string_view s, std::size_t i) {
  std::size_t end = i;
  while (end < s.size() && is_word_char(s[end])) ++end;
  return s.substr(i, end - i);
}

// Offset of the character after the bracket that closes the one at `open`
// ("<>", "[[]]"...), or the end.
std::size_t after_closing(std::string_view s, std::size_t open, char opening, char closing) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == opening) ++depth;
    if (s[i] == closing && --depth == 0) return i + 1;
  }
  return s.size();
}

// Where the declaration proper starts, after template headers, attributes,
// access specifiers and words that do not change what the block is.
std::size_t declaration_start(std::string_view decl) {
  std::size_t i = skip_spaces(decl, 0);
  for (;;) {
    const std::string_view word = word_at(decl, i);
    const std::size_t next = skip_spaces(decl, i + word.size());
    if (word == "template" && next < decl.size() && decl[next] == '<') {
      i = skip_spaces(decl, after_closing(decl, next, '<', '>'));
    } else if (decl.compare(i, 2, "[[") == 0) {
      i = skip_spaces(decl, after_closing(decl, i, '[', ']'));
    } else if ((word == "public" || word == "private" || word == "protected") && next < decl.size() &&
               decl[next] == ':' && decl.compare(next, 2, "::") != 0) {
      i = skip_spaces(decl, next + 1);
    } else if (word == "typedef" || word == "export") {
      i = next;
    } else {
      return i;
    }
  }
}

// Operators spelled with symbols (operator==, operator()) become one word of
// the same length, so that their '=' or parentheses are not taken for an
// initializer or a parameter list.
std::string with_operators_as_words(std::string_view decl) {
  static const std::regex op(R"(\boperator\s*(\(\s*\)|\[\s*\]|[^\w\s(]+))");
  std::string out(decl);
  for (auto it = std::cregex_iterator(decl.data(), decl.data() + decl.size(), op); it != std::cregex_iterator(); ++it) {
    const auto start = static_cast<std::size_t>(it->position(0));
    const auto end = start + static_cast<std::size_t>(it->length(0));
    for (std::size_t i = start + 8; i < end; ++i) out[i] = '_';  // 8: "operator" stays
  }
  return out;
}

// Calls at(i) for each offset outside every (), [], {} and <> (opening
// brackets included) until it returns true.
template <typename At>
void for_each_top_level(std::string_view s, At at) {
  int depth = 0;
  int angles = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool top = depth == 0 && angles == 0;
    if (c == '(' || c == '[' || c == '{') {
      if (top && at(i)) return;
      ++depth;
    } else if (c == ')' || c == ']' || c == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    } else if (depth == 0 && c == '<') {
      if (top && at(i)) return;
      ++angles;
    } else if (depth == 0 && c == '>' && angles > 0 && s[i - 1] != '-') {
      --angles;
    } else if (top && at(i)) {
      return;
    }
  }
}

bool is_assignment(std::string_view s, std::size_t i) {
  const bool doubled = i + 1 < s.size() && s[i + 1] == '=';
  const bool compound = i > 0 && std::string_view("=!<>+-*/%&|^").find(s[i - 1]) != std::string_view::npos;
  return s[i] == '=' && !doubled && !compound;
}

bool is_single_colon(std::string_view s, std::size_t i) {
  return s[i] == ':' && (i + 1 >= s.size() || s[i + 1] != ':') && (i == 0 || s[i - 1] != ':');
}

enum class BlockKind { scope, function, initializer };

struct Shape {
  BlockKind kind;
  std::size_t name_start = 0;  // offsets in the declaration, for a function
  std::size_t name_end = 0;
};

// The parameter list's closing parenthesis, or npos.
std::size_t closing_paren(std::string_view s, std::size_t open) {
  const std::size_t after = after_closing(s, open, '(', ')');
  return after <= s.size() && s[after - 1] == ')' ? after - 1 : std::string_view::npos;
}

bool only_qualifiers(std::string tail) {
  static const std::regex qualifiers(
      R"(^\s*((const|volatile|noexcept|override|final|mutable|try|&&|&)\s*|noexcept\s*\(.*\)\s*)*(->.*)?(requires.*)?$)");
  for (char& c : tail)
    if (c == '\n' || c == '\r') c = ' ';
  return std::regex_match(tail, qualifiers);
}

bool has_initializer_list(std::string_view tail) {
  bool found = false;
  for_each_top_level(tail, [&](std::size_t i) { return found = is_single_colon(tail, i); });
  return found;
}

bool opens_scope(std::string_view decl, std::size_t start, bool has_parameters) {
  const std::string_view first = word_at(decl, start);
  const std::string_view second = word_at(decl, skip_spaces(decl, start + first.size()));
  if (first == "namespace" || (first == "inline" && second == "namespace")) return true;
  const bool type = first == "class" || first == "struct" || first == "union" || first == "enum" || first == "extern";
  return type && !has_parameters;
}

// What the brace that follows `raw` opens (raw: the code since the last ';',
// '{' or '}' where declarations stand).
Shape shape_of(std::string_view raw) {
  const std::string decl = with_operators_as_words(raw);
  const std::size_t start = declaration_start(decl);
  bool assigned = false;
  std::size_t paren = std::string::npos;
  for_each_top_level(std::string_view(decl).substr(start), [&](std::size_t i) {
    if (decl[start + i] == '(' && paren == std::string::npos) paren = start + i;
    return assigned = is_assignment(decl, start + i);
  });
  if (opens_scope(decl, start, paren != std::string::npos)) return {BlockKind::scope};
  if (assigned || paren == std::string::npos || paren == start) return {BlockKind::initializer};
  const std::size_t close = closing_paren(decl, paren);
  if (close == std::string::npos) return {BlockKind::initializer};
  const std::string tail = decl.substr(close + 1);
  const std::size_t last = decl.find_last_not_of(" \t\r\n");
  const bool body = has_initializer_list(tail) ? decl[last] == ')' || decl[last] == '}' : only_qualifiers(tail);
  if (!body) return {BlockKind::initializer};
  std::size_t name_end = decl.find_last_not_of(" \t\r\n", paren - 1) + 1;
  std::size_t name_start = name_end;
  while (name_start > start &&
         (is_word_char(decl[name_start - 1]) || decl[name_start - 1] == ':' || decl[name_start - 1] == '~'))
    --name_start;
  return {BlockKind::function, name_start, name_end};
}

class BraceScan {
 public:
  explicit BraceScan(std::string_view code) : code_(code), lines_(code) {}

  std::vector<FunctionSpan> run() {
    declarations(0, false);
    return std::move(found_);
  }

 private:
  // Scans declarations from `pos` to the '}' that closes their scope (nested)
  // or to the end; returns where it stopped.
  std::size_t declarations(std::size_t pos, bool nested) {
    std::size_t decl_start = pos;
    for (; pos < code_.size(); ++pos) {
      const char c = code_[pos];
      if (c == ';') decl_start = pos + 1;
      if (c == '}' && nested) return pos;
      if (c == '}') decl_start = pos + 1;
      if (c == '{') pos = block(decl_start, pos);
    }
    return pos;
  }

  // The block opened at `open`; returns its closing brace. `decl_start` moves
  // past it unless it is an initializer, whose declaration goes on to its ';'.
  std::size_t block(std::size_t& decl_start, std::size_t open) {
    const std::string_view decl = code_.substr(decl_start, open - decl_start);
    const Shape shape = shape_of(decl);
    std::size_t close = 0;
    if (shape.kind == BlockKind::scope) {
      close = declarations(open + 1, true);
    } else {
      close = matching_brace(open);
    }
    if (shape.kind == BlockKind::function) {
      const std::string name(decl.substr(shape.name_start, shape.name_end - shape.name_start));
      found_.push_back({name, lines_.line_of(decl_start + shape.name_start), lines_.line_of(open),
                        lines_.line_of(close)});
    }
    if (shape.kind != BlockKind::initializer) decl_start = close + 1;
    return close;
  }

  std::size_t matching_brace(std::size_t open) const {
    int depth = 0;
    for (std::size_t i = open; i < code_.size(); ++i) {
      if (code_[i] == '{') ++depth;
      if (code_[i] == '}' && --depth == 0) return i;
    }
    return code_.size() - 1;  // unbalanced: the block runs to the end
  }

  std::string_view code_;
  LineIndex lines_;
  std::vector<FunctionSpan> found_;
};

}  // namespace

std::vector<FunctionSpan> functions_of(std::string_view text) {
  const std::string code = mask_code_and_directives(text);
  return BraceScan(code).run();
}

}  // namespace poecal::architecture
