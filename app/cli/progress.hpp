// Progress of a long run on stderr: a bar redrawn in place when stderr is a
// terminal, else (a log, a CI job) a plain line at every 10%.
#pragma once

#include <cstdio>
#include <string>

namespace poecal::cli {

class ProgressReport {
 public:
  /// `what` names the units counted ("trials").
  ProgressReport(std::FILE* out, std::string what);
  void update(int done, int total);

 private:
  std::FILE* out_;
  std::string what_;
  bool terminal_;
  int last_tenth_ = 0;
};

}  // namespace poecal::cli
