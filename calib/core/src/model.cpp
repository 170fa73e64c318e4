#include "poecal/core/model.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace poecal {

JointLimits default_limits(JointType type) {
  return type == JointType::revolute ? JointLimits{-M_PI, M_PI} : JointLimits{0.0, 0.5};
}

Joint revolute_joint(const Vec3& axis, const Vec3& point, JointLimits limits) {
  const Vec3 w = axis.normalized();
  Joint j{JointType::revolute, Vec6::Zero(), limits};
  j.twist << w, -w.cross(point);
  return j;
}

Joint prismatic_joint(const Vec3& direction, JointLimits limits) {
  Joint j{JointType::prismatic, Vec6::Zero(), limits};
  j.twist.tail<3>() = direction.normalized();
  return j;
}

Vec3 joint_axis_point(const Joint& joint) {
  if (joint.type == JointType::prismatic) return Vec3::Zero();
  // v = -w x p = p x w, so w x v = p - (p . w) w: the foot of the perpendicular.
  return Vec3(joint.twist.head<3>()).cross(Vec3(joint.twist.tail<3>()));
}

int Model::revolute_count() const {
  return static_cast<int>(std::count_if(joints.begin(), joints.end(),
                                        [](const Joint& j) { return j.type == JointType::revolute; }));
}

int Model::prismatic_count() const { return dof() - revolute_count(); }

namespace {

SE3 rot_z(double t) {
  SE3 g;
  g.R = Eigen::AngleAxisd(t, Vec3::UnitZ()).toRotationMatrix();
  return g;
}

SE3 rot_x(double t) {
  SE3 g;
  g.R = Eigen::AngleAxisd(t, Vec3::UnitX()).toRotationMatrix();
  return g;
}

SE3 translation(const Vec3& p) { return {Mat3::Identity(), p}; }

/// The two factors of one DH row that do and do not move with the joint:
/// standard T = Rz(theta) Tz(d) . Tx(a) Rx(alpha), modified T = Rx(alpha) Tx(a) . Rz(theta) Tz(d).
SE3 dh_joint_part(const DhJoint& j, double q) {
  const bool revolute = j.type == JointType::revolute;
  const double theta = revolute ? j.sign * q + j.offset : j.offset;
  const double d = revolute ? j.d : j.d + j.sign * q;
  return rot_z(theta) * translation(d * Vec3::UnitZ());
}

SE3 dh_link_part(const DhJoint& j) { return translation(j.a * Vec3::UnitX()) * rot_x(j.alpha); }

SE3 mdh_link_part(const DhJoint& j) { return rot_x(j.alpha) * translation(j.a * Vec3::UnitX()); }

}  // namespace

SE3 dh_forward_kinematics(const DhTable& table, const Eigen::Ref<const Eigen::VectorXd>& q) {
  SE3 g = table.base;
  for (std::size_t i = 0; i < table.joints.size(); ++i) {
    const DhJoint& j = table.joints[i];
    const double qi = q[static_cast<Eigen::Index>(i)];
    if (table.convention == DhConvention::standard) g = g * dh_joint_part(j, qi) * dh_link_part(j);
    else g = g * mdh_link_part(j) * dh_joint_part(j, qi);
  }
  return g * table.tool;
}

Model model_from_dh(std::string name, const DhTable& table) {
  Model model;
  model.name = std::move(name);
  model.dh = table;
  SE3 g = table.base;  // frame i-1 at q = 0
  for (const DhJoint& j : table.joints) {
    if (table.convention == DhConvention::modified) g = g * mdh_link_part(j);
    const Vec3 axis = j.sign * g.R.col(2);
    model.joints.push_back(j.type == JointType::revolute ? revolute_joint(axis, g.p, j.limits)
                                                         : prismatic_joint(axis, j.limits));
    g = g * dh_joint_part(j, 0.0);
    if (table.convention == DhConvention::standard) g = g * dh_link_part(j);
  }
  model.home = g * table.tool;
  return model;
}

std::string joint_label(const Model& model, int joint) {
  if (model.urdf && joint < static_cast<int>(model.urdf->joints.size()))
    return fmt::format("joint {} ({})", joint + 1, model.urdf->joints[static_cast<std::size_t>(joint)].joint);
  return fmt::format("joint {}", joint + 1);
}

}  // namespace poecal
