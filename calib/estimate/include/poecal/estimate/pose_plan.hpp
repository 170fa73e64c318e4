// Pose planning: which configurations to measure. Greedy selection of the
// candidates that maximise an observability criterion of the stacked
// identification Jacobian at the nominal model, refined by exchanges.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/observability.hpp"
#include "poecal/estimate/simulation.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace poecal {

/// d: log det(J^T J); o1: its geometric-mean form, which for a fixed number of
/// poses ranks selections exactly as d does; o5: sigma_min^2 / sigma_max.
enum class PlanCriterion { d, o1, o5 };
std::optional<PlanCriterion> parse_plan_criterion(std::string_view name);
std::string_view plan_criterion_name(PlanCriterion criterion);
double criterion_value(const Observability& o, PlanCriterion criterion);

struct PlanOptions {
  MeasurementKind kind = MeasurementKind::pose;
  /// k of points data: the markers of simulated_body_layout(k), as `simulate` lays them out.
  std::size_t points = kSimulatedBodyPoints;
  PlanCriterion criterion = PlanCriterion::o1;
  /// Weights of the rows, as ML weights them (the paper's Calibration II noise).
  NoiseSigma sigma{5e-4, 5e-3};
  int exchange_passes = 2;
  /// o5 evaluates this many candidates exactly per step, the best by d's gain:
  /// an eigenvalue problem per candidate would cost 30 times more than d's update.
  int o5_shortlist = 16;
};

/// The candidates' weighted identification rows at eta = 0 (6 per pose for
/// pose data, 9 for smr3, 3 for point, 3k for points data of k markers; the
/// columns and point rows identify() uses), every
/// column scaled by the RMS over the candidates of its norm per pose. The
/// scaling is fixed by the candidates, so every selection is measured alike.
class CandidateSet {
 public:
  CandidateSet(const MinimalModel& model, const Eigen::MatrixXd& candidates, const PlanOptions& options);

  int size() const { return static_cast<int>(joints_.cols()); }
  int rows_per_pose() const { return rows_per_pose_; }
  int parameters() const { return static_cast<int>(rows_.rows()); }
  const Eigen::MatrixXd& joints() const { return joints_; }
  /// n x (N r): candidate k's rows, transposed, are columns k r .. k r + r - 1.
  const Eigen::MatrixXd& transposed_rows() const { return rows_; }

  /// Of the stacked scaled rows of these candidates (O1's m = selection size).
  Observability observability(const std::vector<int>& selection) const;

 private:
  Eigen::MatrixXd joints_;
  Eigen::MatrixXd rows_;
  int rows_per_pose_ = 6;
};

struct PoseSelection {
  std::vector<int> selected;  // candidates, in the order chosen
  Observability observability;
  int exchanges = 0;  // swaps the refinement made
};

/// Greedy selection of `count` candidates, then exchange passes: each selected
/// pose in turn is replaced by the candidate that raises the criterion most,
/// until a pass changes nothing or options.exchange_passes are done.
PoseSelection select_poses(const CandidateSet& candidates, int count, const PlanOptions& options);

/// `count` distinct candidates of `size`, drawn uniformly (the random baseline).
std::vector<int> random_selection(int size, int count, Random& rng);

}  // namespace poecal
