// Rank-revealing least squares on the stacked identification Jacobian, without
// ever forming J^T J: rows are folded into a triangular factor as they come
// (streaming Householder QR), and the small factor is solved by SVD.
#pragma once

#include <Eigen/Core>
#include <Eigen/Householder>
#include <Eigen/QR>

#include <cstddef>

namespace poecal {

/// R and z = Q^T y of the QR factorisation [A y] = Q [R z] of every row added
/// so far, with the sum of y^2. Memory is fixed by the column count, not by the
/// number of rows, and adding rows does not allocate.
class StackedQr {
 public:
  explicit StackedQr(int cols);

  void reset();
  /// Appends one row [a, y]; `a` has cols() entries.
  template <typename Row>
  void add_row(const Row& a, double y) {
    const auto r = static_cast<Eigen::Index>(cols_ + filled_);
    work_.row(r).head(cols_) = a;
    work_(r, cols_) = y;
    rss_ += y * y;
    ++rows_;
    if (++filled_ == block_) fold();
  }
  /// Folds the pending rows; R() and z() then describe every row added.
  void finish();

  int cols() const { return cols_; }
  std::size_t rows() const { return rows_; }
  double sum_of_squares() const { return rss_; }
  auto R() const { return work_.topLeftCorner(cols_, cols_); }
  auto z() const { return work_.col(cols_).head(cols_); }

 private:
  void fold();

  int cols_;
  int block_;
  int filled_ = 0;
  std::size_t rows_ = 0;
  double rss_ = 0;
  Eigen::MatrixXd work_;                      // rows 0..cols-1: [R z]; then up to block_ pending rows
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;  // sized once: folding does not allocate
};

/// min |A x - b| of smallest norm by SVD; singular values below
/// `rank_tolerance` times the largest count as zero (docs/method.md: rank deficiency
/// is solved in the identifiable subspace).
struct LeastSquaresSolution {
  Eigen::VectorXd x;
  Eigen::VectorXd singular_values;  // descending
  Eigen::MatrixXd V;                // right singular vectors, same order
  int rank = 0;
};

LeastSquaresSolution solve_minimum_norm(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                        const Eigen::Ref<const Eigen::VectorXd>& b, double rank_tolerance);

}  // namespace poecal
