// The calibration step shared by `calibrate` and `demo`.
#pragma once

#include "commands.hpp"

#include "poecal/estimate/calibration.hpp"
#include "poecal/record/result_record.hpp"

#include <string>
#include <vector>

namespace poecal::app {

IdentificationOptions identification_options(const CalibrateOptions& options);

/// What a calibration run writes beside result.json and calibrated.json.
struct OutputOptions {
  bool report = true;             // report.pdf and figures/*.png
  bool render = true;             // figures/robot_*.png, also shown in the report
  const Model* actual = nullptr;  // the true robot, when known (simulated data)
  bool force = false;             // write into a folder poecal did not write
  std::vector<record::Reference> references{};  // --reference, into result.json and the summary
};

/// Calibrates, writes result.json, calibrated.json, the renders and the
/// report into `out`, all or nothing; prints the before/after table; returns
/// the exit code.
int calibrate_and_write(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                        const IdentificationOptions& options, const std::string& out, const OutputOptions& output,
                        RegistrationMode registration = RegistrationMode::automatic);

}  // namespace poecal::app
