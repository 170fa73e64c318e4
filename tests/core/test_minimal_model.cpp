// Auxiliary frames, minimal parameters, actual kinematics and the
// identification Jacobian (docs/method.md).
#include "poecal/core/auxiliary_frames.hpp"
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/least_squares.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace poecal {
namespace {

using test::builtin;

Vec6 zeta(JointType type) {
  Vec6 z = Vec6::Zero();
  z[type == JointType::revolute ? 2 : 5] = 1;
  return z;
}

void expect_frame_reproduces_twist(const Joint& joint) {
  const SE3 g = auxiliary_frame(joint);
  EXPECT_LT((g.R.transpose() * g.R - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(g.R.determinant(), 1.0, 1e-15);
  EXPECT_LT((Ad(g) * zeta(joint.type) - joint.twist).norm(), 1e-15) << joint.twist.transpose();
}

TEST(AuxiliaryFrame, ReproducesTwistInEveryCase) {
  const JointLimits l{-1, 1};
  // Axis off the origin: y along the foot of the perpendicular.
  const Joint off = revolute_joint(Vec3(0, 1, 1), Vec3(0.3, 0.2, 0.1), l);
  expect_frame_reproduces_twist(off);
  EXPECT_LT((auxiliary_frame(off).p - joint_axis_point(off)).norm(), 1e-16);
  EXPECT_LT((auxiliary_frame(off).R.col(1) - joint_axis_point(off).normalized()).norm(), 1e-15);
  // Through the origin, along +z, along -z (KUKA joint 1), and a general direction.
  expect_frame_reproduces_twist(revolute_joint(Vec3(0, 0, 1), Vec3::Zero(), l));
  expect_frame_reproduces_twist(revolute_joint(Vec3(0, 0, -1), Vec3(0, 0, 0.5), l));
  EXPECT_LT((auxiliary_frame(revolute_joint(Vec3(0, 0, -1), Vec3::Zero(), l)).R -
             Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX())))
                .norm(),
            1e-15);
  expect_frame_reproduces_twist(revolute_joint(Vec3(1, 2, 3), Vec3::Zero(), l));
  // Prismatic: along z, along -z, and oblique.
  expect_frame_reproduces_twist(prismatic_joint(Vec3(0, 0, 1), l));
  expect_frame_reproduces_twist(prismatic_joint(Vec3(0, 0, -1), l));
  expect_frame_reproduces_twist(prismatic_joint(Vec3(1, -1, 0.2), l));
}

TEST(AuxiliaryFrame, ReproducesTwistsOfBuiltinRobots) {
  for (const std::string& name : builtin_robot_names())
    for (const Joint& j : builtin(name).joints) expect_frame_reproduces_twist(j);
}

TEST(MinimalModel, ParameterCountIs4rPlus2pPlus6) {
  EXPECT_EQ(MinimalModel(builtin("ur5")).parameter_count(), 30);
  EXPECT_EQ(MinimalModel(builtin("kr500")).parameter_count(), 30);
  EXPECT_EQ(MinimalModel(builtin("scara")).parameter_count(), 4 * 3 + 2 + 6);
  const MinimalModel m(builtin("scara"));
  EXPECT_EQ(m.parameter_label(8), "joint 3 a");
  EXPECT_EQ(m.parameter_label(12), "joint 4 c");
  EXPECT_EQ(m.parameter_label(19), "tool t_z");
}

/// eta with direction entries small enough to stay in the unit disc.
Eigen::VectorXd random_eta(const MinimalModel& m, Random& rng, double size) {
  Eigen::VectorXd eta(m.parameter_count());
  for (int k = 0; k < eta.size(); ++k) eta[k] = rng.uniform(-size, size);
  return eta;
}

class EveryRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRobot, NominalParametersGiveNominalKinematics) {
  const Model nominal = builtin(GetParam());
  const MinimalModel m(nominal);
  Random rng(1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.parameter_count());
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    EXPECT_LT(test::pose_distance(m.forward_kinematics(q, zero), forward_kinematics(nominal, q)), 1e-14);
    EXPECT_LT(test::pose_distance(forward_kinematics(nominal, q), dh_forward_kinematics(*nominal.dh, q)), 1e-12);
  }
}

TEST_P(EveryRobot, ActualModelEqualsMinimalKinematics) {
  const Model nominal = builtin(GetParam());
  const MinimalModel m(nominal);
  Random rng(2);
  const Eigen::VectorXd eta = random_eta(m, rng, 0.05);
  const Model actual = m.actual_model(eta, "actual");
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    EXPECT_LT(test::pose_distance(m.forward_kinematics(q, eta), forward_kinematics(actual, q)), 1e-13);
  }
}

TEST_P(EveryRobot, IdentificationJacobianAgainstCentralDifferences) {
  // f^a(eta + d) = exp(hat(J d)) f^a(eta) to first order: the checker's left form.
  const Model nominal = builtin(GetParam());
  const MinimalModel m(nominal);
  Random rng(3);
  PoseJacobian J(6, m.parameter_count());
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd eta = random_eta(m, rng, 0.05);
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    const SE3 f = m.identification_jacobian(q, eta, J);
    // The same product in another order of operations: rounding of a few eps on a 2 m arm.
    EXPECT_LT(test::pose_distance(f, m.forward_kinematics(q, eta)), 20 * test::kEps);
    const JacobianCheck c =
        check_pose_jacobian([&](const Eigen::VectorXd& e) { return m.forward_kinematics(q, e); }, eta, J);
    // |J e_k - N e_k| < tolerance max(1, |J e_k|) in every column.
    EXPECT_LT(c.max_relative_error, kCentralDifferenceTolerance)
        << GetParam() << " " << m.parameter_label(static_cast<int>(c.worst_relative_column)) << ": " << c.summary();
  }
}

TEST_P(EveryRobot, StackedJacobianHasFullRankOn50Poses) {
  const Model nominal = builtin(GetParam());
  const MinimalModel m(nominal);
  Random rng(4);
  PoseJacobian J(6, m.parameter_count());
  StackedQr qr(m.parameter_count());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.parameter_count());
  for (int i = 0; i < 50; ++i) {
    m.identification_jacobian(test::random_joint_vector(nominal, rng), zero, J);
    for (int r = 0; r < 6; ++r) qr.add_row(J.row(r), 0.0);
  }
  qr.finish();
  const LeastSquaresSolution s = solve_minimum_norm(qr.R(), qr.z(), 1e-10);
  EXPECT_EQ(s.rank, m.parameter_count());
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryRobot, ::testing::Values("ur5", "kr500", "scara"));

TEST(StackedQr, EqualsDenseLeastSquares) {
  Random rng(9);
  const int n = 7, rows = 1000;  // several folds
  Eigen::MatrixXd A(rows, n);
  Eigen::VectorXd y(rows);
  StackedQr qr(n);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < n; ++c) A(r, c) = rng.normal();
    y[r] = rng.normal();
    qr.add_row(A.row(r), y[r]);
  }
  qr.finish();
  const Eigen::VectorXd dense = A.colPivHouseholderQr().solve(y);
  EXPECT_LT((solve_minimum_norm(qr.R(), qr.z(), 1e-12).x - dense).norm(), 1e-13);
  EXPECT_NEAR(qr.sum_of_squares(), y.squaredNorm(), 1e-10);
  EXPECT_EQ(qr.rows(), 1000u);
}

TEST(StackedQr, MinimumNormOnRankDeficientColumns) {
  // Two equal columns: the minimum-norm solution splits their weight evenly.
  StackedQr qr(3);
  Random rng(10);
  for (int r = 0; r < 50; ++r) {
    const double a = rng.normal(), b = rng.normal();
    qr.add_row(Eigen::RowVector3d(a, a, b), 2 * a + 3 * b);
  }
  qr.finish();
  const LeastSquaresSolution s = solve_minimum_norm(qr.R(), qr.z(), 1e-10);
  EXPECT_EQ(s.rank, 2);
  EXPECT_LT((s.x - Eigen::Vector3d(1, 1, 3)).norm(), 1e-12);
}

}  // namespace
}  // namespace poecal
