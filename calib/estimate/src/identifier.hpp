// Internal: the iteration of the POE methods (TIM, MIM, ML, robust) over one
// measurement set, and what a result reports of the solution
// (identifiability, sigmas); the baselines share its checks and description.
#pragma once

#include "poecal/core/error.hpp"
#include "poecal/estimate/identification.hpp"

#include "group_solve.hpp"
#include "residual_rows.hpp"

#include <Eigen/Core>

#include <fmt/format.h>

#include <array>
#include <vector>

namespace poecal::detail {

class Identifier {
 public:
  Identifier(const MinimalModel& model, const MeasurementSet& data, const IdentificationOptions& options)
      : model_(model),
        data_(data),
        options_(options),
        eta_(Eigen::VectorXd::Zero(model.parameter_count())),
        rows_(model, data),
        active_(rows_.active()) {}

  IdentificationResult run();
  void check() const {
    check_joint_count(data_, model_.nominal());
    check_equation_count();
    // Huber's threshold and the robust scale are set for blocks of 1, 3 and 9 rows
    if (options_.method == Method::robust && data_.kind == MeasurementKind::points && data_.points_per_pose != 3)
      throw UsageError(fmt::format("method robust cannot handle points data with {} points per pose, only 3 (as "
                                   "smr3); ml handles any number",
                                   data_.points_per_pose));
  }
  /// Fills in what a baseline's result shares with the others at its eta.
  IdentificationResult describe(IdentificationResult r);

 private:
  /// The row groups of one pass: MIM fills its rotation and position halves in
  /// one split pass, each over its own columns.
  struct Pass {
    std::vector<Accumulator> acc;
    ErrorSums errors;
    detail::PerBlock squares;  // robust: each block's |y|^2
  };

  Rows rows_of(Method method) const;
  Rows pass_rows() const;
  Pass make_pass() const;
  void run_pass(const Eigen::VectorXd& eta, Pass& pass);
  void check_equation_count() const;
  void iterate(Method method, IdentificationResult& result);
  bool step(Method method);
  bool robust_step();
  void reweight(bool rescale);
  RobustWeights robust_weights() const;
  bool descend_in(const std::vector<std::size_t>& groups, const std::vector<double>& sigma, const GroupSolve& gn);
  IterationRecord record(const Pass& pass, int index) const;
  void check_finite(const IterationRecord& r) const;
  Identifiability identifiability(std::vector<Accumulator>* at_solution);
  HintGeometry hint_geometry() const;
  void add_observability(Identifiability& id, const Eigen::MatrixXd& R, const std::vector<int>& columns) const;

  const MinimalModel& model_;
  const MeasurementSet& data_;
  const IdentificationOptions& options_;
  Eigen::VectorXd eta_;
  detail::RowPass rows_;
  const std::vector<int>& active_;
  std::vector<double> sigma_{1.0, 1.0};  // position, rotation: an unweighted first pass
  Pass current_, trial_;
  double last_step_ = 0;                  // |delta eta|_inf of the last accepted update
  double last_chi_square_drop_ = 0;       // what it lowered the cost by, in chi-square units
  std::array<double, 3> last_damping_{};  // of groups {0}, {1} and {0, 1}
  detail::PerBlock weights_;              // robust: Huber's weight of each block; empty: all 1
  std::vector<double> scratch_;           // robust: for the medians
  int robust_steps_ = 0;
};

}  // namespace poecal::detail
