#include "calibrate_command.hpp"
#include "commands.hpp"
#include "demo_data.hpp"
#include "output_folder.hpp"

#include "poecal/calib/measurement.hpp"
#include "poecal/calib/model.hpp"
#include "poecal/calib/model_file.hpp"

#include <fmt/format.h>

#include <sstream>
#include <string>

namespace poecal::app {

void add_demo_command(CLI::App& app, DemoOptions& o) {
  CLI::App* c = app.add_subcommand("demo", "Calibrate the bundled UR5 data set (assets/demo) and write the results");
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

}  // namespace

int run_demo(const DemoOptions& o) {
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
