// Numbers in files and options, read by std::from_chars: "0.5" is a half under
// every locale (a German LC_NUMERIC never turns it into 0 or 5).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace poecal {

enum class NumberError { none, empty, not_a_number, out_of_range, not_finite };

struct ParsedNumber {
  double value = 0;
  NumberError error = NumberError::none;
  explicit operator bool() const { return error == NumberError::none; }
};

/// A quaternion in a file further than this from unit norm is a data error
/// (wrong column, truncated digits), not rounding: rejected, not normalised.
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// The whole of `text` as a finite double; a leading '+' is accepted (some
/// writers emit it), surrounding blanks are not.
ParsedNumber parse_number(std::string_view text);

/// "expected a number, got '1;5'", "expected a number, got an empty field" and
/// the like, for messages about `text`, which parse_number rejected.
std::string number_error_text(NumberError error, std::string_view text);

/// True when `left,right` reads as one number split at a decimal comma ("-0", "25").
bool looks_like_decimal_comma(std::string_view left, std::string_view right);

/// The `--joints` list "Q1,...,QN" (radians, metres for prismatic joints).
/// Throws InputError naming the item and its position (the caller adds the option).
std::vector<double> parse_joint_list(std::string_view text);

}  // namespace poecal
