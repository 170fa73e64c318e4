#include "poecal/estimate/statistics.hpp"
#include "poecal/core/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace poecal {

PoseErrors pose_errors(const Model& model, const MeasurementSet& data) {
  PoseErrors e;
  e.position.reserve(data.size());
  e.position_vector.reserve(data.size());
  if (data.has_orientation()) e.orientation.reserve(data.size());
  for (std::size_t k = 0; k < data.size(); ++k) {
    const SE3 f = forward_kinematics(model, data.joints.col(static_cast<Eigen::Index>(k)));
    e.position_vector.push_back(data.poses[k].p - f.p);
    e.position.push_back(e.position_vector.back().norm());
    if (data.has_orientation()) e.orientation.push_back(rotation_angle_between(f.R, data.poses[k].R));
  }
  return e;
}

ErrorSummary summarize(const std::vector<double>& errors) {
  ErrorSummary s;
  if (errors.empty()) return s;
  double sum = 0, sum2 = 0;
  for (double x : errors) {
    sum += x;
    sum2 += x * x;
    s.max = std::max(s.max, x);
  }
  const auto n = static_cast<double>(errors.size());
  s.mean = sum / n;
  s.rms = std::sqrt(sum2 / n);
  return s;
}

SetStatistics summarize(const PoseErrors& errors) {
  SetStatistics s;
  s.position = summarize(errors.position);
  if (!errors.orientation.empty()) s.orientation = summarize(errors.orientation);
  return s;
}

}  // namespace poecal
