#include "poecal/pipeline/demo.hpp"

#include "demo_data.hpp"

#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"

#include <fmt/format.h>

#include <sstream>

namespace poecal::pipeline {

namespace {

MeasurementSet parse_embedded(std::string_view text, std::string_view name) {
  std::istringstream in{std::string(text)};
  return parse_measurements(in, std::string(name));
}

/// The bundled data set's recipe (README, Demo data) applied to any robot.
DemoRun run_simulated_demo(const RobotSource& robot, const DemoOptions& o, const Log& log) {
  const Model nominal = load_robot(robot, log);
  const Model actual = perturbed_robot(nominal, 7);
  const NoiseModel noise{NoiseModel::Type::smr, 2.5e-5, 0};
  Random calibration_rng(1), verification_rng(2);
  const MeasurementSet calibration = simulate_measurements(actual, random_joints(nominal, 30, calibration_rng),
                                                           MeasurementKind::smr3, noise, calibration_rng,
                                                           "calibration");
  const MeasurementSet verification = simulate_measurements(actual, random_joints(nominal, 20, verification_rng),
                                                            MeasurementKind::smr3, noise, verification_rng,
                                                            "verification");
  DemoRun demo;
  demo.description = fmt::format(
      "poecal demo: {} ({} joints), 30 calibration and 20 verification poses simulated (smr3, noise smr:2.5e-5)",
      nominal.name, nominal.dof());
  demo.run = calibrate_and_write({nominal, calibration, &verification, &actual}, IdentificationOptions{},
                                 RegistrationMode::automatic, o.output, o.out, log);
  return demo;
}

}  // namespace

DemoRun run_demo(const DemoOptions& o, const Log& log) {
  if (o.robot) return run_simulated_demo(*o.robot, o, log);
  DemoRun demo;
  demo.description = fmt::format("poecal demo: UR5, {} and {} (three SMR points per pose, laser-tracker noise)",
                                 kDemoCalibrationName, kDemoVerificationName);
  const MeasurementSet calibration = parse_embedded(demo_calibration_csv(), kDemoCalibrationName);
  const MeasurementSet verification = parse_embedded(demo_verification_csv(), kDemoVerificationName);
  // The data set's truth (ur5_actual.json, made with it) is drawn beside the calibrated robot.
  const Model actual = parse_model_json(demo_actual_json(), std::string(kDemoActualName));
  const Model nominal = *builtin_robot("ur5");
  demo.run = calibrate_and_write({nominal, calibration, &verification, &actual}, IdentificationOptions{},
                                 RegistrationMode::automatic, o.output, o.out, log);
  return demo;
}

}  // namespace poecal::pipeline
