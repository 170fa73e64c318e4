// The subcommands of `poecal`: each adds its options to the command line,
// parsed into the pipeline's typed options, and runs: it calls the pipeline,
// prints what the run did and returns the process exit code.
#pragma once

#include "cli_options.hpp"

#include "poecal/pipeline/calibrate.hpp"
#include "poecal/pipeline/compare.hpp"
#include "poecal/pipeline/compensate.hpp"
#include "poecal/pipeline/demo.hpp"
#include "poecal/pipeline/export_model.hpp"
#include "poecal/pipeline/plan.hpp"
#include "poecal/pipeline/render_robots.hpp"
#include "poecal/pipeline/report.hpp"
#include "poecal/pipeline/simulate.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace poecal::cli {

struct CalibrateArgs {
  RobotArgs robot;
  pipeline::CalibrateOptions options;
  bool no_report = false, no_render = false;
  bool register_frames = false, no_register = false;
};

struct DemoArgs {
  RobotArgs robot;  // empty: the bundled UR5 data
  pipeline::DemoOptions options;
  bool no_report = false, no_render = false;
};

struct SimulateArgs {
  RobotArgs robot;
  pipeline::SimulateOptions options;
  std::string kind = "pose", noise = "none";  // as given, for the summary line
};

struct RenderArgs {
  RobotArgs robot;
  pipeline::RenderCommandOptions options;
  std::pair<int, int> size{1280, 960};  // --size, in options.render when run
};

struct ReportArgs {
  pipeline::ReportCommandOptions options;
  std::vector<record::Reference> references;  // --reference: replace the file's
};

struct CompareArgs {
  RobotArgs robot{"kr500", {}, {}, {}, false};
  pipeline::CompareOptions options;
  std::string methods;                       // comma-separated; empty: all
  std::string noise = "gauss:0.0005,0.005";  // the paper's Calibration II, as given
  bool no_report = false;
};

struct CompensateArgs {
  RobotArgs robot;
  pipeline::CompensateOptions options;
};

struct PlanArgs {
  RobotArgs robot;
  pipeline::PlanCommandOptions options;
  std::string kind = "pose", criterion = "o1";  // as given, for the summary line
};

struct ExportArgs {
  RobotArgs model;
  pipeline::ExportCommandOptions options;
  std::string format = "poe";  // as given, for the summary line
};

void add_calibrate_command(CLI::App& app, CalibrateArgs& args);
void add_demo_command(CLI::App& app, DemoArgs& args);
void add_simulate_command(CLI::App& app, SimulateArgs& args);
void add_render_command(CLI::App& app, RenderArgs& args);
void add_report_command(CLI::App& app, ReportArgs& args);
void add_compare_command(CLI::App& app, CompareArgs& args);
void add_compensate_command(CLI::App& app, CompensateArgs& args);
void add_plan_command(CLI::App& app, PlanArgs& args);
void add_export_command(CLI::App& app, ExportArgs& args);

int run_calibrate(CalibrateArgs& args);
int run_demo(DemoArgs& args);
int run_simulate(SimulateArgs& args);
int run_render(RenderArgs& args);
int run_report(ReportArgs& args);
int run_compare(CompareArgs& args);
int run_compensate(CompensateArgs& args);
int run_plan(PlanArgs& args);
int run_export(ExportArgs& args);

/// Adds --noise SPEC, parsed into `target`, with the text as given in `text`
/// (whose value is the default shown).
CLI::Option* add_noise_option(CLI::App& command, NoiseModel& target, std::string& text);

/// Adds --reference (repeatable) storing the parsed figures into `target`.
CLI::Option* add_reference_option(CLI::App& command, std::vector<record::Reference>& target);

/// What `calibrate` and `demo` print after a run: the full report, the files.
void print_calibration_run(const pipeline::CalibrationRun& run);

}  // namespace poecal::cli
