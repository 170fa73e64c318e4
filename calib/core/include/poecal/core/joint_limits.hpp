// Joint values far outside the model's limits: usually a wrong unit (degrees
// for radians, mm for m) or a column from another robot. Warned about, not
// refused: the kinematics are valid at any joint value.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"

#include <cstddef>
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

}  // namespace poecal
