// Synthetic data as in the paper's simulations: an actual robot made from the
// nominal one with random kinematic errors, joint values within limits, and
// measurement noise.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/core/random.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// `none`, `uniform:A,B` (position +-A m, orientation +-B rad per axis),
/// `gauss:SP,SR` (standard deviations), `smr:S` (per SMR coordinate; pose data
/// is then built from three noisy SMR points, as a laser tracker would).
/// smr3 and point data take the position part of uniform and gauss noise.
struct NoiseModel {
  enum class Type { none, uniform, gauss, smr } type = Type::none;
  double position = 0;
  double orientation = 0;
};

/// Standard deviations of the kinematic errors of a simulated actual robot.
struct KinematicErrors {
  double length = 1e-3;  // m, per DH length (a, d) or axis position
  double angle = 1e-3;   // rad, per DH angle (alpha, offset) or axis direction
};

/// The actual robot: the nominal DH table perturbed when the model has one
/// (a, alpha, d, offset of every joint), else every joint axis moved and turned;
/// in both cases also base and tool errors of the same size.
Model perturbed_robot(const Model& nominal, std::uint64_t seed, const KinematicErrors& errors = {});

/// dof x n joint values drawn uniformly within the joint limits.
Eigen::MatrixXd random_joints(const Model& model, int poses, Random& rng);

/// The SMR points in {T} that simulated smr3 data uses: T1 at the tool origin,
/// T3 on its x axis, T2 in its x-y plane (an equilateral triangle of 0.1 m).
const std::array<Vec3, 3>& simulated_smr_layout();

/// The k points in {T} of simulated points data: the SMR layout, then points
/// 4..k on a circle of 40 mm about (50, 30, 0) mm, alternately 20 mm above and
/// below the x-y plane (a marker set that is not flat).
inline constexpr std::size_t kSimulatedBodyPoints = 4;
std::vector<Vec3> simulated_body_layout(std::size_t k);

/// Measurements of `actual` at `joints`, with noise drawn from `rng`; points
/// data has `points_per_pose` points of simulated_body_layout.
MeasurementSet simulate_measurements(const Model& actual, const Eigen::MatrixXd& joints, MeasurementKind kind,
                                     const NoiseModel& noise, Random& rng, std::string source,
                                     std::size_t points_per_pose = kSimulatedBodyPoints);

}  // namespace poecal
