#include "poecal/pipeline/simulate.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/read_options.hpp"

#include <fmt/format.h>

#include <sstream>

namespace poecal::pipeline {

namespace {

/// The given actual robot: its joints must be the nominal's, one for one, so
/// that the joint file reads alike for both.
Model actual_model(const std::string& path, const Model& nominal) {
  Model actual = load_model_file(path);
  if (actual.dof() != nominal.dof())
    throw_input_error(path, 0, "", "the actual robot has {} joints, robot '{}' {}", actual.dof(), nominal.name,
                      nominal.dof());
  for (std::size_t i = 0; i < actual.joints.size(); ++i)
    if (actual.joints[i].type != nominal.joints[i].type)
      throw_input_error(path, 0, "", "joint {} of the actual robot is {}, of robot '{}' {}", i + 1,
                        actual.joints[i].type == JointType::revolute ? "revolute" : "prismatic", nominal.name,
                        nominal.joints[i].type == JointType::revolute ? "revolute" : "prismatic");
  return actual;
}

/// --compliance-values: the actual robot deflects under its masses.
void make_elastic(Model& actual, const std::vector<double>& k, const Loading& loading) {
  if (k.size() != static_cast<std::size_t>(actual.dof()))
    throw UsageError(fmt::format("--compliance-values: {} values for the {} joints of robot '{}'", k.size(),
                                 actual.dof(), actual.name));
  if (actual.masses.empty())
    throw InputError(fmt::format("--compliance-values: robot '{}' has no masses for gravity to load its joints with",
                                 actual.name));
  actual.compliance = Compliance{k, loading};
  check_compliance(actual, *actual.compliance);
}

}  // namespace

SimulationRun run_simulation(const SimulateOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot.robot},
                                               {"--actual", o.actual},
                                               {"--joints", o.joints},
                                               {"--write-actual", o.write_actual}});
  refuse_overwriting_inputs({"--write-actual", o.write_actual},
                            {{"--robot", o.robot.robot}, {"--actual", o.actual}, {"--joints", o.joints}});
  const Model nominal = load_robot(o.robot, log);
  SimulationRun run{{}, o.actual.empty() ? perturbed_robot(nominal, o.actual_seed) : actual_model(o.actual, nominal)};
  if (!o.compliance_values.empty()) make_elastic(run.actual, o.compliance_values, o.loading);
  Random rng(o.seed);  // draws the joints (unless given), then the noise
  const Eigen::MatrixXd joints = o.joints.empty() ? random_joints(nominal, o.poses, rng)
                                                  : read_model_joints(o.joints, o.read, nominal, log);
  run.set = simulate_measurements(run.actual, joints, o.kind, o.noise, rng, o.out, o.points);
  std::ostringstream csv;
  write_measurements(csv, run.set);
  write_file_atomically(o.out, csv.str());
  if (!o.write_actual.empty())
    write_file_atomically(o.write_actual, model_to_json(with_meshes_relative_to(run.actual, o.write_actual)));
  return run;
}

}  // namespace poecal::pipeline
