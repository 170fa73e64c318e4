#include "poecal/estimate/calibration.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/rigid_body.hpp"

#include <cmath>

namespace poecal {

namespace {

bool finite(const ErrorSummary& s) { return std::isfinite(s.mean) && std::isfinite(s.max) && std::isfinite(s.rms); }

bool finite(const SetStatistics& s) { return finite(s.position) && (!s.orientation || finite(*s.orientation)); }

/// A result never holds NaN or infinity (JSON cannot, and a report of them is
/// no report): errors that overflow are the data's, reported as a failure.
void check_finite(const SetReport& r) {
  if (finite(r.before_stats) && finite(r.after_stats)) return;
  throw NotIdentifiableError(fmt::format("{}: the pose errors are not finite; check the data's units and magnitudes",
                                         r.file));
}

FloorReport result_floor(const MinimalModel& model, const IdentificationResult& id, const MeasurementSet& calibration,
                         const MeasurementSet* verification) {
  const NoiseSigma sigma{id.sigma_position, id.sigma_orientation.value_or(0.0)};
  const MeasurementSet& at = verification ? *verification : calibration;
  return {statistical_floor(model, id.eta, calibration, sigma, at.joints), measurement_noise(at, sigma),
          verification ? "verification" : "calibration", at.size()};
}

}  // namespace

SetReport evaluate_set(const Model& nominal, const Model& calibrated, const MeasurementSet& data) {
  SetReport r;
  r.file = data.source;
  r.kind = data.kind;
  r.poses = data.size();
  r.before = pose_errors(nominal, data);
  r.after = pose_errors(calibrated, data);
  r.before_stats = summarize(r.before);
  r.after_stats = summarize(r.after);
  r.rigidity = rigidity_residuals(data, body_layout(data));
  for (std::size_t k : bad_rigidity_poses(r.rigidity)) r.bad_poses.push_back({k, data.lines[k], r.rigidity[k]});
  r.outliers = find_outliers(r.after, data.lines);
  return r;
}

CalibrationResult calibrate(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                            const IdentificationOptions& options) {
  check_joint_count(calibration, nominal);
  if (verification) check_joint_count(*verification, nominal);
  // Calibration starts from the nominal geometry standing rigid: eta = 0.
  Model rigid = nominal;
  rigid.compliance.reset();
  const MinimalModel model(rigid, options.compliance);
  CalibrationResult r;
  r.nominal = rigid;
  r.identification = identify(model, calibration, options);
  r.calibrated = model.actual_model(r.identification.eta, nominal.name + "-calibrated");
  for (int k = 0; k < model.parameter_count(); ++k) r.parameter_names.push_back(model.parameter_label(k));
  r.calibration = evaluate_set(nominal, r.calibrated, calibration);
  if (verification) r.verification = evaluate_set(nominal, r.calibrated, *verification);
  r.floor = result_floor(model, r.identification, calibration, verification);
  check_finite(r.calibration);
  if (r.verification) check_finite(*r.verification);
  return r;
}

}  // namespace poecal
