// What the checks report: one broken rule at one place, phrased so that a
// failing test names the file, the line, what is there and the rule it breaks.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace poecal::architecture {

enum class Rule {
  dependency,          // a library includes a header of a library it may not use
  private_header,      // a private header included from outside its library, or by a public header
  third_party,         // a third-party header outside the libraries it is confined to
  unresolved_include,  // a quoted include the checker cannot place, so it could hide any of the above
  file_placement,      // a file outside every library's folder, or a header outside its place
  missing_library,     // a library of the table without its folder
  file_length,
  function_length,
  header_comment,
};

struct Violation {
  Rule rule;
  std::string file;  // relative to the root
  std::size_t line;  // 1-based; 0 for the file as a whole
  std::string what;  // what is there: `#include "..."`, a function's name and length
  std::string rule_text;
};

// "calib/core/src/x.cpp:12: #include "poecal/io/y.hpp" -- breaks: core may use nothing"
std::string to_string(const Violation& violation);

std::vector<Violation> of_rule(const std::vector<Violation>& violations, Rule rule);

// Every violation on its own line, for a test's failure message.
std::string listing(const std::vector<Violation>& violations);

}  // namespace poecal::architecture
