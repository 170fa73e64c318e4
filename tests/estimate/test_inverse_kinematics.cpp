// Compensation: damped least-squares Newton on a calibrated model reaches
// random reachable targets to 1e-9 m and 1e-9 rad, and names the rest.
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/inverse_kinematics.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace poecal {
namespace {

using test::builtin;

/// The accuracy target.
constexpr double kTarget = 1e-9;

class Compensation : public ::testing::TestWithParam<std::string> {};

TEST_P(Compensation, ReachesThousandRandomTargetsFromNearbySeeds) {
  // The calibrated robot differs from the nominal one by millimetres and
  // milliradians; the seed is the target's joints disturbed by more than that.
  const Model calibrated = perturbed_robot(builtin(GetParam()), 11);
  InverseKinematics ik(calibrated);
  Random rng(12);
  const Eigen::MatrixXd q = random_joints(calibrated, 1000, rng);
  int reached = 0;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    const SE3 target = forward_kinematics(calibrated, q.col(k));
    Eigen::VectorXd seed = q.col(k);
    for (Eigen::Index i = 0; i < seed.size(); ++i) seed[i] += rng.normal(0.02);
    const IkSolution s = ik.solve(target, seed);
    ASSERT_NE(s.status, IkStatus::unreachable) << "target " << k;
    reached += s.status == IkStatus::reached;
    EXPECT_LT(s.position_residual, kTarget);
    EXPECT_LT(s.orientation_residual, kTarget);
    // Checked independently of the solver's own figures.
    const SE3 f = forward_kinematics(calibrated, s.q);
    EXPECT_LT((f.p - target.p).norm(), kTarget);
    EXPECT_LT(rotation_angle_between(f.R, target.R), kTarget);
  }
  EXPECT_GE(reached, 990);  // random configurations are almost never singular
}

TEST_P(Compensation, ReachesTargetsWithoutSeedByRestarts) {
  const Model calibrated = perturbed_robot(builtin(GetParam()), 13);
  InverseKinematics ik(calibrated);
  Random rng(14);
  const Eigen::MatrixXd q = random_joints(calibrated, 100, rng);
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    const IkSolution s = ik.solve(forward_kinematics(calibrated, q.col(k)), Eigen::VectorXd::Zero(calibrated.dof()));
    EXPECT_NE(s.status, IkStatus::unreachable) << "target " << k;
    EXPECT_LT(s.position_residual, kTarget);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, Compensation, ::testing::Values("ur5", "kr500"));

TEST(InverseKinematics, ToolJacobianMatchesCentralDifferences) {
  const Model model = perturbed_robot(builtin("kr500"), 3);
  const InverseKinematics ik(model);
  Random rng(4);
  const Eigen::VectorXd q = test::random_joint_vector(model, rng);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.dof());
  const SE3 f = ik.tool_jacobian(q, J);
  // Column i: [w; dp/dq_i], the rotation's left derivative and the position's.
  const auto minus = [](const SE3& a, const SE3& b) {
    Vec6 d;
    d << log_so3(a.R * b.R.transpose()), a.p - b.p;
    return d;
  };
  const auto fk = [&model](const Eigen::VectorXd& x) { return forward_kinematics(model, x); };
  const JacobianCheck c = check_jacobian_with(fk, q, J, minus);
  EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance * (1 + f.p.norm()))
      << "joint " << c.worst_absolute_column + 1 << ": " << c.summary();
}

TEST(InverseKinematics, FarTargetIsUnreachable) {
  const Model model = builtin("ur5");
  IkOptions options;
  options.restarts = 3;
  InverseKinematics ik(model, options);
  SE3 target;
  target.p = Vec3(5, 0, 0);  // ur5 reaches 0.85 m
  const IkSolution s = ik.solve(target, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(s.status, IkStatus::unreachable);
  EXPECT_GT(s.position_residual, 4.0);
  EXPECT_EQ(s.starts, 4);
}

TEST(InverseKinematics, AlignedWristIsSingular) {
  // ur5 with q5 = 0: joints 4 and 6 turn about parallel axes.
  const Model model = builtin("ur5");
  InverseKinematics ik(model);
  Eigen::VectorXd q(6);
  q << 0.3, -1.0, 1.2, 0.4, 0.0, 0.7;
  Eigen::VectorXd seed = q;
  seed[4] += 1e-3;
  const IkSolution s = ik.solve(forward_kinematics(model, q), seed);
  EXPECT_EQ(s.status, IkStatus::singular);
  EXPECT_LT(s.position_residual, kTarget);
}

TEST(InverseKinematics, OutOfLimitsSolutionIsNotReached) {
  Model model = builtin("ur5");
  Eigen::VectorXd q(6);
  q << 0.3, -1.0, 1.2, 0.4, 0.8, 0.7;
  const SE3 target = forward_kinematics(model, q);
  model.joints[2].limits = {-0.5, 0.5};  // joint 3 at 1.2 rad is outside
  IkOptions options;
  options.restarts = 0;
  InverseKinematics ik(model, options);
  EXPECT_EQ(ik.solve(target, q).status, IkStatus::unreachable);
}

}  // namespace
}  // namespace poecal
