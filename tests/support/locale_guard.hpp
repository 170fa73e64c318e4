// A German locale (decimal comma) for the tests that show number reading and
// writing do not depend on the locale.
#pragma once

#include <clocale>
#include <locale>
#include <optional>
#include <stdexcept>
#include <string>

namespace poecal::test {

/// Sets the global C++ and C locale for one test and restores both.
class GlobalLocale {
 public:
  explicit GlobalLocale(const std::locale& locale)
      : previous_(std::locale::global(locale)), previous_c_(std::setlocale(LC_ALL, nullptr)) {
    std::setlocale(LC_ALL, locale.name().c_str());
  }
  ~GlobalLocale() {
    std::locale::global(previous_);
    std::setlocale(LC_ALL, previous_c_.c_str());
  }
  GlobalLocale(const GlobalLocale&) = delete;
  GlobalLocale& operator=(const GlobalLocale&) = delete;

 private:
  std::locale previous_;
  std::string previous_c_;
};

/// de_DE.UTF-8 (.ci/setup generates it), or nullopt where it is not installed.
inline std::optional<std::locale> german_locale() {
  try {
    return std::locale("de_DE.UTF-8");
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

}  // namespace poecal::test
