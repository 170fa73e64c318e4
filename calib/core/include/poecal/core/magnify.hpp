// Kinematic errors are millimetres on a metre-sized robot: figures draw each
// model's deviation from the nominal k times larger.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"

#include <Eigen/Core>

#include <span>

namespace poecal {

/// For the minimal-parameter model: MinimalModel(nominal).actual_model(k eta),
/// exact in the parameters that calibration identifies.
Model magnified_minimal_model(const Model& nominal, const Eigen::Ref<const Eigen::VectorXd>& eta, double k);

/// For any model with the nominal's joints: each joint's geometry moved k
/// times as far from the nominal's, home(k) = exp(k log(home home_nom^-1))
/// home_nom. A revolute axis keeps zero pitch: its direction is
/// normalise(w_nom + k (w - w_nom)) and its point p_nom + k (p - p_nom), with p
/// the point of the model's axis closest to the nominal's axis point; prismatic
/// directions are interpolated the same way. k = 0 gives the nominal, k = 1 the
/// model itself; to first order this is the nominal plus k times the error.
Model magnified_model(const Model& nominal, const Model& model, double k);

/// exp(k log(X X_nom^-1)) X_nom: a measured frame's deviation, k times.
SE3 magnified_pose(const SE3& nominal, const SE3& pose, double k);

/// A factor 1, 2 or 5 x 10^n that makes the largest tool deviation of `models`
/// at q about 4% of the robot's reach, so the differences are visible
/// without distorting the robot. At least 1.
double suggested_magnification(const Model& nominal, std::span<const Model* const> models,
                               const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace poecal
