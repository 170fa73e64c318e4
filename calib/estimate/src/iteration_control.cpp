#include "iteration_control.hpp"

#include <Eigen/QR>

#include <cmath>

namespace poecal::detail {

bool rms_settled(const IterationRecord& a, const IterationRecord& b, double tolerance) {
  const auto close = [&](double x, double y) { return std::abs(y - x) <= tolerance * x; };
  return close(a.position_rms, b.position_rms) &&
         (!b.orientation_rms || !a.orientation_rms || close(*a.orientation_rms, *b.orientation_rms));
}

Eigen::VectorXd damped_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double lambda,
                                double rank_tolerance) {
  const auto n = A.cols();
  if (lambda == 0) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A.rows(), n);
    cod.setThreshold(rank_tolerance);
    cod.compute(A);
    return cod.solve(b);
  }
  Eigen::MatrixXd Ad(A.rows() + n, n);
  Ad.topRows(A.rows()) = A;
  Ad.bottomRows(n).setZero();
  // A column the data does not move gets the largest column's scale, so it stays put.
  const Eigen::VectorXd norms = A.colwise().norm().transpose();
  const double largest = norms.size() ? norms.maxCoeff() : 0.0;
  for (Eigen::Index j = 0; j < n; ++j)
    Ad(A.rows() + j, j) = std::sqrt(lambda) * (norms[j] > rank_tolerance * largest ? norms[j] : largest);
  Eigen::VectorXd bd = Eigen::VectorXd::Zero(A.rows() + n);
  bd.head(A.rows()) = b;
  return Eigen::HouseholderQR<Eigen::MatrixXd>(Ad).solve(bd);
}

}  // namespace poecal::detail
