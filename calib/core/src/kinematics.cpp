#include "poecal/core/kinematics.hpp"

#include "poecal/core/compliance.hpp"
#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

namespace poecal {

SE3 joint_exp(const Joint& joint, double q) {
  if (joint.type == JointType::prismatic) return {Mat3::Identity(), joint.twist.tail<3>() * q};
  // Rotation about the unit axis w through p: (R, (I - R) p).
  const Vec3 w = joint.twist.head<3>();
  const Vec3 p = joint_axis_point(joint);
  const Mat3 R = Eigen::AngleAxisd(q, w).toRotationMatrix();
  return {R, p - R * p};
}

namespace {

template <typename Joints>
SE3 chain_pose(const Model& model, const Joints& q) {
  SE3 g;
  for (int i = 0; i < model.dof(); ++i) g = g * joint_exp(model.joints[static_cast<std::size_t>(i)], q[i]);
  return g * model.home;
}

template <typename Joints>
std::vector<SE3> chain_placements(const Model& model, const Joints& q) {
  std::vector<SE3> placements{SE3::identity()};
  for (int i = 0; i < model.dof(); ++i)
    placements.push_back(placements.back() * joint_exp(model.joints[static_cast<std::size_t>(i)], q[i]));
  return placements;
}

}  // namespace

SE3 forward_kinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  return model.compliance ? chain_pose(model, deflected_joints(model, q)) : chain_pose(model, q);
}

std::vector<SE3> link_placements(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != model.dof())
    throw InputError(fmt::format("robot '{}' has {} joints, but {} joint values were given", model.name, model.dof(),
                                 q.size()));
  return model.compliance ? chain_placements(model, deflected_joints(model, q)) : chain_placements(model, q);
}

}  // namespace poecal
