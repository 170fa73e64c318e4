// The text of a PDF as pdftotext (poppler) extracts it, for checking the
// numbers a report prints; pages end in '\f'.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace poecal::reports::test {

inline std::string pdf_text(const std::string& pdf) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / fmt::format("poecal-report-test-{}.pdf", ::getpid());
  std::ofstream(path, std::ios::binary) << pdf;
  std::string text;
  if (std::FILE* p = ::popen(fmt::format("'{}' -q '{}' -", POECAL_PDFTOTEXT, path.string()).c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) text.append(buffer, n);
    ::pclose(p);
  }
  fs::remove(path);
  return text;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline int page_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\f')); }

}  // namespace poecal::reports::test
