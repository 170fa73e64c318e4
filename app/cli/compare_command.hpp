// `poecal compare`: a Monte Carlo comparison of the identification methods on
// simulated data (the paper's protocol), written as compare.json, a run log
// with the run times, compare.pdf and PNG figures.
#pragma once

#include "robot_option.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace poecal::app {

struct CompareOptions {
  std::string robot = "kr500";
  UrdfChainOptions urdf;
  std::string kind = "pose";
  std::string noise = "gauss:0.0005,0.005";  // the paper's Calibration II
  int poses = 50;
  int verification = 20;
  int trials = 100;
  std::string methods;  // comma-separated; empty: all
  std::uint64_t seed = 1;
  int threads = 0;  // 0: one per core
  int max_iterations = 20;
  std::string out = "compare";
  bool force = false;
  bool no_report = false;
};

void add_compare_command(CLI::App& app, CompareOptions& options);
int run_compare(const CompareOptions& options);

}  // namespace poecal::app
