// `poecal demo`: the main job on bundled data. It calibrates the UR5 data set
// compiled into the library (three SMR points per pose, laser-tracker noise)
// against its simulated truth, or simulated data of any robot by the same
// recipe, and writes the results, the renders and the report.
#pragma once

#include "poecal/pipeline/calibrate.hpp"

#include <optional>
#include <string>

namespace poecal::pipeline {

struct DemoOptions {
  /// Empty: the bundled UR5 data; else data simulated of this robot (seeds 1
  /// and 2, actual seed 7, smr3, noise smr:2.5e-5).
  std::optional<RobotSource> robot;
  OutputOptions output;
  std::string out = "poecal-demo";
};

struct DemoRun {
  std::string description;  // "poecal demo: UR5, assets/demo/ur5_calibration.csv and ..."
  CalibrationRun run;
};

DemoRun run_demo(const DemoOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
