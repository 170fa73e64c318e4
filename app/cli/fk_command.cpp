// `poecal fk`: a model's tool poses (or points) at the joint rows of a file.
#include "commands.hpp"

#include "poecal/pipeline/fk.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct FkArgs {
  RobotArgs robot;
  pipeline::FkOptions options;
  std::string kind = "pose";  // as given, for the summary line
};

int run(FkArgs& a) {
  pipeline::FkOptions& o = a.options;
  o.robot = robot_source(a.robot);
  const pipeline::FkRun run = pipeline::run_fk(o, console_log());
  fmt::print("wrote {} poses of {} data of {} at the joints of {} to {}\n", run.set.size(), a.kind, run.robot, o.joints,
             o.out);
  return 0;
}

}  // namespace

Command add_fk_command(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  FkArgs& a = *args;
  pipeline::FkOptions& o = a.options;
  CLI::App* c = app.add_subcommand(
      "fk", "Write a model's tool poses (or points) at the joint rows of a file, as a noise-free measurement file");
  add_robot_options(*c, a.robot,
                    "Built-in robot (ur5, kr500, scara), model file (JSON, such as calibrated.json) or URDF")
      ->required();
  c->add_option("--joints", o.joints,
                "CSV q1..qn, one pose per row (other columns, such as a measurement file's, are ignored)")
      ->required();
  add_named_option(*c, "--kind", o.kind, kind_values(true),
                   "pose, smr3, point or points (a rigid body of --points markers), laid out as simulate lays them",
                   &a.kind)
      ->default_str(a.kind);
  c->add_option("--points", o.points, "k, the points of the rigid body of --kind points (as simulate's --points)")
      ->check(CLI::Range(3, 80))
      ->capture_default_str();
  add_read_options(*c, o.read, false);
  c->add_option("--out", o.out, "Measurement CSV to write")->required();
  c->add_flag("--force", o.force, "Replace --out when it exists");
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
