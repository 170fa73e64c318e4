// `poecal plan`: which configurations to measure, chosen from candidates to
// maximise an observability criterion.
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace poecal::app {

struct PlanCommandOptions {
  std::string robot;
  UrdfChainOptions urdf;
  int candidates = 5000;
  std::string candidates_file;  // joints CSV instead of random candidates
  int select = 50;
  std::string kind = "pose";
  std::string criterion = "o1";
  std::string limits;           // joints CSV: row 1 lower, row 2 upper limits
  double z_min = -1e300;        // workspace filter: tool origin above this plane
  std::string sigma = "0.0005,0.005";
  int exchange_passes = 2;
  std::uint64_t seed = 1;
  std::string out;
};

void add_plan_command(CLI::App& app, PlanCommandOptions& options);
int run_plan(const PlanCommandOptions& options);

}  // namespace poecal::app
