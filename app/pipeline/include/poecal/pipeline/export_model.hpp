// `poecal export`: a (calibrated) model as a DH or MDH table, as POE screw
// axes or as a URDF, checked by loading the written file back.
#pragma once

#include "poecal/io/model_export.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <string>
#include <vector>

namespace poecal::pipeline {

/// Random configurations the written file is compared on.
inline constexpr int kExportCheckConfigurations = 1000;

struct ExportCommandOptions {
  RobotSource model;  // calibrated.json, any model file, a URDF or a built-in robot
  ExportFormat format = ExportFormat::poe;
  std::string out;
};

struct ExportRun {
  std::string robot;
  /// dh, mdh: for each pair of consecutive joints the tilt the table cannot
  /// represent (rad, 0 where it can); empty for poe and urdf.
  std::vector<double> unrepresented_angle;
  /// The written file read back, against the model, over kExportCheckConfigurations.
  ExportResidual residual;
};

ExportRun run_export(const ExportCommandOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
