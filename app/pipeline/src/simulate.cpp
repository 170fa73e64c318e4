#include "poecal/pipeline/simulate.hpp"

#include "poecal/io/input_guard.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"

#include <sstream>

namespace poecal::pipeline {

SimulationRun run_simulation(const SimulateOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot.robot}, {"--write-actual", o.write_actual}});
  refuse_overwriting_inputs({"--write-actual", o.write_actual}, {{"--robot", o.robot.robot}});
  const Model nominal = load_robot(o.robot, log);
  SimulationRun run{{}, perturbed_robot(nominal, o.actual_seed)};
  Random rng(o.seed);
  const Eigen::MatrixXd joints = random_joints(nominal, o.poses, rng);
  run.set = simulate_measurements(run.actual, joints, o.kind, o.noise, rng, o.out, o.points);
  std::ostringstream csv;
  write_measurements(csv, run.set);
  write_file_atomically(o.out, csv.str());
  if (!o.write_actual.empty()) write_file_atomically(o.write_actual, model_to_json(run.actual));
  return run;
}

}  // namespace poecal::pipeline
