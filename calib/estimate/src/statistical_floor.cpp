#include "poecal/estimate/statistical_floor.hpp"

#include "residual_rows.hpp"

#include "poecal/core/lie.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

namespace poecal {

StatisticalFloor statistical_floor(const MinimalModel& model, const Eigen::VectorXd& eta,
                                   const MeasurementSet& calibration, const NoiseSigma& sigma,
                                   const Eigen::MatrixXd& verification_joints) {
  using detail::Accumulator;
  detail::RowPass pass(model, calibration);
  const detail::Rows rows = detail::ml_rows(calibration.kind);
  const bool split = rows == detail::Rows::split;
  std::vector<Accumulator> acc(split ? 2 : 1, Accumulator(pass.active()));
  pass.run(eta, rows, &acc[0], split ? &acc[1] : nullptr);

  // Sigma^-1/2 J, reduced to its triangular factors; C = V S^-2 V^T.
  const int n = acc[0].qr().cols();
  Eigen::MatrixXd A(static_cast<Eigen::Index>(acc.size()) * n, n);
  A.topRows(n) = acc[0].qr().R() / sigma.position;
  if (split) A.bottomRows(n) = acc[1].qr().R() / sigma.orientation;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  const int rank = static_cast<int>((s.array() > 1e-10 * s[0]).count());
  const Eigen::MatrixXd M = svd.matrixV().leftCols(rank) * s.head(rank).cwiseInverse().asDiagonal();

  // trace(J_ver C J_ver^T) = |J_ver M|_F^2, rows of the tool pose at each configuration.
  PoseJacobian J(6, model.parameter_count());
  Eigen::MatrixXd Ja(6, n);
  double position = 0, orientation = 0;
  for (Eigen::Index k = 0; k < verification_joints.cols(); ++k) {
    const SE3 f = model.identification_jacobian(verification_joints.col(k), eta, J);
    for (int j = 0; j < n; ++j) Ja.col(j) = J.col(pass.active()[static_cast<std::size_t>(j)]);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> Jp = Ja.bottomRows(3) - hat(f.p) * Ja.topRows(3);
    position += (Jp * M).squaredNorm();
    orientation += (Ja.topRows(3) * M).squaredNorm();
  }
  const auto m = static_cast<double>(std::max<Eigen::Index>(verification_joints.cols(), 1));
  StatisticalFloor floor;
  floor.position_rms = std::sqrt(position / m);
  if (calibration.has_orientation()) floor.orientation_rms = std::sqrt(orientation / m);
  return floor;
}

namespace {

/// E|dtheta|^2 / sigma_p^2 of the frame of three points: the squared
/// derivatives of its rotation vector by each coordinate (central differences).
double frame_rotation_gain(const SmrPoints& t, std::string_view source, std::size_t line) {
  const Mat3 R0 = smr_frame(t, source, line).R;
  const double h = 1e-6 * std::max((t[2] - t[0]).norm(), 1e-3);
  double gain = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      SmrPoints plus = t, minus = t;
      plus[i][c] += h;
      minus[i][c] -= h;
      const Vec3 d = (log_so3(R0.transpose() * smr_frame(plus, source, line).R) -
                      log_so3(R0.transpose() * smr_frame(minus, source, line).R)) /
                     (2 * h);
      gain += d.squaredNorm();
    }
  return gain;
}

}  // namespace

StatisticalFloor measurement_noise(const MeasurementSet& set, const NoiseSigma& sigma) {
  StatisticalFloor noise;
  noise.position_rms = std::sqrt(3.0) * sigma.position;
  if (set.kind == MeasurementKind::pose && sigma.orientation > 0)
    noise.orientation_rms = std::sqrt(3.0) * sigma.orientation;
  if ((set.kind == MeasurementKind::smr3 || set.kind == MeasurementKind::points) && set.size() > 0) {
    const std::span<const Vec3> p = set.body_points(0);
    const std::size_t line = set.lines.empty() ? 0 : set.lines[0];
    noise.orientation_rms = sigma.position * std::sqrt(frame_rotation_gain({p[0], p[1], p[2]}, set.source, line));
  }
  return noise;
}

}  // namespace poecal
