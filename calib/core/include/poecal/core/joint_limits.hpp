// Joint values far outside the model's limits: usually a wrong unit (degrees
// for radians, mm for m) or a column from another robot. Warned about, not
// refused: the kinematics are valid at any joint value.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace poecal {

/// A value further outside [lower, upper] than this share of the range is "far".
inline constexpr double kJointLimitMargin = 0.1;

struct JointLimitViolation {
  std::size_t line = 0;  // source line of the pose
  int joint = 0;         // 0-based
  double value = 0;
  JointLimits limits;
};

/// Every (pose, joint) of `set` far outside the limits of `model`; joints
/// without limits (lower == upper) are skipped.
std::vector<JointLimitViolation> joint_limit_violations(const MeasurementSet& set, const Model& model);

/// A warning per violation, "cal.csv:12: column 'q2': 7.1 is far outside the
/// limits [-3.14159, 3.14159] of joint 2 of 'ur5'", the first `shown` of them
/// and one line for the rest: a whole file in degrees would bury the output.
std::vector<std::string> joint_limit_warnings(const MeasurementSet& set, const Model& model, std::size_t shown = 10);

}  // namespace poecal
