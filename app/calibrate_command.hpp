// The calibration step shared by `calibrate` and `demo`.
#pragma once

#include "commands.hpp"

#include "poecal/calib/calibration.hpp"

#include <string>

namespace poecal::app {

IdentificationOptions identification_options(const CalibrateOptions& options);

/// Calibrates, writes result.json and calibrated.json (and with `report`
/// report.pdf and figures/*.png) into `out`, all or nothing; prints the
/// before/after table; returns the exit code.
int calibrate_and_write(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                        const IdentificationOptions& options, const std::string& out, bool report = true);

}  // namespace poecal::app
