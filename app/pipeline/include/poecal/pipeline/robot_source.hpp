// Which robot a command works on: a built-in name, a JSON model file or a
// URDF with the chain to take from it.
#pragma once

#include "poecal/core/model.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/pipeline/log.hpp"

#include <map>
#include <string>
#include <vector>

namespace poecal::pipeline {

/// For URDF robots: the chain from `base_link` to `tip_link` (empty: the root,
/// the end of the longest chain), the folders searched for package:// meshes,
/// whether meshes may be read from anywhere, the joints off the chain and what
/// is drawn (UrdfOptions).
struct UrdfChain {
  std::string base_link;
  std::string tip_link;
  std::vector<std::string> package_path;
  bool allow_any_path = false;
  std::map<std::string, double> joint_values{};
  UrdfGeometry geometry = UrdfGeometry::visual;

  bool empty() const {
    return base_link.empty() && tip_link.empty() && package_path.empty() && !allow_any_path && joint_values.empty() &&
           geometry == UrdfGeometry::visual;
  }
};

struct RobotSource {
  std::string robot;  // "ur5", "robot.json", "robot.urdf"
  UrdfChain urdf;
};

/// The robot's model; a URDF reader's warnings (missing meshes) go to `log`.
/// The URDF chain options with a robot that is not a URDF are an InputError.
Model load_robot(const RobotSource& source, const Log& log = {});

}  // namespace poecal::pipeline
