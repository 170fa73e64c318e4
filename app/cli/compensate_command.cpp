// `poecal compensate`: joint commands that put the calibrated robot at target tool poses.
#include "commands.hpp"

#include "poecal/pipeline/compensate.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct CompensateArgs {
  RobotArgs robot;
  pipeline::CompensateOptions options;
};

int run(CompensateArgs& a) {
  pipeline::CompensateOptions& o = a.options;
  o.robot = robot_source(a.robot);
  const pipeline::CompensationRun run = pipeline::run_compensation(o, console_log());
  fmt::print("{} targets: {} reached (largest residual {:.2g} m, {:.2g} rad), {} singular, {} unreachable; {:.3f} s; "
             "wrote {}\n",
             run.targets, run.reached, run.worst_position, run.worst_orientation, run.singular, run.unreachable,
             run.seconds, o.out);
  return 0;
}

}  // namespace

Command add_compensate_command(CLI::App& app) {
  auto args = std::make_shared<CompensateArgs>();
  CompensateArgs& a = *args;
  pipeline::CompensateOptions& o = a.options;
  CLI::App* c = app.add_subcommand("compensate", "Joint commands that put the calibrated robot at target tool poses");
  add_robot_options(*c, a.robot,
                    "The nominal robot: built-in name, model file or URDF (its inverse solution is the seed)")
      ->required();
  c->add_option("--model", o.model, "The calibrated model (calibrated.json of `poecal calibrate`)")->required();
  c->add_option("--targets", o.targets,
                "Target tool poses: CSV [q1..qn,]x,y,z,qw,qx,qy,qz (joint columns seed the solution)")
      ->required();
  c->add_option("--seed-joints", o.seed_joints, "Seeds: CSV q1..qn, one row per target");
  add_read_options(*c, o.read, true);
  c->add_option("--out", o.out, "CSV to write: q1..qn,status,position_residual_m,orientation_residual_rad")->required();
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
