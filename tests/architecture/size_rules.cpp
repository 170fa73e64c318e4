// The size and shape rules: short files, short functions, and public headers
// that say what they are for before anything else.
#include "checks.hpp"
#include "function_scan.hpp"
#include "source_text.hpp"

namespace poecal::architecture {

std::vector<Violation> check_file_lengths(const Architecture& arch, const SourceTree& tree) {
  std::vector<Violation> out;
  for (const SourceFile& file : tree.files()) {
    const std::size_t lines = line_count(file.text);
    if (lines > arch.max_file_lines)
      out.push_back({Rule::file_length, file.path, 0, std::to_string(lines) + " lines",
                     "a production file has at most " + std::to_string(arch.max_file_lines) + " lines"});
  }
  return out;
}

std::vector<Violation> check_function_lengths(const Architecture& arch, const SourceTree& tree) {
  std::vector<Violation> out;
  for (const SourceFile& file : tree.files()) {
    if (!is_cpp_source(file.path)) continue;
    for (const FunctionSpan& function : functions_of(file.text)) {
      if (function.lines() <= arch.max_function_lines) continue;
      out.push_back({Rule::function_length, file.path, function.line,
                     function.name + ": " + std::to_string(function.lines()) + " lines (" +
                         std::to_string(function.first_line) + "-" + std::to_string(function.last_line) + ")",
                     "a function has at most " + std::to_string(arch.max_function_lines) + " lines"});
    }
  }
  return out;
}

std::string header_opening_problem(std::string_view text) {
  const std::string masked = mask_code(text);  // comments become blank: a blank line is a comment's or empty
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos || (text.compare(first, 2, "//") != 0 && text.compare(first, 2, "/*") != 0))
    return "the first line is no comment";
  std::size_t start = 0;
  for (std::size_t line = 1; start < masked.size(); ++line) {
    std::size_t end = masked.find('\n', start);
    if (end == std::string::npos) end = masked.size();
    const std::string_view code = std::string_view(masked).substr(start, end - start);
    const std::size_t begin = code.find_first_not_of(" \t\r");
    if (begin != std::string_view::npos) {
      const std::size_t last = code.find_last_not_of(" \t\r");
      if (code.substr(begin, last + 1 - begin) == "#pragma once") return "";
      return "line " + std::to_string(line) + " comes before #pragma once";
    }
    start = end + 1;
  }
  return "no #pragma once";
}

std::vector<Violation> check_header_comments(const Architecture& arch, const SourceTree& tree) {
  std::vector<Violation> out;
  for (const SourceFile& file : tree.files()) {
    const Library* library = library_of(arch, file.path);
    if (!library || !is_public_file(*library, file.path) || !is_cpp_source(file.path)) continue;
    const std::string problem = header_opening_problem(file.text);
    if (!problem.empty())
      out.push_back({Rule::header_comment, file.path, 0, problem,
                     "a public header starts with a comment paragraph, then #pragma once"});
  }
  return out;
}

}  // namespace poecal::architecture
