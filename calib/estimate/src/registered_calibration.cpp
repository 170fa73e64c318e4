#include "poecal/estimate/calibration.hpp"

#include <cmath>

namespace poecal {

CalibrationResult calibrate_registered(const Model& nominal, const MeasurementSet& calibration,
                                       const MeasurementSet* verification, const IdentificationOptions& options,
                                       RegistrationMode mode) {
  check_joint_count(calibration, nominal);
  if (verification) check_joint_count(*verification, nominal);
  const SetStatistics unregistered = summarize(pose_errors(nominal, calibration));
  // Errors that overflow are the data's, not the frames': the identification
  // stops on them with the message that says so.
  const bool finite = std::isfinite(unregistered.position.rms) &&
                      (!unregistered.orientation || std::isfinite(unregistered.orientation->rms));
  const bool apply = finite && (mode == RegistrationMode::always ||
                                (mode == RegistrationMode::automatic && needs_registration(unregistered)));
  if (!apply) return calibrate(nominal, calibration, verification, options);
  RegistrationReport report;
  report.transforms = register_frames(nominal, calibration);
  report.requested = mode == RegistrationMode::always;
  report.calibration_unregistered = unregistered;
  if (verification) report.verification_unregistered = summarize(pose_errors(nominal, *verification));
  CalibrationResult result =
      calibrate(registered_model(nominal, report.transforms), calibration, verification, options);
  result.registration = std::move(report);
  return result;
}

}  // namespace poecal
