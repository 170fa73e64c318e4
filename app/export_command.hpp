// `poecal export`: a (calibrated) model as a DH or MDH table or as POE screw
// axes, checked by loading the written file back.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct ExportCommandOptions {
  std::string model;  // calibrated.json, any model file or a built-in robot
  std::string format = "poe";
  std::string out;
};

void add_export_command(CLI::App& app, ExportCommandOptions& options);
int run_export(const ExportCommandOptions& options);

}  // namespace poecal::app
