#include "poecal/estimate/observability.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poecal {

Observability observability_from_singular_values(Eigen::VectorXd s, int poses, double rank_tolerance) {
  Observability o;
  o.singular_values = std::move(s);
  const Eigen::Index n = o.singular_values.size();
  if (n == 0) return o;
  const double smax = o.singular_values[0], smin = o.singular_values[n - 1];
  o.rank = static_cast<int>((o.singular_values.array() > rank_tolerance * smax).count());
  o.condition_number = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
  // Sums of logarithms: the product of 30 singular values under- or overflows.
  o.log_det = smin > 0 ? 2 * o.singular_values.array().log().sum() : -std::numeric_limits<double>::infinity();
  o.o1 = smin > 0 ? std::exp(o.log_det / (2.0 * static_cast<double>(n))) / std::sqrt(std::max(poses, 1)) : 0.0;
  o.o5 = smax > 0 ? smin * smin / smax : 0.0;
  return o;
}

Observability observability(const Eigen::Ref<const Eigen::MatrixXd>& A, int poses, double rank_tolerance) {
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (double& d : scale) d = d > 0 ? 1 / d : 1.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A * scale.asDiagonal());
  return observability_from_singular_values(svd.singularValues(), poses, rank_tolerance);
}

ParameterCovariance parameter_covariance(const Eigen::Ref<const Eigen::MatrixXd>& A, double rank_tolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index n = A.cols();
  const auto rank = s.size() ? (s.array() > rank_tolerance * s[0]).count() : 0;
  // C = V S^-2 V^T over the identifiable subspace: C = M M^T.
  const Eigen::MatrixXd M = svd.matrixV().leftCols(rank) * s.head(rank).cwiseInverse().asDiagonal();
  const Eigen::MatrixXd C = M * M.transpose();
  ParameterCovariance p;
  p.standard_deviations = C.diagonal().cwiseSqrt();
  p.correlation = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = p.standard_deviations[i] * p.standard_deviations[j];
      p.correlation(i, j) = d > 0 ? C(i, j) / d : 0.0;
    }
  return p;
}

std::vector<Correlation> strong_correlations(const Eigen::MatrixXd& correlation, double threshold) {
  std::vector<Correlation> found;
  for (int i = 0; i < correlation.rows(); ++i)
    for (int j = i + 1; j < correlation.cols(); ++j)
      if (std::abs(correlation(i, j)) > threshold) found.push_back({i, j, correlation(i, j)});
  std::stable_sort(found.begin(), found.end(),
                   [](const Correlation& a, const Correlation& b) { return std::abs(a.rho) > std::abs(b.rho); });
  return found;
}

}  // namespace poecal
