// `poecal compare`: a Monte Carlo comparison of the identification methods on
// simulated data (the paper's protocol), written as compare.json, a run log
// with the run times, compare.pdf and PNG figures.
#pragma once

#include "poecal/estimate/method_study.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <filesystem>
#include <string>

namespace poecal::pipeline {

struct CompareOptions {
  RobotSource robot{"kr500", {}};
  StudySettings settings;  // the paper's Calibration II on pose data, 100 trials, every method
  std::string out = "compare";
  bool force = false;
  bool report = true;  // compare.pdf and figures/*.png
};

struct CompareRun {
  MethodStudy study;  // study.full_report() is what `poecal compare` prints
  double wall_seconds = 0;
  std::filesystem::path folder;
  std::size_t report_files = 0;  // compare.pdf and the figures; 0 without the report
};

/// UsageError before any work when the poses cannot determine the robot's
/// parameters or a listed method cannot handle the data; progress per trial
/// goes to `log`.
CompareRun run_compare(const CompareOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
