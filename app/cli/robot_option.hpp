// The robot options every command shares: --robot NAME|FILE and, for URDF
// files, --base-link, --tip-link, --package-path and --allow-any-path.
#pragma once

#include "poecal/core/model.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct UrdfChainOptions {
  std::string base_link;
  std::string tip_link;
  std::string package_path;  // DIR[:DIR...]
  bool allow_any_path = false;
};

/// Adds --base-link, --tip-link, --package-path and --allow-any-path to a subcommand.
void add_urdf_options(CLI::App& command, UrdfChainOptions& options);

/// A built-in robot, a JSON model file or a URDF (with the chain options);
/// the URDF reader's warnings (missing meshes) go to stderr. The URDF
/// options with a robot that is not a URDF are an InputError.
Model load_robot(const std::string& robot, const UrdfChainOptions& urdf);

}  // namespace poecal::app
