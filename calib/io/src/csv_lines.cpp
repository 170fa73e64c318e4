#include "csv_lines.hpp"

namespace poecal::detail {

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

void split_fields(std::string_view line, std::vector<std::string_view>& fields, std::string_view source,
                  std::size_t line_number) {
  fields.clear();
  for (;;) {
    if (fields.size() == kMaxFields)
      throw_input_error(source, line_number, "", "more than {} fields; a measurement row has q1..qn and its data",
                        kMaxFields);
    const std::size_t comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

}  // namespace poecal::detail
