#include "poecal/estimate/least_squares.hpp"

#include <Eigen/SVD>

#include <algorithm>

namespace poecal {

namespace {
/// Pending rows per fold: a multiple of the column count keeps the QR's work
/// per row within a few times the 2 N^2 flops of one Householder sweep.
int block_rows(int cols) { return std::max(64, 8 * cols); }
}  // namespace

StackedQr::StackedQr(int cols)
    : cols_(cols),
      block_(block_rows(cols)),
      work_(Eigen::MatrixXd::Zero(cols + block_rows(cols), cols + 1)),
      qr_(work_.rows(), work_.cols()) {}

void StackedQr::reset() {
  work_.topRows(cols_).setZero();  // fold() leaves the pending rows zero
  filled_ = 0;
  rows_ = 0;
  rss_ = 0;
}

void StackedQr::fold() {
  // Only the rows in use: a last, short block costs what it holds. (A block
  // of another height re-sizes the QR's storage: once per pass, not per row.)
  const auto used = static_cast<Eigen::Index>(cols_ + filled_);
  qr_.compute(work_.topRows(used));
  // The factor is the upper triangle of matrixQR(); below it are Householder vectors.
  work_.topRows(cols_) = qr_.matrixQR().topRows(cols_).triangularView<Eigen::Upper>();
  work_.middleRows(cols_, filled_).setZero();
  filled_ = 0;
}

void StackedQr::finish() {
  if (filled_ > 0) fold();
}

LeastSquaresSolution solve_minimum_norm(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                        const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV);
  LeastSquaresSolution s;
  s.singular_values = svd.singularValues();
  s.V = svd.matrixV();
  const double cut = rank_tolerance * (s.singular_values.size() > 0 ? s.singular_values[0] : 0.0);
  s.rank = static_cast<int>((s.singular_values.array() > cut).count());
  const Eigen::VectorXd c = svd.matrixU().leftCols(s.rank).transpose() * b;
  s.x = s.V.leftCols(s.rank) * (c.array() / s.singular_values.head(s.rank).array()).matrix();
  return s;
}

}  // namespace poecal
