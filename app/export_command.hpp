// `poecal export`: a robot model written in another format (URDF).
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct ExportCommandOptions {
  std::string robot;
  UrdfChainOptions urdf;
  std::string format = "urdf";
  std::string out;
};

void add_export_command(CLI::App& app, ExportCommandOptions& options);
int run_export(const ExportCommandOptions& options);

}  // namespace poecal::app
