#include "poecal/pipeline/robot_source.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>

namespace poecal::pipeline {

Model load_robot(const RobotSource& source, const Log& log) {
  if (!is_urdf_path(source.robot)) {
    if (!source.urdf.empty())
      throw InputError(
          fmt::format("--base-link, --tip-link, --package-path, --allow-any-path, --joint and --geometry apply to URDF "
                      "robots, not to '{}'",
                      source.robot));
    return poecal::load_robot(source.robot);
  }
  const UrdfChain& c = source.urdf;
  UrdfModel loaded =
      load_urdf(source.robot, {c.base_link, c.tip_link, c.package_path, c.allow_any_path, c.joint_values, c.geometry});
  for (const std::string& w : loaded.warnings) log.warn(w);
  return std::move(loaded.model);
}

}  // namespace poecal::pipeline
