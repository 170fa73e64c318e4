// Violations as lines of a failure message.
#include "violation.hpp"

namespace poecal::architecture {

std::string to_string(const Violation& violation) {
  // Appended piece by piece: "literal" + std::string&& trips GCC 12's -Wrestrict (a false positive).
  std::string text = violation.file;
  if (violation.line != 0) text.append(":").append(std::to_string(violation.line));
  return text.append(": ").append(violation.what).append(" -- breaks: ").append(violation.rule_text);
}

std::vector<Violation> of_rule(const std::vector<Violation>& violations, Rule rule) {
  std::vector<Violation> selected;
  for (const Violation& violation : violations)
    if (violation.rule == rule) selected.push_back(violation);
  return selected;
}

std::string listing(const std::vector<Violation>& violations) {
  std::string text;
  for (const Violation& violation : violations) text += "  " + to_string(violation) + "\n";
  return text;
}

}  // namespace poecal::architecture
