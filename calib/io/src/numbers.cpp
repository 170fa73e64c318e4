#include "poecal/io/numbers.hpp"

#include "poecal/core/error.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace poecal {

namespace {

/// The `--joints` list has one value per joint; no robot has this many.
constexpr std::size_t kMaxJointValues = 64;

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

ParsedNumber parse_number(std::string_view text) {
  if (text.empty()) return {0, NumberError::empty};
  // from_chars rejects a leading '+'; "+-1" and "++1" stay errors.
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range) return {0, NumberError::out_of_range};
  if (ec != std::errc() || ptr != end) return {0, NumberError::not_a_number};
  if (!std::isfinite(value)) return {0, NumberError::not_finite};
  return {value, NumberError::none};
}

std::string number_error_text(NumberError error, std::string_view text) {
  switch (error) {
    case NumberError::none: break;
    case NumberError::empty: return "expected a number, got an empty field";
    case NumberError::not_a_number: return fmt::format("expected a number, got '{}'", text);
    case NumberError::out_of_range:
      return fmt::format("expected a number within the range of a double, got '{}'", text);
    case NumberError::not_finite: return fmt::format("expected a finite number, got '{}'", text);
  }
  return "";
}

bool looks_like_decimal_comma(std::string_view left, std::string_view right) {
  if (!left.empty() && (left.front() == '-' || left.front() == '+')) left.remove_prefix(1);
  return all_digits(left) && all_digits(right);
}

std::vector<double> parse_joint_list(std::string_view text) {
  std::vector<double> values;
  for (std::size_t index = 1;; ++index) {
    if (index > kMaxJointValues)
      throw InputError(fmt::format("more than {} joint values; expected one per joint", kMaxJointValues));
    const std::size_t comma = text.find(',');
    std::string_view item = text.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    const ParsedNumber q = parse_number(item);
    if (!q)
      throw InputError(fmt::format("joint value {}: {} (radians, or metres for prismatic joints)", index,
                                   number_error_text(q.error, item)));
    values.push_back(q.value);
    if (comma == std::string_view::npos) return values;
    text.remove_prefix(comma + 1);
  }
}

}  // namespace poecal
