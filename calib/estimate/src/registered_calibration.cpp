#include "poecal/estimate/calibration.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/data_check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal {

namespace {

bool finite(const SetStatistics& s) {
  return std::isfinite(s.position.rms) && (!s.orientation || std::isfinite(s.orientation->rms));
}

/// The data check of a file the nominal model does not explain as read
/// (docs/measurement-files.md): stops on a misreading, else returns the ranking.
std::optional<DataCheck> check_file(const Model& nominal, const MeasurementSet& data, const SetStatistics& errors) {
  if (finite(errors) && !needs_registration(errors)) return std::nullopt;
  DataCheck check = check_data(nominal, data);
  stop_on_misreading(data, check);
  return check;
}

/// "registration did not converge" of "cal.csv: registration did not converge".
std::string without_file(const std::string& message) {
  const std::size_t colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

ReadingFit after_fit(const SetStatistics& after) {
  ReadingFit f;
  f.registered = true;
  f.errors = after;
  const double o = after.orientation ? kRegistrationLever * after.orientation->rms : 0.0;
  f.rms = std::hypot(after.position.rms, o);
  return f;
}

CalibrationResult calibrate_checked(const Model& nominal, const MeasurementSet& calibration,
                                    const MeasurementSet* verification, const IdentificationOptions& options,
                                    RegistrationMode mode, const SetStatistics& unregistered) {
  const bool apply =
      finite(unregistered) &&
      (mode == RegistrationMode::always || (mode == RegistrationMode::automatic && needs_registration(unregistered)));
  if (!apply) return calibrate(nominal, calibration, verification, options);
  RegistrationReport report;
  report.transforms = register_frames(nominal, calibration);
  report.requested = mode == RegistrationMode::always;
  report.calibration_unregistered = unregistered;
  if (verification) report.verification_unregistered = summarize(pose_errors(nominal, *verification));
  IdentificationOptions registered = options;
  if (registered.compliance)
    registered.compliance->loading = registered_loading(registered.compliance->loading, report.transforms);
  CalibrationResult result =
      calibrate(registered_model(nominal, report.transforms), calibration, verification, registered);
  result.registration = std::move(report);
  return result;
}

/// A reading that registration found suggestive (kSuspectRatio), calibrated:
/// the nominal model's errors can hide a sign or a swap that the calibrated
/// model's residuals show. Empty when there is none or it does not calibrate.
std::optional<ReadingFit> calibrated_suspect(const Model& nominal, const MeasurementSet& calibration,
                                             const IdentificationOptions& options, const DataCheck& check) {
  if (check.ratio() < kSuspectRatio) return std::nullopt;
  const Reading reading = *check.readings.front().reading;
  const MeasurementSet data = reread(nominal, calibration, reading);
  try {
    const SetStatistics unregistered = summarize(pose_errors(nominal, data));
    ReadingFit f = after_fit(calibrate_checked(nominal, data, nullptr, options, RegistrationMode::always, unregistered)
                                 .calibration.after_stats);
    f.reading = reading;
    return f;
  } catch (const NotIdentifiableError&) {
    return std::nullopt;
  }
}

}  // namespace

CalibrationResult calibrate_registered(const Model& nominal, const MeasurementSet& calibration,
                                       const MeasurementSet* verification, const IdentificationOptions& options,
                                       RegistrationMode mode) {
  check_joint_count(calibration, nominal);
  if (verification) check_joint_count(*verification, nominal);
  // Errors that overflow are the data's, not the frames': the identification
  // stops on them with the message that says so.
  const SetStatistics unregistered = summarize(pose_errors(nominal, calibration));
  const std::optional<DataCheck> check = check_file(nominal, calibration, unregistered);
  if (verification) check_file(nominal, *verification, summarize(pose_errors(nominal, *verification)));
  std::optional<CalibrationResult> result;
  try {
    result = calibrate_checked(nominal, calibration, verification, options, mode, unregistered);
  } catch (const NotIdentifiableError& e) {
    if (!check) throw;
    // The data as read do not calibrate: a suspect that does is the reason.
    if (const std::optional<ReadingFit> better = calibrated_suspect(nominal, calibration, options, *check))
      throw_misreading(calibration, fmt::format("the data as read do not calibrate ({})", without_file(e.what())),
                       *better);
    throw;
  }
  if (check)
    if (const std::optional<ReadingFit> better = calibrated_suspect(nominal, calibration, options, *check)) {
      const ReadingFit given = after_fit(result->calibration.after_stats);
      if (better->rms * kMisreadingRatio <= given.rms)
        throw_misreading(calibration, as_read(given, "after calibration"), *better);
    }
  return std::move(*result);
}

}  // namespace poecal
