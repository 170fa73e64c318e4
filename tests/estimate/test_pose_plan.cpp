// Pose planning: the candidates' rows, and greedy selection with exchanges
// against random selections of the same size.
#include "poecal/estimate/pose_plan.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace poecal {
namespace {

using test::builtin;

TEST(CandidateSet, RowsAreTheWeightedJacobianWithUnitRmsColumns) {
  const Model nominal = builtin("ur5");
  const MinimalModel model(nominal);
  Random rng(1);
  const Eigen::MatrixXd q = random_joints(nominal, 40, rng);
  PlanOptions options;
  options.sigma = {1e-4, 1e-3};
  const CandidateSet set(model, q, options);
  ASSERT_EQ(set.parameters(), 30);
  const Eigen::MatrixXd& B = set.transposed_rows();
  for (Eigen::Index j = 0; j < B.rows(); ++j) EXPECT_NEAR(B.row(j).squaredNorm() / 40, 1.0, 1e-12);

  // Independently: the split rows [J_v - hat(p) J_w; J_w] / sigma, whose columns
  // differ from the set's by the scaling only, so their cosines agree.
  Eigen::MatrixXd A(6 * 40, 30);
  PoseJacobian J(6, 30);
  for (Eigen::Index k = 0; k < 40; ++k) {
    const SE3 f = model.identification_jacobian(q.col(k), Eigen::VectorXd::Zero(30), J);
    A.middleRows(6 * k, 3) = (J.bottomRows(3) - hat(f.p) * J.topRows(3)) / 1e-4;
    A.middleRows(6 * k + 3, 3) = J.topRows(3) / 1e-3;
  }
  const Eigen::MatrixXd Bt = B.transpose();
  for (Eigen::Index j = 0; j < 30; ++j) {
    const double cosine = A.col(j).dot(Bt.col(j)) / (A.col(j).norm() * Bt.col(j).norm());
    EXPECT_NEAR(cosine, 1.0, 1e-12) << model.parameter_label(static_cast<int>(j));
  }
}

TEST(CandidateSet, ObservabilityOfASelectionIsOfItsStackedRows) {
  const Model nominal = builtin("kr500");
  const MinimalModel model(nominal);
  Random rng(2);
  const CandidateSet set(model, random_joints(nominal, 20, rng), {});
  const std::vector<int> pick{3, 7, 1, 12, 19, 0, 5};
  Eigen::MatrixXd A(6 * 7, 30);
  for (std::size_t i = 0; i < pick.size(); ++i)
    A.middleRows(static_cast<Eigen::Index>(6 * i), 6) = set.transposed_rows().middleCols(6 * pick[i], 6).transpose();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
  const Observability o = set.observability(pick);
  EXPECT_NEAR(o.log_det, 2 * s.array().log().sum(), 1e-9);
  EXPECT_NEAR(o.o5, s[29] * s[29] / s[0], 1e-12 * s[0]);
  EXPECT_NEAR(o.o1, std::exp(s.array().log().mean()) / std::sqrt(7.0), 1e-12);
}

// Points data of k markers: 3k rows per pose, the derivatives of each marker
// f(eta) c_i, found here by central differences of the model's kinematics (not
// by its identification Jacobian), weighted by 1 / sigma_p and scaled by the
// columns' RMS over the candidates as CandidateSet scales them.
TEST(CandidateSet, PointsDataRowsAreTheMarkersDerivatives) {
  const Model nominal = builtin("kr500");
  const MinimalModel model(nominal);
  Random rng(4);
  const int count = 25;
  const Eigen::MatrixXd q = random_joints(nominal, count, rng);
  PlanOptions options;
  options.kind = MeasurementKind::points;
  options.points = 5;
  options.sigma = {2e-4, 1e-3};
  const CandidateSet set(model, q, options);
  ASSERT_EQ(set.rows_per_pose(), 15);
  const int n = model.parameter_count();
  ASSERT_EQ(set.parameters(), n);  // markers off the tool axis see its orientation too

  const std::vector<Vec3> markers = simulated_body_layout(5);
  const double h = 1e-6;
  Eigen::MatrixXd A(15 * count, n);
  for (int k = 0; k < count; ++k)
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd plus = Eigen::VectorXd::Zero(n), minus = Eigen::VectorXd::Zero(n);
      plus[j] = h;
      minus[j] = -h;
      const SE3 fp = model.forward_kinematics(q.col(k), plus), fm = model.forward_kinematics(q.col(k), minus);
      for (std::size_t i = 0; i < markers.size(); ++i)
        A.block<3, 1>(15 * k + 3 * static_cast<int>(i), j) = (fp * markers[i] - fm * markers[i]) / (2 * h * 2e-4);
    }
  for (Eigen::Index j = 0; j < n; ++j) A.col(j) /= std::sqrt(A.col(j).squaredNorm() / count);
  const Eigen::MatrixXd Bt = set.transposed_rows().transpose();
  EXPECT_LT((A - Bt).norm() / A.norm(), 1e-7);

  // A selection's criterion is that of these rows.
  const std::vector<int> pick{2, 9, 14, 0, 21, 7, 17, 4};
  Eigen::MatrixXd S(15 * 8, n);
  for (std::size_t i = 0; i < pick.size(); ++i)
    S.middleRows(15 * static_cast<int>(i), 15) = A.middleRows(15 * pick[i], 15);
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues();
  const Observability o = set.observability(pick);
  EXPECT_NEAR(o.log_det, 2 * s.array().log().sum(), 1e-5);
  EXPECT_NEAR(o.o1, std::exp(s.array().log().mean()) / std::sqrt(8.0), 1e-6 * o.o1);
}

// Three markers are smr3's three SMR points: the same rows, the same plan.
TEST(CandidateSet, PointsDataOfThreeMarkersPlansAsSmr3) {
  const Model nominal = builtin("ur5");
  Random rng(5);
  const Eigen::MatrixXd q = random_joints(nominal, 60, rng);
  PlanOptions smr3, points;
  smr3.kind = MeasurementKind::smr3;
  points.kind = MeasurementKind::points;
  points.points = 3;
  const CandidateSet a(MinimalModel(nominal), q, smr3), b(MinimalModel(nominal), q, points);
  EXPECT_EQ(a.transposed_rows(), b.transposed_rows());
  EXPECT_EQ(select_poses(a, 12, smr3).selected, select_poses(b, 12, points).selected);
}

using PlanCase = std::tuple<std::string, PlanCriterion>;
class GreedyPlan : public ::testing::TestWithParam<PlanCase> {};

/// Candidate pose configurations drawn uniformly within the limits.
CandidateSet random_candidates(const std::string& robot, int count, Random& rng) {
  const Model nominal = builtin(robot);
  return CandidateSet(MinimalModel(nominal), random_joints(nominal, count, rng), {});
}

TEST_P(GreedyPlan, BeatsEveryOfTwentyRandomSelections) {
  const auto& [robot, criterion] = GetParam();
  Random rng(3);
  const CandidateSet set = random_candidates(robot, 400, rng);
  PlanOptions options;
  options.criterion = criterion;
  const int count = 15;
  const PoseSelection chosen = select_poses(set, count, options);
  ASSERT_EQ(chosen.selected.size(), static_cast<std::size_t>(count));
  const double planned = criterion_value(chosen.observability, criterion);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<int> random = random_selection(set.size(), count, rng);
    EXPECT_GT(planned, criterion_value(set.observability(random), criterion)) << "trial " << trial;
  }
}

TEST_P(GreedyPlan, ExchangesNeverLowerTheCriterion) {
  const auto& [robot, criterion] = GetParam();
  Random rng(4);
  const CandidateSet set = random_candidates(robot, 200, rng);
  PlanOptions greedy_only;
  greedy_only.criterion = criterion;
  greedy_only.exchange_passes = 0;
  PlanOptions refined = greedy_only;
  refined.exchange_passes = 5;
  const double a = criterion_value(select_poses(set, 12, greedy_only).observability, criterion);
  const double b = criterion_value(select_poses(set, 12, refined).observability, criterion);
  EXPECT_GE(b, a * (1 - 1e-9));
}

std::string plan_case_name(const ::testing::TestParamInfo<PlanCase>& info) {
  return std::get<0>(info.param) + "_" + std::string(plan_criterion_name(std::get<1>(info.param)));
}

INSTANTIATE_TEST_SUITE_P(Robots, GreedyPlan,
                         ::testing::Combine(::testing::Values("ur5", "kr500"),
                                            ::testing::Values(PlanCriterion::d, PlanCriterion::o1, PlanCriterion::o5)),
                         plan_case_name);

TEST(RandomSelection, DistinctCandidatesInRange) {
  Random rng(6);
  std::vector<int> s = random_selection(50, 20, rng);
  ASSERT_EQ(s.size(), 20u);
  std::sort(s.begin(), s.end());
  EXPECT_TRUE(std::adjacent_find(s.begin(), s.end()) == s.end());
  EXPECT_GE(s.front(), 0);
  EXPECT_LT(s.back(), 50);
}

TEST(GreedyPlan, PointDataLeavesOutTheToolRotation) {
  const Model nominal = builtin("ur5");
  Random rng(5);
  PlanOptions options;
  options.kind = MeasurementKind::point;
  const CandidateSet set(MinimalModel(nominal), random_joints(nominal, 100, rng), options);
  EXPECT_EQ(set.parameters(), 27);
  EXPECT_EQ(set.rows_per_pose(), 3);
}

}  // namespace
}  // namespace poecal
