#include "urdf_frames.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal::detail {

namespace {

/// Below this cos(pitch) roll and yaw are nearly one rotation about z: their
/// sum (or difference) is read from R's y column, where the separate angles'
/// small entries carry too little precision (with 1e-16 noise in R, either way
/// reproduces R to 2e-11 at worst, here; docs/robot-software.md).
constexpr double kGimbalLock = 1e-5;

}  // namespace

Vec3 rpy(const Mat3& R) {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cp), roll = std::atan2(R(2, 1), R(2, 2));
  if (cp >= kGimbalLock) return {roll, pitch, std::atan2(R(1, 0), R(0, 0))};
  // R's y column is (-sin(yaw + roll), cos(yaw + roll), .) at pitch -pi/2, (sin(roll - yaw), cos(roll - yaw), .) at +pi/2
  const double yaw = pitch < 0 ? std::atan2(-R(0, 1), R(1, 1)) - roll : roll - std::atan2(R(0, 1), R(1, 1));
  return {roll, pitch, yaw};
}

Mat3 rotation_from_rpy(const Vec3& a) {
  return (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

// + 0.0: "-0" reads as 0 but looks like a sign error to a reader
std::string xyz_text(const Vec3& v) { return fmt::format("{} {} {}", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0); }

JointFrame calibrated_link_frame(const Joint& joint, const SE3& nominal) {
  SE3 g = nominal;
  const bool revolute = joint.type == JointType::revolute;
  const Vec3 w = revolute ? Vec3(joint.twist.head<3>()) : Vec3(joint.twist.tail<3>());
  if (revolute) {
    const Vec3 p = joint_axis_point(joint);
    g.p = p + (g.p - p).dot(w) * w;
  }
  return {g, g.R.transpose() * w};
}

}  // namespace poecal::detail
