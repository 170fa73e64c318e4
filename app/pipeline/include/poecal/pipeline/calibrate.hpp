// `poecal calibrate` as a function: read the robot and the measurement
// files, calibrate, and write result.json, calibrated.json, the renders and
// the report into one output folder, all or nothing.
#pragma once

#include "poecal/estimate/calibration.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/compliance_request.hpp"
#include "poecal/pipeline/cross_validation.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"
#include "poecal/record/result_record.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

/// What a calibration run writes beside result.json and calibrated.json.
struct OutputOptions {
  bool report = true;                           // report.pdf and figures/*.png
  bool render = true;                           // figures/robot_*.png, also shown in the report
  bool force = false;                           // write into a folder poecal did not write
  std::vector<record::Reference> references{};  // into result.json and the summary
  CrossValidationRequest cross_validation{};    // --cross-validate: into result.json and the summary
  std::optional<double> error_arrows{};         // --error-arrows: none, 0 (auto) or the factor
};

struct CalibrateOptions {
  RobotSource robot;
  std::string calibration;   // measurement CSV
  std::string verification;  // empty: none
  ReadOptions read;          // units and --strict-columns (the joint types come from the robot)
  IdentificationOptions identification;
  ComplianceRequest compliance;
  RegistrationMode registration = RegistrationMode::automatic;
  std::string actual;  // model file of the true robot (simulated data), drawn in the renders; empty: none
  OutputOptions output;
  std::string out = "poecal-out";
};

/// The data of one calibration, read or simulated.
struct CalibrationInput {
  const Model& nominal;
  const MeasurementSet& calibration;
  const MeasurementSet* verification = nullptr;
  const Model* actual = nullptr;  // the true robot, when known
  /// The units the files were read in, for result.json; null: not read from a file.
  const FileUnits* calibration_units = nullptr;
  const FileUnits* verification_units = nullptr;
  /// The compliant joints chosen and those left out, with identification.compliance.
  const ComplianceChoice* compliance = nullptr;
};

struct CalibrationRun {
  CalibrationResult result;     // result.full_report() is what `poecal calibrate` prints
  record::ResultRecord record;  // as written to result.json
  std::filesystem::path folder;
  bool report = false;  // report.pdf and figures/ were written
};

CalibrationRun run_calibration(const CalibrateOptions& options, const Log& log = {});

/// The calibration step of `calibrate` and `demo`: the renderer gets ready on
/// another thread while the identification runs; a render that fails costs
/// the figures (a warning), not the calibration.
CalibrationRun calibrate_and_write(const CalibrationInput& input, const IdentificationOptions& identification,
                                   RegistrationMode registration, const OutputOptions& output,
                                   const std::filesystem::path& out, const Log& log = {});

}  // namespace poecal::pipeline
