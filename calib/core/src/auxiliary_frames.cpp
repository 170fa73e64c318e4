#include "poecal/core/auxiliary_frames.hpp"

#include <cmath>

namespace poecal {

Mat3 rotation_z_onto(const Vec3& w) {
  const Vec3 z = Vec3::UnitZ();
  const Vec3 r = z.cross(w);
  const double s = r.norm();
  const double c = z.dot(w);
  // Below this sine the axis of z x w is lost in rounding; w is then +z or -z.
  constexpr double kParallel = 1e-12;
  if (s < kParallel) return c > 0 ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  return Eigen::AngleAxisd(std::atan2(s, c), r / s).toRotationMatrix();
}

SE3 auxiliary_frame(const Joint& joint) {
  if (joint.type == JointType::prismatic) return {rotation_z_onto(joint.twist.tail<3>()), Vec3::Zero()};
  const Vec3 w = joint.twist.head<3>();
  const Vec3 o = joint_axis_point(joint);
  const double r = o.norm();
  if (r <= kAxisThroughOrigin) return {rotation_z_onto(w), Vec3::Zero()};
  SE3 g;
  const Vec3 y = o / r;
  g.R.col(0) = y.cross(w);
  g.R.col(1) = y;
  g.R.col(2) = w;
  g.p = o;
  return g;
}

}  // namespace poecal
