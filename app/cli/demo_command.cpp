#include "calibrate_command.hpp"
#include "commands.hpp"
#include "demo_data.hpp"
#include "output_folder.hpp"

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

#include <sstream>
#include <string>

namespace poecal::app {

void add_demo_command(CLI::App& app, DemoOptions& o) {
  CLI::App* c = app.add_subcommand("demo", "Calibrate the bundled UR5 data set (assets/demo), or simulated data of "
                                           "--robot, and write the results");
  c->add_option("--robot", o.robot,
                "Built-in robot, model file (JSON) or URDF: calibrate simulated data of it (seeds 1 and 2, actual "
                "seed 7, smr3, laser-tracker noise smr:2.5e-5) instead of the bundled UR5 data");
  add_urdf_options(*c, o.urdf);
  c->add_option("--out", o.out, "Output folder")->capture_default_str();
  c->add_flag("--force", o.force, std::string(kForceHelp));
  c->add_flag("--no-report", o.no_report, "Do not write report.pdf and figures/*.png");
  c->add_flag("--no-render", o.no_render, "Do not render the robots (figures/robot_*.png)");
}

namespace {

MeasurementSet parse_embedded(std::string_view text, std::string_view name) {
  std::istringstream in{std::string(text)};
  return parse_measurements(in, std::string(name));
}

/// The bundled data set's recipe (README, Demo data) applied to any robot.
int run_simulated_demo(const DemoOptions& o) {
  const Model nominal = load_robot(o.robot, o.urdf);
  const Model actual = perturbed_robot(nominal, 7);
  const NoiseModel noise = pipeline::parse_noise("smr:2.5e-5");
  Random calibration_rng(1), verification_rng(2);
  const MeasurementSet calibration = simulate_measurements(
      actual, random_joints(nominal, 30, calibration_rng), MeasurementKind::smr3, noise, calibration_rng, "calibration");
  const MeasurementSet verification = simulate_measurements(
      actual, random_joints(nominal, 20, verification_rng), MeasurementKind::smr3, noise, verification_rng, "verification");
  fmt::print("poecal demo: {} ({} joints), 30 calibration and 20 verification poses simulated (smr3, noise smr:2.5e-5)\n",
             nominal.name, nominal.dof());
  return calibrate_and_write(nominal, calibration, &verification, IdentificationOptions{}, o.out,
                             {!o.no_report, !o.no_render, &actual});
}

}  // namespace

int run_demo(const DemoOptions& o) {
  if (!o.robot.empty()) return run_simulated_demo(o);
  fmt::print("poecal demo: UR5, {} and {} (three SMR points per pose, laser-tracker noise)\n", kDemoCalibrationName,
             kDemoVerificationName);
  const MeasurementSet calibration = parse_embedded(demo_calibration_csv(), kDemoCalibrationName);
  const MeasurementSet verification = parse_embedded(demo_verification_csv(), kDemoVerificationName);
  // The data set's truth (ur5_actual.json, made with it) is drawn beside the calibrated robot.
  const Model actual = parse_model_json(demo_actual_json(), std::string(kDemoActualName));
  return calibrate_and_write(*builtin_robot("ur5"), calibration, &verification, IdentificationOptions{}, o.out,
                             {!o.no_report, !o.no_render, &actual, o.force});
}

}  // namespace poecal::app
