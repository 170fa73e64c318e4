// The statistical floor (METHOD.md): the Cramer-Rao bound on the parameters,
// carried to the verification configurations.
#pragma once

#include "poecal/calib/identification.hpp"
#include "poecal/calib/measurement.hpp"
#include "poecal/calib/minimal_model.hpp"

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

}  // namespace poecal
