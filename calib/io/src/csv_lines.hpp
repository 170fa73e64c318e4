// Internal: the lines and fields of a CSV file as the measurement readers
// take them, with bounds that a hostile file cannot push memory past.
#pragma once

#include "poecal/core/error.hpp"

#include <cstddef>
#include <istream>
#include <string_view>
#include <vector>

namespace poecal::detail {

/// Lines are read into a buffer of this size, so a hostile file (one huge line)
/// cannot exhaust memory; real rows are a few hundred characters.
inline constexpr std::size_t kMaxLineLength = 64 * 1024;

/// A row holds q1..qn and at most a few dozen marker coordinates; a row with
/// more fields than this is not a measurement file (or a hostile one).
inline constexpr std::size_t kMaxFields = 256;

inline constexpr std::string_view kBom = "\xEF\xBB\xBF";
inline constexpr std::string_view kBlank = " \t\r\v\f";

std::string_view trim(std::string_view s);

/// Fills `fields` (reused across rows) with the trimmed comma-separated fields.
/// A field in double quotes (RFC 4180) may hold commas, and "" stands for a
/// quote; it ends on its line. The views point into `line` or, for a field with
/// "" inside, into `unquoted` (reused across rows).
void split_fields(std::string_view line, std::vector<std::string_view>& fields, std::string& unquoted,
                  std::string_view source, std::size_t line_number);

char ascii_lower(char c);

/// Header names are matched case-insensitively: spreadsheets and tracker
/// software write "X" or "QW" as often as "x" or "qw".
bool iequals(std::string_view a, std::string_view b);

/// Physical lines of a stream, numbered from 1. istream::getline into a fixed
/// buffer stops at kMaxLineLength instead of growing a string without bound.
class LineReader {
 public:
  LineReader(std::istream& in, std::string_view source) : in_(in), source_(source), buffer_(kMaxLineLength + 1) {}

  /// The next line that is neither blank nor a '#' comment, trimmed, without the
  /// BOM and the line ending; false at the end of the input. The view is valid
  /// until the next call.
  bool next_content(std::string_view& line) {
    while (next_physical(line)) {
      line = trim(line);
      if (!line.empty() && line.front() != '#') return true;
    }
    return false;
  }

  std::size_t line_number() const { return line_number_; }

 private:
  bool next_physical(std::string_view& line) {
    in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const auto extracted = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) throw_input_error(source_, line_number_ + 1, "", "read error");
    if (in_.fail()) {
      if (extracted == 0) return false;  // end of input
      throw_input_error(source_, line_number_ + 1, "",
                        "line longer than {} characters; a measurement row is much shorter", kMaxLineLength);
    }
    ++line_number_;
    // Without eof the '\n' was extracted too, but not stored.
    line = {buffer_.data(), in_.eof() ? extracted : extracted - 1};
    if (line_number_ == 1 && line.starts_with(kBom)) line.remove_prefix(kBom.size());
    return true;
  }

  std::istream& in_;
  std::string_view source_;
  std::vector<char> buffer_;
  std::size_t line_number_ = 0;
};

}  // namespace poecal::detail
