// `poecal export`: a (calibrated) model as a DH or MDH table, as POE screw
// axes or as a URDF, checked by loading the written file back.
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct ExportCommandOptions {
  std::string model;  // calibrated.json, any model file, a URDF or a built-in robot
  UrdfChainOptions urdf;
  std::string format = "poe";
  std::string out;
};

void add_export_command(CLI::App& app, ExportCommandOptions& options);
int run_export(const ExportCommandOptions& options);

}  // namespace poecal::app
