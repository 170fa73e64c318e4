#include "poecal/core/magnify.hpp"

#include "poecal/core/kinematics.hpp"
#include "poecal/core/minimal_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poecal {

namespace {

/// The model's geometry k times as far from the nominal's, in the
/// parameters a user reads off a joint: direction and a point on the axis.
Joint magnified_joint(const Joint& nominal, const Joint& joint, double k) {
  if (nominal.type == JointType::prismatic) {
    const Vec3 v = nominal.twist.tail<3>() + k * (joint.twist.tail<3>() - nominal.twist.tail<3>());
    return prismatic_joint(v, joint.limits);
  }
  const Vec3 w_nom = nominal.twist.head<3>(), w = joint.twist.head<3>();
  const Vec3 p_nom = joint_axis_point(nominal);
  // the point of the model's axis nearest to the nominal's axis point
  const Vec3 p_on = joint_axis_point(joint);
  const Vec3 p = p_on + (p_nom - p_on).dot(w) * w;
  return revolute_joint(w_nom + k * (w - w_nom), p_nom + k * (p - p_nom), joint.limits);
}

}  // namespace

Model magnified_minimal_model(const Model& nominal, const Eigen::Ref<const Eigen::VectorXd>& eta, double k) {
  const MinimalModel minimal(nominal);
  Model m = minimal.actual_model(k * eta, nominal.name);
  m.visuals = nominal.visuals;
  return m;
}

Model magnified_model(const Model& nominal, const Model& model, double k) {
  if (model.dof() != nominal.dof())
    throw std::invalid_argument("magnified_model: the model and the nominal have different joint counts");
  Model m = model;
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    if (model.joints[i].type != nominal.joints[i].type)
      throw std::invalid_argument("magnified_model: the model's joint types differ from the nominal's");
    m.joints[i] = magnified_joint(nominal.joints[i], model.joints[i], k);
  }
  m.home = magnified_pose(nominal.home, model.home, k);
  m.dh.reset();  // the table describes the unmagnified geometry
  if (m.visuals.empty()) m.visuals = nominal.visuals;
  return m;
}

SE3 magnified_pose(const SE3& nominal, const SE3& pose, double k) {
  return exp_se3(k * log_se3(pose * nominal.inverse())) * nominal;
}

double suggested_magnification(const Model& nominal, std::span<const Model* const> models,
                               const Eigen::Ref<const Eigen::VectorXd>& q) {
  constexpr double kVisibleFraction = 0.04;
  const SE3 f_nom = forward_kinematics(nominal, q);
  // the robot's size: how far its tool and its axes are from the base
  double reach = std::max(f_nom.p.norm(), nominal.home.p.norm());
  for (const Joint& j : nominal.joints) reach = std::max(reach, joint_axis_point(j).norm());
  double deviation = 0;
  for (const Model* m : models)
    if (m) deviation = std::max(deviation, (forward_kinematics(*m, q).p - f_nom.p).norm());
  if (deviation <= 0 || reach <= 0) return 1;
  const double k = kVisibleFraction * reach / deviation;
  if (k <= 1) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(k)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= k) return step * decade;
  return decade;
}

}  // namespace poecal
