#include "progress.hpp"

#include <fmt/format.h>

#include <unistd.h>

namespace poecal::cli {

ProgressReport::ProgressReport(std::FILE* out, std::string what)
    : out_(out), what_(std::move(what)), terminal_(isatty(fileno(out)) == 1) {}

void ProgressReport::update(int done, int total) {
  if (total <= 0) return;
  if (terminal_) {
    constexpr int kWidth = 40;
    const int filled = done * kWidth / total;
    fmt::print(out_, "\r[{}{}] {}/{} {}", std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(kWidth - filled), ' '), done, total, what_);
    if (done == total) fmt::print(out_, "\n");
    std::fflush(out_);
    return;
  }
  const int tenth = done * 10 / total;
  if (tenth <= last_tenth_) return;
  last_tenth_ = tenth;
  fmt::print(out_, "poecal: {}/{} {} ({}%)\n", done, total, what_, done * 100 / total);
  std::fflush(out_);
}

}  // namespace poecal::cli
