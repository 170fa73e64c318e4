#include "csv_lines.hpp"

namespace poecal::detail {

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

namespace {

/// The quoted field at the start of `line` (which begins with '"'), unquoted
/// and trimmed; `line` is left after the closing quote.
std::string_view quoted_field(std::string_view& line, std::string& unquoted, std::string_view source,
                              std::size_t line_number, std::size_t column) {
  std::size_t end = 1;
  bool escaped = false;  // holds "", so the field is copied without the doubled quotes
  for (;; ++end) {
    end = line.find('"', end);
    if (end == std::string_view::npos)
      throw_input_error(source, line_number, "",
                        "column {}: unterminated quoted field: the closing '\"' is missing (a quoted field must end "
                        "on its line)",
                        column);
    if (end + 1 < line.size() && line[end + 1] == '"') {
      escaped = true;
      ++end;
      continue;
    }
    break;
  }
  std::string_view field = line.substr(1, end - 1);
  line.remove_prefix(end + 1);
  if (escaped) {
    // `unquoted` was reserved for the whole line, so earlier views stay valid.
    const std::size_t start = unquoted.size();
    for (std::size_t i = 0; i < field.size(); ++i) {
      unquoted.push_back(field[i]);
      if (field[i] == '"') ++i;  // the second quote of ""
    }
    field = std::string_view(unquoted).substr(start);
  }
  return trim(field);
}

}  // namespace

void split_fields(std::string_view line, std::vector<std::string_view>& fields, std::string& unquoted,
                  std::string_view source, std::size_t line_number) {
  fields.clear();
  unquoted.clear();
  unquoted.reserve(line.size());
  for (;;) {
    if (fields.size() == kMaxFields)
      throw_input_error(source, line_number, "", "more than {} fields; a measurement row has q1..qn and its data",
                        kMaxFields);
    const std::size_t start = line.find_first_not_of(kBlank);
    if (start != std::string_view::npos && line[start] == '"') {
      line.remove_prefix(start);
      fields.push_back(quoted_field(line, unquoted, source, line_number, fields.size() + 1));
      const std::size_t comma = line.find(',');
      if (!trim(line.substr(0, comma)).empty())
        throw_input_error(source, line_number, "", "column {}: text after the closing quote of a quoted field: '{}'",
                          fields.size(), trim(line.substr(0, comma)));
      if (comma == std::string_view::npos) return;
      line.remove_prefix(comma + 1);
      continue;
    }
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
