// `poecal render`: draws the nominal robot and the models given, at given
// joint values, into a PNG file.
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct RenderCommandOptions {
  std::string robot;
  UrdfChainOptions urdf;
  std::string actual;      // empty: none
  std::string calibrated;  // empty: none
  std::string joints;      // "q1,...,qn"; empty: all zero
  std::string view = "iso";
  std::string magnify = "auto";
  std::string size = "1280x960";
  std::string background = "white";
  std::string layout = "overlay";
  std::string out;
};

void add_render_command(CLI::App& app, RenderCommandOptions& options);
int run_render(const RenderCommandOptions& options);

}  // namespace poecal::app
