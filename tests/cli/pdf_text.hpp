// The text of a PDF, by pdftotext (POECAL_PDFTOTEXT, which cli_tests define):
// what a report page says, for the tests that read it.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace poecal::test {

inline std::string pdf_text(const std::filesystem::path& pdf) {
  std::string text;
  if (std::FILE* p = ::popen(fmt::format("'{}' -q '{}' -", POECAL_PDFTOTEXT, pdf.string()).c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) text.append(buffer, n);
    ::pclose(p);
  }
  return text;
}

}  // namespace poecal::test
