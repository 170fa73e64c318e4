#include "commands.hpp"
#include "input_guard.hpp"
#include "noise_option.hpp"
#include "output.hpp"

#include "poecal/io/model_file.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

#include <sstream>

namespace poecal::app {

void add_simulate_command(CLI::App& app, SimulateOptions& o) {
  CLI::App* c = app.add_subcommand("simulate", "Write synthetic measurements of a robot with random kinematic errors");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--kind", o.kind, "pose, smr3, point or points (a rigid body of --points markers)")
      ->check(CLI::IsMember({"pose", "smr3", "point", "points"}))
      ->capture_default_str();
  c->add_option("--points", o.points, "k, the points of the rigid body of --kind points (simulated_body_layout)")
      ->check(CLI::Range(3, 80))
      ->capture_default_str();
  c->add_option("--poses", o.poses, "Number of poses")->check(CLI::Range(1, 100000000))->capture_default_str();
  c->add_option("--noise", o.noise, kNoiseHelp)
      ->check(noise_validator())
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the joint values and the noise")->capture_default_str();
  c->add_option("--actual-seed", o.actual_seed, "Seed of the actual robot's kinematic errors")->capture_default_str();
  c->add_option("--out", o.out, "Measurement CSV to write")->required();
  c->add_option("--write-actual", o.write_actual, "Also write the simulated actual robot as a model file (JSON)");
}

int run_simulate(const SimulateOptions& o) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot}, {"--write-actual", o.write_actual}});
  refuse_overwriting_inputs({"--write-actual", o.write_actual}, {{"--robot", o.robot}});
  const Model nominal = load_robot(o.robot, o.urdf);
  const MeasurementKind kind = o.kind == "pose"     ? MeasurementKind::pose
                               : o.kind == "smr3"   ? MeasurementKind::smr3
                               : o.kind == "points" ? MeasurementKind::points
                                                    : MeasurementKind::point;
  const Model actual = perturbed_robot(nominal, o.actual_seed);
  Random rng(o.seed);
  const Eigen::MatrixXd joints = random_joints(nominal, o.poses, rng);
  const MeasurementSet set =
      simulate_measurements(actual, joints, kind, pipeline::parse_noise(o.noise), rng, o.out, static_cast<std::size_t>(o.points));
  std::ostringstream csv;
  write_measurements(csv, set);
  write_file_atomically(o.out, csv.str());
  if (!o.write_actual.empty()) write_file_atomically(o.write_actual, model_to_json(actual));
  fmt::print("wrote {} poses of {} data of {} (actual seed {}, seed {}, noise {}) to {}\n", set.size(), o.kind, actual.name,
             o.actual_seed, o.seed, o.noise, o.out);
  return 0;
}

}  // namespace poecal::app
