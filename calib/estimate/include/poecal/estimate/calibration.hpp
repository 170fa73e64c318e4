// One calibration run: identification on the calibration set, and the errors
// before and after on the calibration and verification sets.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/compliance.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/outliers.hpp"
#include "poecal/estimate/registration.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "poecal/estimate/statistics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// A pose whose points are far from the body's shape (bad_rigidity_poses).
struct BadPose {
  std::size_t index = 0, line = 0;  // in the set; in its file
  double rigidity = 0;              // m
};

/// Errors of one measurement set with the nominal (before) and the calibrated
/// (after) model.
struct SetReport {
  std::string file;
  MeasurementKind kind = MeasurementKind::pose;
  std::size_t poses = 0;
  PoseErrors before, after;
  SetStatistics before_stats, after_stats;
  /// smr3 and points data: each pose's rigidity residual (rigid_body.hpp, m)
  /// and the bad poses among them; empty for pose and point data.
  std::vector<double> rigidity;
  std::vector<BadPose> bad_poses;
  std::vector<Outlier> outliers;  // of the errors after calibration (find_outliers)
};

/// Registration of the measurement and tool frames, when it was applied: the
/// sets' `before` errors are then those of the registered nominal model (what
/// calibration starts from and is compared with), these of the model as given.
struct RegistrationReport {
  Registration transforms;
  bool requested = false;  // --register; else automatic (needs_registration)
  SetStatistics calibration_unregistered;
  std::optional<SetStatistics> verification_unregistered;
};

/// excess() above this gets a warning: the model or the data miss something.
inline constexpr double kExcessRatio = 3;

enum class RegistrationMode { automatic, always, never };

/// The statistical floor of the result, with the sigmas the identification
/// used (or estimated), at the verification configurations or, without a
/// verification set, at the calibration ones.
struct FloorReport {
  StatisticalFloor floor;
  /// What the measurement noise adds to measured errors there (with the
  /// floor's sigmas): measured data at the floor show sqrt(floor^2 + noise^2).
  StatisticalFloor noise;
  std::string configurations;  // "verification" or "calibration"
  std::size_t poses = 0;
};

struct CalibrationResult {
  Model nominal;  // registered, when `registration` is set
  Model calibrated;
  std::vector<std::string> parameter_names;  // "joint 1 a", ..., "tool t_z"
  IdentificationResult identification;
  SetReport calibration;
  std::optional<SetReport> verification;
  std::optional<RegistrationReport> registration;
  std::optional<FloorReport> floor;
  std::optional<ComplianceReport> compliance;  // with options.compliance: compliance_report, which the pipeline calls

  /// "ur5: 30 parameters, method ml, converged after 4 iterations (step below
  /// tolerance)", as Ceres' Solver::Summary::BriefReport.
  std::string brief_report() const;
  /// The registration when one was applied, brief_report() and the
  /// before/after table of both sets in mm and mrad (one line each, ending in
  /// a newline).
  std::string full_report() const;
  /// Verification residuals (or, with the sigmas given, calibration ones)
  /// after calibration over what the statistical floor and the noise explain,
  /// position and orientation; empty when the sigmas were estimated from the
  /// residuals judged, or there is no floor.
  std::optional<double> excess() const;

  /// Not converged; each parameter combination the data does not determine;
  /// each bad pose of smr3 and points data and each outlier, with its file
  /// and line; residuals far above the noise (excess() above kExcessRatio);
  /// compliances left out, negative or not significant.
  std::vector<std::string> warnings() const;
};

/// Identifies eta from `calibration` and evaluates both sets. The verification
/// set may be of any kind.
CalibrationResult calibrate(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                            const IdentificationOptions& options);

/// `calibrate` from the nominal model registered to the calibration set
/// (register_frames) when `mode` asks for it or, automatically, when the
/// nominal model is far from the data (needs_registration).
CalibrationResult calibrate_registered(const Model& nominal, const MeasurementSet& calibration,
                                       const MeasurementSet* verification, const IdentificationOptions& options,
                                       RegistrationMode mode);

SetReport evaluate_set(const Model& nominal, const Model& calibrated, const MeasurementSet& data);

}  // namespace poecal
