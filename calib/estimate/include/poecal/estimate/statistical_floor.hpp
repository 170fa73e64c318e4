// The statistical floor (docs/method.md): the Cramer-Rao bound on the parameters,
// carried to the verification configurations.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/identification.hpp"

#include <Eigen/Core>

#include <optional>

namespace poecal {

/// Predicted RMS model error at the verification configurations, position (m)
/// and orientation (rad; absent for point data).
struct StatisticalFloor {
  double position_rms = 0;
  std::optional<double> orientation_rms;
};

/// C = (J^T Sigma^-1 J)^+ with J the ML rows of `calibration` at eta (split rows
/// for pose data, point rows for smr3 and point data), then
/// e_ver = sqrt(trace(J_ver C J_ver^T) / m_ver) for the position and the
/// rotation rows of the tool pose at `verification_joints` separately.
StatisticalFloor statistical_floor(const MinimalModel& model, const Eigen::VectorXd& eta,
                                   const MeasurementSet& calibration, const NoiseSigma& sigma,
                                   const Eigen::MatrixXd& verification_joints);

/// The RMS error that measurement noise alone adds to the measured tool poses
/// of `set`, for sigma_p per coordinate of a measured position or point and
/// sigma_r per axis of a measured rotation: sqrt(3) sigma_p for the position
/// (measured, or the first point of a frame built from points); for the
/// orientation sqrt(3) sigma_r with pose data, and with smr3 and points data
/// sigma_p carried through the frame of points 1-3 (smr_frame) at the set's
/// first pose. No orientation for point data, nor for pose data when sigma_r
/// is 0 (not known).
StatisticalFloor measurement_noise(const MeasurementSet& set, const NoiseSigma& sigma);

}  // namespace poecal
