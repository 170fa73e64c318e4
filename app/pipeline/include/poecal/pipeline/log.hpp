// Where the workflow's messages go while it runs: warnings (a mesh missing, a
// joint value far outside its limits) and the progress of long runs. The
// command line prints them; a C++ caller may collect them or let them go.
#pragma once

#include <functional>
#include <string_view>

namespace poecal::pipeline {

struct Log {
  /// One warning, without a prefix ("cal.csv:12: column 'q2': ...").
  std::function<void(std::string_view)> warning;
  /// `done` of `total` units (trials) finished; from worker threads, one call at a time.
  std::function<void(int done, int total)> progress;

  void warn(std::string_view message) const {
    if (warning) warning(message);
  }
};

}  // namespace poecal::pipeline
