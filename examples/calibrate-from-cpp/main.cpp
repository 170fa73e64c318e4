// The demo's UR5 calibration, twice: through poecal::pipeline (what
// `poecal calibrate` does, writing result.json and the report) and through
// poecal::io and poecal::estimate directly (the numbers only).
#include "poecal/core/model.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/pipeline/calibrate.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

namespace {

const std::string kCalibration = POECAL_DATA_DIR "/demo/ur5_calibration.csv";
const std::string kVerification = POECAL_DATA_DIR "/demo/ur5_verification.csv";

double through_pipeline(const std::filesystem::path& out) {
  poecal::pipeline::CalibrateOptions options;
  options.robot.robot = "ur5";
  options.calibration = kCalibration;
  options.verification = kVerification;
  options.out = out.string();
  options.output.force = true;  // the example may run again into the same folder
  const poecal::pipeline::CalibrationRun run = poecal::pipeline::run_calibration(options);
  std::printf("pipeline: %s\n  wrote %s\n", run.result.brief_report().c_str(), run.folder.c_str());
  return run.result.verification->after_stats.position.rms;
}

double through_estimate() {
  const poecal::Model nominal = *poecal::builtin_robot("ur5");
  const poecal::MeasurementSet calibration = poecal::read_measurements(kCalibration);
  const poecal::MeasurementSet verification = poecal::read_measurements(kVerification);
  // As `poecal calibrate` does: the instrument's frame is registered when the nominal model is far from the data.
  const poecal::CalibrationResult result = poecal::calibrate_registered(nominal, calibration, &verification,
                                                                        poecal::IdentificationOptions{},
                                                                        poecal::RegistrationMode::automatic);
  std::printf("estimate: %s\n", result.brief_report().c_str());
  return result.verification->after_stats.position.rms;
}

}  // namespace

int main(int argc, char** argv) {
  // The poecal program finds its meshes beside itself (<prefix>/share/poecal); a program of one's own names them.
  ::setenv("POECAL_ASSETS_DIR", POECAL_DATA_DIR, 0);
  try {
    const double a = through_pipeline(argc > 1 ? argv[1] : "calibrate-from-cpp-out");
    const double b = through_estimate();
    std::printf("verification position RMS after calibration: %.4f mm (pipeline), %.4f mm (estimate)\n", a * 1e3,
                b * 1e3);
    return a == b ? 0 : 1;  // the same data and options give the same numbers
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate_from_cpp: %s\n", e.what());
    return 1;
  }
}
