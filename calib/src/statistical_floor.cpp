#include "poecal/calib/statistical_floor.hpp"

#include "residual_rows.hpp"

#include <Eigen/SVD>

#include <cmath>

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

}  // namespace poecal
