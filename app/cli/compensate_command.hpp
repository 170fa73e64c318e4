// `poecal compensate`: joint commands that put the calibrated robot at target
// tool poses (the compensation step of calibration).
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::app {

struct CompensateOptions {
  std::string robot;        // the nominal robot, whose inverse solution seeds the calibrated one
  UrdfChainOptions urdf;
  std::string model;        // calibrated.json
  std::string targets;      // pose CSV, joint columns optional (seeds)
  std::string seed_joints;  // joints CSV, one row per target; empty: none
  std::string out;
};

void add_compensate_command(CLI::App& app, CompensateOptions& options);
int run_compensate(const CompensateOptions& options);

}  // namespace poecal::app
