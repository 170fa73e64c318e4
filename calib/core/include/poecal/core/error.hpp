// The error tiers of poecal: a request that cannot be carried out (exit 2), bad
// user input (exit 3), data that cannot determine the model (exit 4). Solver
// outcomes are result structs, not errors.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace poecal {

/// Bad input: a file, a row, a field or an option value. The message names the
/// place ("cal.csv:12: column 'qw': ...") and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The data cannot determine the model (fewer equations than parameters) or the
/// iteration diverged.
class NotIdentifiableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A request that poecal cannot carry out as asked (exit 2): e.g. a method
/// that cannot handle the data or the model it is given.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line: column 'name': message"; line 0 means the whole file, an empty
/// field the whole row.
inline std::string input_location(std::string_view file, std::size_t line, std::string_view field) {
  std::string where(file);
  if (line > 0) where += fmt::format(":{}", line);
  if (!field.empty()) where += fmt::format(": column '{}'", field);
  return where;
}

template <typename... Args>
[[noreturn]] void throw_input_error(std::string_view file, std::size_t line, std::string_view field,
                                    fmt::format_string<Args...> format, Args&&... args) {
  throw InputError(input_location(file, line, field) + ": " + fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace poecal
