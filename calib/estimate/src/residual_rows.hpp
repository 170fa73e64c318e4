// Internal: the rows each pose adds to the stacked identification problem, in
// the residual forms of docs/method.md, folded into StackedQr accumulators.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/least_squares.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace poecal::detail {

enum class Rows {
  none,        // errors only
  twist,       // [dw; dv] = vee(log(f_meas f^-1)), TIM
  split,       // [p_meas - p; dw], ML on poses (position group first)
  rotation,    // dw, MIM step 1
  position,    // p_meas - p, MIM step 2 and point data
  smr_points,  // P_k,meas - f c_k, ML on smr3 and points data
};

/// Per pose, one number for each unit group of its rows: [0] the
/// position-unit rows (all rows of twist, smr3 and point residuals), [1] the
/// rotation rows (of split and rotation residuals).
using PerBlock = std::vector<std::array<double, 2>>;

/// The rows ML uses for a kind of data.
Rows ml_rows(MeasurementKind kind);
int rows_per_pose(Rows rows);

/// A StackedQr over some of eta's columns.
class Accumulator {
 public:
  explicit Accumulator(std::vector<int> columns);

  /// Adds `scale` times the row [row, y] (the square root of a row weight).
  template <typename FullRow>
  void add(const FullRow& row, double y, double scale = 1.0) {
    for (std::size_t j = 0; j < columns_.size(); ++j) row_[static_cast<Eigen::Index>(j)] = scale * row(columns_[j]);
    qr_.add_row(row_.transpose(), scale * y);
  }
  void reset() { qr_.reset(); }
  void finish() { qr_.finish(); }
  const StackedQr& qr() const { return qr_; }
  const std::vector<int>& columns() const { return columns_; }

 private:
  std::vector<int> columns_;
  StackedQr qr_;
  Eigen::VectorXd row_;
};

/// Sums of squared pose errors over one pass, for the iteration record.
struct ErrorSums {
  double position = 0, orientation = 0;
  std::size_t poses = 0;
};

/// Walks a measurement set at a given eta, adding each pose's rows. Holds the
/// per-pose Jacobian buffers, so a pass does not allocate.
class RowPass {
 public:
  RowPass(const MinimalModel& model, const MeasurementSet& data);

  /// `first` takes the position-unit rows (or all rows for twist, rotation),
  /// `second` the rotation rows of a split residual. With `weights`, the rows
  /// of each pose's group g are weighted by weights[k][g] (robust); `squares`,
  /// sized to the data, receives each block's unweighted |y|^2.
  ErrorSums run(const Eigen::VectorXd& eta, Rows rows, Accumulator* first, Accumulator* second,
                const PerBlock* weights = nullptr, PerBlock* squares = nullptr);

  /// The columns the data can move: all of eta but phi for point data.
  const std::vector<int>& active() const { return active_; }
  const std::vector<int>& orientation() const { return orientation_; }
  const std::vector<int>& position() const { return position_; }

 private:
  /// Returns |y|^2 of the three rows.
  double add_point_rows(Accumulator& acc, const Vec3& model_point, const Vec3& measured, double scale);

  const MinimalModel& model_;
  const MeasurementSet& data_;
  PoseJacobian J_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp_;
  std::vector<Vec3> layout_;  // the body's points in {T}: smr3 and points data
  std::vector<int> active_, orientation_, position_;
};

}  // namespace poecal::detail
