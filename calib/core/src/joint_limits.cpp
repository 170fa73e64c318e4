#include "poecal/core/joint_limits.hpp"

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
      if (q < limits.lower - margin || q > limits.upper + margin)
        found.push_back({set.lines[k], j, q, limits});
    }
  }
  return found;
}

}  // namespace poecal
