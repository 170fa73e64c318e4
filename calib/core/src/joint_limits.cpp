#include "poecal/core/joint_limits.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal {

std::vector<JointLimitViolation> joint_limit_violations(const MeasurementSet& set, const Model& model) {
  std::vector<JointLimitViolation> found;
  const int dof = std::min(set.dof(), model.dof());
  for (std::size_t k = 0; k < set.size(); ++k) {
    for (int j = 0; j < dof; ++j) {
      const JointLimits& limits = model.joints[static_cast<std::size_t>(j)].limits;
      if (!(limits.upper > limits.lower)) continue;
      const double margin = kJointLimitMargin * (limits.upper - limits.lower);
      const double q = set.joints(j, static_cast<Eigen::Index>(k));
      if (q < limits.lower - margin || q > limits.upper + margin) found.push_back({set.lines[k], j, q, limits});
    }
  }
  return found;
}

std::vector<std::string> joint_limit_warnings(const MeasurementSet& set, const Model& model, std::size_t shown) {
  const std::vector<JointLimitViolation> found = joint_limit_violations(set, model);
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < std::min(found.size(), shown); ++i) {
    const JointLimitViolation& v = found[i];
    warnings.push_back(fmt::format("{}:{}: column 'q{}': {} is far outside the limits [{}, {}] of joint {} of '{}'",
                                   set.source, v.line, v.joint + 1, v.value, v.limits.lower, v.limits.upper,
                                   v.joint + 1, model.name));
  }
  if (found.size() > shown)
    warnings.push_back(fmt::format("{}: {} more joint values far outside the limits", set.source,
                                   found.size() - shown));
  return warnings;
}

}  // namespace poecal
