#include "robot_option.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace poecal::app {

void add_urdf_options(CLI::App& command, UrdfChainOptions& o) {
  command.add_option("--base-link", o.base_link, "URDF robots: the link of {S} (default: the root link)");
  command.add_option("--tip-link", o.tip_link, "URDF robots: the link of {T} (default: the end of the longest chain)");
  command.add_option("--package-path", o.package_path,
                     "URDF robots: DIR[:DIR...] searched for package:// meshes (a folder NAME, or one whose "
                     "package.xml names it), before the URDF's own folder and its parents");
  command.add_flag("--allow-any-path", o.allow_any_path,
                   "URDF robots: read meshes from anywhere; otherwise only from the package path, the URDF's folder "
                   "and ROS packages above it (a package.xml naming them)");
}

Model load_robot(const std::string& robot, const UrdfChainOptions& urdf) {
  if (!is_urdf_path(robot)) {
    if (!urdf.base_link.empty() || !urdf.tip_link.empty() || !urdf.package_path.empty() || urdf.allow_any_path)
      throw InputError(fmt::format(
          "--base-link, --tip-link, --package-path and --allow-any-path apply to URDF robots, not to '{}'", robot));
    return poecal::load_robot(robot);
  }
  UrdfOptions options{urdf.base_link, urdf.tip_link, split_package_path(urdf.package_path), urdf.allow_any_path};
  UrdfModel loaded = load_urdf(robot, options);
  for (const std::string& w : loaded.warnings) fmt::print(stderr, "poecal: warning: {}\n", w);
  return std::move(loaded.model);
}

}  // namespace poecal::app
