// Where a robot's links are at a configuration: the motion of every link
// from q = 0, which carries the link's visuals, and the tool pose f(q).
#pragma once

#include "poecal/core/model.hpp"

#include <Eigen/Core>

#include <vector>

namespace poecal {

/// f(q) = prod exp(hat(xi_i) q_i) f(0): the tool pose of the nominal model's
/// product of exponentials (of an elastic model, at deflected_joints(q)).
SE3 forward_kinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// exp(hat(xi) q) for a joint twist: unit rotation axis (revolute) or w = 0 (prismatic).
SE3 joint_exp(const Joint& joint, double q);

/// P_0 = I and P_i = exp(hat(xi_1) q_1) ... exp(hat(xi_i) q_i), i = 1..n: the
/// motion of link i from q = 0 (the product of exponentials; an elastic
/// model's deflected), so that link i's visual is drawn at P_i origin.
/// InputError unless q has one value per joint.
std::vector<SE3> link_placements(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace poecal
