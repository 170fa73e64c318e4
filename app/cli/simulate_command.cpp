// `poecal simulate`: synthetic measurements of a robot with random kinematic
// errors (or a given actual model) at random (or given) configurations.
#include "commands.hpp"

#include "poecal/pipeline/simulate.hpp"

#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct SimulateArgs {
  RobotArgs robot;
  pipeline::SimulateOptions options;
  std::string kind = "pose", noise = "none";  // as given, for the summary line
};

int run(SimulateArgs& a) {
  pipeline::SimulateOptions& o = a.options;
  o.robot = robot_source(a.robot);
  const pipeline::SimulationRun run = pipeline::run_simulation(o, console_log());
  const std::string actual = o.actual.empty() ? fmt::format("actual seed {}", o.actual_seed) : "actual " + o.actual;
  const std::string joints = o.joints.empty() ? "" : fmt::format(", joints {}", o.joints);
  fmt::print("wrote {} poses of {} data of {} ({}{}, seed {}, noise {}) to {}\n", run.set.size(), a.kind,
             run.actual.name, actual, joints, o.seed, a.noise, o.out);
  return 0;
}

}  // namespace

CLI::Option* add_noise_option(CLI::App& command, NoiseModel& target, std::string& text) {
  return add_parsed_option(
             command, "--noise", target,
             [&text](const std::string& spec) {
               text = spec;
               return pipeline::parse_noise(spec, "");
             },
             "none, uniform:A,B (+-A m, +-B rad per axis), gauss:SP,SR (sigmas) or smr:S (per SMR coordinate)")
      ->type_name("SPEC")
      ->default_str(text);
}

Command add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  SimulateArgs& a = *args;
  pipeline::SimulateOptions& o = a.options;
  CLI::App* c = app.add_subcommand("simulate",
                                   "Write synthetic measurements of a robot with random kinematic errors (or of a "
                                   "given actual model) at random (or given) configurations");
  add_robot_options(*c, a.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  add_named_option(*c, "--kind", o.kind, kind_values(true),
                   "pose, smr3, point or points (a rigid body of --points markers)", &a.kind)
      ->default_str(a.kind);
  c->add_option("--points", o.points, "k, the points of the rigid body of --kind points (simulated_body_layout)")
      ->check(CLI::Range(3, 80))
      ->capture_default_str();
  CLI::Option* poses = c->add_option("--poses", o.poses, "Number of poses, drawn within the joint limits")
                           ->check(CLI::Range(1, 100000000))
                           ->capture_default_str();
  c->add_option("--joints", o.joints,
                "The configurations instead: CSV q1..qn, one pose per row (other columns, such as a measurement "
                "file's, are ignored)")
      ->excludes(poses);
  add_read_options(*c, o.read, false);
  add_noise_option(*c, o.noise, a.noise);
  c->add_option("--seed", o.seed, "Seed of the joint values and the noise")->capture_default_str();
  CLI::Option* actual_seed =
      c->add_option("--actual-seed", o.actual_seed, "Seed of the actual robot's kinematic errors")
          ->capture_default_str();
  c->add_option("--actual", o.actual,
                "The actual robot instead: a model file (JSON, such as --write-actual or calibrate's calibrated.json)")
      ->excludes(actual_seed);
  c->add_option("--compliance-values", o.compliance_values,
                "K1,..,Kn: an elastic actual robot, a compliance per joint (rad/Nm, prismatic m/N) deflecting it "
                "under its masses")
      ->delimiter(',')
      ->type_name("K1,..,Kn");
  add_parsed_option(*c, "--gravity", o.loading.gravity, pipeline::parse_vector3,
                    "X,Y,Z: gravity in the robot's base frame for --compliance-values, m/s^2 (default 0,0,-9.81)")
      ->type_name("X,Y,Z");
  add_parsed_option(*c, "--payload", o.loading.payload, pipeline::parse_payload,
                    "MASS[,X,Y,Z]: a payload at the tool for --compliance-values, kg, centre in the tool frame (m)")
      ->type_name("MASS[,X,Y,Z]");
  c->add_option("--out", o.out, "Measurement CSV to write")->required();
  c->add_option("--write-actual", o.write_actual, "Also write the simulated actual robot as a model file (JSON)");
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
