// `poecal export`: a (calibrated) model as a DH or MDH table, as POE screw
// axes, as a URDF (alone, or written into the robot's own URDF) or as UR's
// kinematics file, checked by reading the written file back.
#pragma once

#include "poecal/io/model_export.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

/// Random configurations the written file is compared on.
inline constexpr int kExportCheckConfigurations = 1000;

struct ExportCommandOptions {
  RobotSource model;  // calibrated.json, any model file, a URDF or a built-in robot
  ExportFormat format = ExportFormat::poe;
  std::string out;
  /// The robot's own URDF: urdf writes the calibration into a copy of it;
  /// ur-kinematics (which needs it) takes UR's base frame from it.
  std::string into;
};

struct ExportRun {
  std::string robot;
  /// dh, mdh: for each pair of consecutive joints the tilt the table cannot
  /// represent (rad, 0 where it can); empty for poe and urdf.
  std::vector<double> unrepresented_angle;
  /// The written file read back, against the model, over kExportCheckConfigurations.
  ExportResidual residual;
  /// --into: the joints changed, the link added for the tool frame (empty:
  /// none), and the joints kept, each checked to have its transform.
  std::vector<std::string> changed_joints;
  std::string tool_link;
  std::size_t kept_joints = 0;
  /// ur-kinematics: the tool frame in tool0, the TCP the file cannot hold.
  std::optional<SE3> tcp;
};

ExportRun run_export(const ExportCommandOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
