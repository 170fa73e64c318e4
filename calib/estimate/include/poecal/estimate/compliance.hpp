// Compliance calibration (docs/compliance.md): which joints' compliance the
// data determine, and what a calibration says of each k.
#pragma once

#include "poecal/core/compliance.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/identification.hpp"

#include <optional>
#include <vector>

namespace poecal {

struct CalibrationResult;

/// A joint whose load varies over the data by less than this fraction of its
/// largest load is left out: its k would mostly shift the joint's zero, which
/// the geometry already holds.
inline constexpr double kLoadSpreadFraction = 0.05;
/// Nor is a load that varies by less than this (Nm or N) worth a k: the
/// softest joint (1e-2 rad/Nm) would deflect by 10 urad.
inline constexpr double kLoadSpreadFloor = 1e-3;

/// The jackknife leaves out one of this many blocks of consecutive poses.
inline constexpr int kJackknifeBlocks = 10;

struct ComplianceChoice {
  std::vector<int> joints;          // 0-based, to identify
  std::vector<int> left_out;        // whose load varies too little
  std::vector<double> load_spread;  // per joint: the load's standard deviation over the data (Nm or N)
};

/// The joints whose load varies enough over `data` (the nominal model standing
/// rigid: kLoadSpreadFraction, kLoadSpreadFloor), or those asked for. InputError when the robot has no masses.
ComplianceChoice choose_compliant_joints(const Model& nominal, const MeasurementSet& data, const Loading& loading,
                                         const std::vector<int>& asked = {});

/// What a calibration found of one joint's compliance.
struct JointCompliance {
  int joint = 0;                  // 0-based
  double k = 0;                   // rad/Nm (revolute) or m/N (prismatic)
  double standard_deviation = 0;  // formal, from the identification's covariance
  /// Delete-a-block jackknife over the calibration poses: it holds when the
  /// residuals are systematic, where the formal one is too small.
  double jackknife_deviation = 0;
  double load_min = 0, load_max = 0;              // tau over the calibration data
  double deflection_min = 0, deflection_max = 0;  // k tau
  /// Pearson's r of the load with the tool position error along this joint's
  /// motion, after a geometric calibration on the same data (before) and after
  /// this one (after).
  double correlation_before = 0, correlation_after = 0;

  /// |k| above twice the larger of its deviations.
  bool significant() const;
};

/// The payload's mass, when the calibration identified it (ComplianceSpec).
struct PayloadMassEstimate {
  double mass = 0;                                         // kg
  double standard_deviation = 0, jackknife_deviation = 0;  // as JointCompliance's
  /// |mass| above twice the larger of its deviations.
  bool significant() const;
};

struct ComplianceReport {
  Loading loading;  // in {S} of the calibrated model (registered, when registration applied)
  std::vector<JointCompliance> joints;
  std::optional<PayloadMassEstimate> payload_mass;
  std::vector<int> left_out;
  int jackknife_blocks = 0;
};

/// Of a calibration with options.compliance; the jackknife identifies again
/// without each block of kJackknifeBlocks.
ComplianceReport compliance_report(const CalibrationResult& result, const MeasurementSet& calibration,
                                   const IdentificationOptions& options, const std::vector<int>& left_out);

/// Per compliant joint, a line: "joint 2 k = 0.31 +- 0.02 (jackknife 0.05) mrad/Nm", and
/// warnings for a k that is negative (not physical) or not significant.
std::vector<std::string> compliance_warnings(const ComplianceReport& report, const Model& model);

}  // namespace poecal
