// The subcommands of `poecal`: each parses nothing itself (main.cpp does) and
// returns the process exit code.
#pragma once

#include "robot_option.hpp"

#include "poecal/estimate/identification.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace poecal::app {

struct CalibrateOptions {
  std::string robot;
  UrdfChainOptions urdf;
  std::string calibration;
  std::string verification;  // empty: none
  std::string method = "ml";
  std::string sigma;         // "SP,SR" or empty
  int max_iterations = 20;
  std::string actual;        // model file of the true robot, or empty
  bool no_report = false;
  bool no_render = false;
  std::string out = "poecal-out";
  bool force = false;  // --force: write into a folder poecal did not write
  bool register_frames = false;     // --register
  bool no_register = false;         // --no-register
  std::vector<std::string> references;  // --reference LABEL=RMS_MM
};

struct SimulateOptions {
  std::string robot;
  UrdfChainOptions urdf;
  std::string kind = "pose";
  int points = 4;  // k of --kind points
  int poses = 50;
  std::string noise = "none";
  std::uint64_t seed = 1;
  std::uint64_t actual_seed = 1;
  std::string out;
  std::string write_actual;  // empty: not written
};

struct DemoOptions {
  std::string robot;  // empty: the bundled UR5 data; else simulated data of this robot
  UrdfChainOptions urdf;
  std::string out = "poecal-demo";
  bool force = false;
  bool no_report = false;
  bool no_render = false;
};

struct ReportCommandOptions {
  std::string result;  // path of a result.json
  std::string out;
  int dpi = 150;
  bool svg = false;
  bool force = false;
  std::vector<std::string> references;  // --reference LABEL=RMS_MM: replace result.json's
};

void add_calibrate_command(CLI::App& app, CalibrateOptions& options);
void add_simulate_command(CLI::App& app, SimulateOptions& options);
void add_demo_command(CLI::App& app, DemoOptions& options);
void add_report_command(CLI::App& app, ReportCommandOptions& options);

int run_calibrate(const CalibrateOptions& options);
int run_simulate(const SimulateOptions& options);
int run_demo(const DemoOptions& options);
int run_report(const ReportCommandOptions& options);

}  // namespace poecal::app
