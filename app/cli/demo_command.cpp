// `poecal demo`: the main job on the bundled data.
#include "commands.hpp"

#include "poecal/pipeline/demo.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct DemoArgs {
  RobotArgs robot;  // empty: the bundled UR5 data
  pipeline::DemoOptions options;
  bool no_report = false, no_render = false;
};

int run(DemoArgs& a) {
  pipeline::DemoOptions& o = a.options;
  if (!a.robot.robot.empty()) o.robot = robot_source(a.robot);
  o.output.report = !a.no_report;
  o.output.render = !a.no_render;
  const pipeline::DemoRun demo = pipeline::run_demo(o, console_log());
  fmt::print("{}\n", demo.description);
  print_calibration_run(demo.run);
  return 0;
}

}  // namespace

Command add_demo_command(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  DemoArgs& a = *args;
  CLI::App* c = app.add_subcommand("demo", "Calibrate the bundled UR5 data set (assets/demo), or simulated data of "
                                           "--robot, and write the results");
  add_robot_options(*c, a.robot,
                    "Built-in robot, model file (JSON) or URDF: calibrate simulated data of it (seeds 1 and 2, actual "
                    "seed 7, smr3, laser-tracker noise smr:2.5e-5) instead of the bundled UR5 data");
  CLI::Option* arrows = add_error_arrows_option(*c, a.options.output.error_arrows);
  c->add_option("--out", a.options.out, "Output folder")->capture_default_str();
  c->add_flag("--force", a.options.output.force, std::string(kForceHelp));
  c->add_flag("--no-report", a.no_report, "Do not write report.pdf and figures/*.png");
  arrows->excludes(c->add_flag("--no-render", a.no_render,
                               "Do not render the robots and the error field (figures/robot_*.png, "
                               "figures/error_field.png)"));
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
