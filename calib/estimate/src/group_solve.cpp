#include "group_solve.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace poecal::detail {

namespace {

/// The minimum-norm solution of A x = b and, if asked, tr(H_g) for every
/// n-row group of A: the group's block of the hat matrix A A^+ (the full
/// problem's hat matrix has the same traces).
struct StackedSolve {
  Eigen::VectorXd x;
  std::vector<double> traces;
};

StackedSolve solve_stacked(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int groups, double rank_tolerance,
                           bool with_traces) {
  const auto n = A.cols();
  StackedSolve s;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.rows(), n);
  qr.setThreshold(rank_tolerance);
  qr.compute(A);
  if (qr.rank() == n) {
    s.x = qr.solve(b);
    if (!with_traces) return s;
    // A P = Q R, so H = (A P R^-1)(A P R^-1)^T and tr(H_g) = |A_g P R^-1|_F^2.
    const auto R = qr.matrixR().topLeftCorner(n, n).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd X = R.transpose().solve((A * qr.colsPermutation()).transpose());
    for (int g = 0; g < groups; ++g) s.traces.push_back(X.middleCols(g * n, n).squaredNorm());
    return s;
  }
  // Rank deficient: the undetermined combinations stay where they are.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A.rows(), n);
  cod.setThreshold(rank_tolerance);
  cod.compute(A);
  s.x = cod.solve(b);
  if (!with_traces) return s;
  const Eigen::MatrixXd H = A * cod.pseudoInverse();
  for (int g = 0; g < groups; ++g) s.traces.push_back(H.diagonal().segment(g * n, n).sum());
  return s;
}

}  // namespace

GroupSolve solve_groups(const std::vector<const StackedQr*>& groups, const std::vector<double>& sigma,
                        double rank_tolerance, bool with_traces) {
  const int n = groups.front()->cols();
  const auto G = static_cast<int>(groups.size());
  Eigen::MatrixXd A(G * n, n);
  Eigen::VectorXd b(G * n);
  for (int g = 0; g < G; ++g) {
    A.middleRows(g * n, n) = groups[static_cast<std::size_t>(g)]->R() / sigma[static_cast<std::size_t>(g)];
    b.segment(g * n, n) = groups[static_cast<std::size_t>(g)]->z() / sigma[static_cast<std::size_t>(g)];
  }
  StackedSolve solved = solve_stacked(A, b, G, rank_tolerance, with_traces);
  GroupSolve s;
  s.x = std::move(solved.x);
  if (!with_traces) return s;
  for (int g = 0; g < G; ++g) {
    const StackedQr& q = *groups[static_cast<std::size_t>(g)];
    s.post_rss.push_back((q.z() - q.R() * s.x).squaredNorm() + std::max(0.0, q.sum_of_squares() - q.z().squaredNorm()));
    s.redundancy.push_back(static_cast<double>(q.rows()) - solved.traces[static_cast<std::size_t>(g)]);
  }
  return s;
}

GroupSolve solve_variance_components(const std::vector<const StackedQr*>& groups, std::vector<double>& sigma,
                                     double rank_tolerance) {
  constexpr int kMaxRounds = 20;
  constexpr double kSettled = 1e-6;
  GroupSolve s;
  for (int round = 0; round < kMaxRounds; ++round) {
    s = solve_groups(groups, sigma, rank_tolerance);
    double change = 0;
    for (std::size_t g = 0; g < sigma.size(); ++g) {
      if (s.redundancy[g] < 0.5) continue;  // nothing left to estimate this group from
      const double next = std::max(kSigmaFloor, std::sqrt(s.post_rss[g] / s.redundancy[g]));
      change = std::max(change, std::abs(next - sigma[g]) / sigma[g]);
      sigma[g] = next;
    }
    if (change < kSettled) break;
  }
  return s;
}

}  // namespace poecal::detail
