// The Jacobian checker: it passes right Jacobians, and it fails wrong ones
// (a wrong entry, a transpose, the other perturbation side, NaN), where it
// says which column.
#include "poecal/core/jacobian_check.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace poecal {
namespace {

/// f(x) = [sin(x0) x1; exp(x1) + x2^2; x0 x1 x2; cos(x2)], R^3 -> R^4, and its Jacobian.
Eigen::VectorXd smooth(const Eigen::VectorXd& x) {
  Eigen::VectorXd y(4);
  y << std::sin(x[0]) * x[1], std::exp(x[1]) + x[2] * x[2], x[0] * x[1] * x[2], std::cos(x[2]);
  return y;
}

Eigen::MatrixXd smooth_jacobian(const Eigen::VectorXd& x) {
  Eigen::MatrixXd J(4, 3);
  J << std::cos(x[0]) * x[1], std::sin(x[0]), 0,  //
      0, std::exp(x[1]), 2 * x[2],                //
      x[1] * x[2], x[0] * x[2], x[0] * x[1],      //
      0, 0, -std::sin(x[2]);
  return J;
}

const Eigen::Vector3d kPoint(0.7, -0.4, 1.3);

TEST(JacobianCheck, StepAndToleranceComeFromMachineEpsilon) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double h = kCentralDifferenceStep;
  EXPECT_NEAR(h * h * h, eps, 1e-14 * eps);
  EXPECT_NEAR(kCentralDifferenceTolerance, 1e3 * h * h, 1e-14 * kCentralDifferenceTolerance);
}

TEST(JacobianCheck, LinearFunctionIsExactToRounding) {
  Eigen::MatrixXd A(2, 3);
  A << 1, -2, 0.5, 3, 0, -1;
  const JacobianCheck c =
      check_jacobian([&A](const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x); }, Eigen::VectorXd::Ones(3), A);
  EXPECT_LT((c.numeric - A).norm(), 1e-10);
  EXPECT_LT(c.max_absolute_error, 1e-10);
  EXPECT_EQ(c.column_error.size(), 3);
  EXPECT_EQ(c.analytic, A);
}

TEST(JacobianCheck, SmoothFunctionPassesAtTheNamedTolerance) {
  const JacobianCheck c = check_jacobian(smooth, kPoint, smooth_jacobian(kPoint));
  EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance) << c.summary();
  // The central difference errs by h^2 f''' / 6 + eps / h: about eps^(2/3), not more.
  EXPECT_LT(c.max_absolute_error, 1e-9) << c.summary();
  EXPECT_LE(c.max_relative_error, c.max_absolute_error);
}

TEST(JacobianCheck, WrongEntryFailsAndIsLocated) {
  Eigen::MatrixXd J = smooth_jacobian(kPoint);
  J(2, 1) += 1e-6;  // 25 times the tolerance
  const JacobianCheck c = check_jacobian(smooth, kPoint, J);
  EXPECT_GT(c.max_absolute_error, kCentralDifferenceTolerance);
  EXPECT_NEAR(c.max_absolute_error, 1e-6, 1e-9);
  EXPECT_EQ(c.worst_absolute_column, 1);
  EXPECT_EQ(c.worst_relative_column, 1);
  EXPECT_LT(c.column_error[0], kCentralDifferenceTolerance);
  EXPECT_LT(c.column_error[2], kCentralDifferenceTolerance);
  EXPECT_NE(c.summary().find("in column 1"), std::string::npos) << c.summary();
}

TEST(JacobianCheck, RelativeErrorIsScaledByLongColumns) {
  // A column of length 1e4 with an error of 1e-5 in it: 1e-9 relative.
  Eigen::MatrixXd A(2, 2);
  A << 1e4, 0, 0, 1;
  Eigen::MatrixXd J = A;
  J(0, 0) += 1e-5;
  const JacobianCheck c =
      check_jacobian([&A](const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x); }, Eigen::VectorXd::Zero(2), J);
  EXPECT_NEAR(c.max_absolute_error, 1e-5, 1e-8);
  EXPECT_NEAR(c.max_relative_error, 1e-9, 1e-11);
  EXPECT_EQ(c.worst_absolute_column, 0);
}

TEST(JacobianCheck, TransposedJacobianFails) {
  const Eigen::Vector3d w(0.3, -0.8, 0.5);
  Mat3 Jl;
  exp_so3(w, &Jl);
  const auto f = [](const Eigen::VectorXd& x) { return exp_so3(Vec3(x)); };
  EXPECT_LT(check_rotation_jacobian(f, w, Jl).max_absolute_error, kCentralDifferenceTolerance);
  EXPECT_GT(check_rotation_jacobian(f, w, Jl.transpose()).max_absolute_error, 0.1);
}

TEST(JacobianCheck, LeftAndRightPerturbationDiffer) {
  // f(x) = R0 exp(hat(x)): right Jacobian Jr(x) = Jl(-x); left Jacobian R0 Jl(x).
  const Mat3 R0 = exp_so3(Vec3(1.0, 0.2, -0.5));
  const Eigen::Vector3d x(0.4, 0.1, -0.3);
  Mat3 Jl, Jr;
  exp_so3(x, &Jl);
  exp_so3(-x, &Jr);
  const auto f = [&R0](const Eigen::VectorXd& y) { return Mat3(R0 * exp_so3(Vec3(y))); };
  EXPECT_LT(check_rotation_jacobian(f, x, Jr, Perturbation::right).max_absolute_error, kCentralDifferenceTolerance);
  EXPECT_LT(check_rotation_jacobian(f, x, R0 * Jl, Perturbation::left).max_absolute_error, kCentralDifferenceTolerance);
  EXPECT_GT(check_rotation_jacobian(f, x, Jr, Perturbation::left).max_absolute_error, 0.1);
  EXPECT_GT(check_rotation_jacobian(f, x, R0 * Jl, Perturbation::right).max_absolute_error, 0.1);
}

TEST(JacobianCheck, PoseFormOnBothSides) {
  // f(x) = g0 exp(hat(x)) g1: left Jacobian Ad(g0) Jl(x); right Jacobian Ad(g1^-1) Jl(-x).
  Random rng(21);
  const SE3 g0 = test::random_pose(rng), g1 = test::random_pose(rng);
  const Vec6 x = test::random_twist(rng, 1.0, 1.0);
  Mat6 Jl, Jl_minus;
  exp_se3(x, &Jl);
  exp_se3(-x, &Jl_minus);
  const auto f = [&](const Eigen::VectorXd& y) { return g0 * exp_se3(Vec6(y)) * g1; };
  const Mat6 left = Ad(g0) * Jl, right = Ad(g1.inverse()) * Jl_minus;
  EXPECT_LT(check_pose_jacobian(f, x, left).max_absolute_error, 10 * kCentralDifferenceTolerance);
  EXPECT_LT(check_pose_jacobian(f, x, right, Perturbation::right).max_absolute_error, 10 * kCentralDifferenceTolerance);
  EXPECT_GT(check_pose_jacobian(f, x, right).max_absolute_error, 0.1);
  Mat6 wrong = left;
  wrong(4, 2) += 1e-5;
  const JacobianCheck c = check_pose_jacobian(f, x, wrong);
  EXPECT_GT(c.max_absolute_error, 10 * kCentralDifferenceTolerance);
  EXPECT_EQ(c.worst_absolute_column, 2);
}

TEST(JacobianCheck, ScalarFunctionAndOwnStep) {
  // f(x) = x0^3 x1, gradient [3 x0^2 x1, x0^3]; d^3f/dx0^3 = 6 x1, so the step
  // h = 1e-4 errs by h^2 |x1| = 2e-8 in column 0, the default step by 7e-11.
  const auto f = [](const Eigen::VectorXd& x) { return x[0] * x[0] * x[0] * x[1]; };
  const Eigen::Vector2d x(1.5, -2.0);
  const Eigen::RowVector2d g(3 * x[0] * x[0] * x[1], x[0] * x[0] * x[0]);
  const JacobianCheck coarse = check_jacobian(f, x, g, 1e-4);
  EXPECT_EQ(coarse.numeric.rows(), 1);
  EXPECT_NEAR(coarse.max_absolute_error, 2e-8, 1e-9) << coarse.summary();
  EXPECT_EQ(coarse.worst_absolute_column, 0);
  EXPECT_LT(check_jacobian(f, x, g).max_absolute_error, 1e-9);
  EXPECT_GT(check_jacobian(f, x, Eigen::RowVector2d(g[0], g[1] + 1e-4)).max_absolute_error, 0.5e-4);
}

TEST(JacobianCheck, NotANumberFails) {
  // f(x) = [x0; sqrt(x1 - 1)] at x1 = 1: the step down in x1 gives NaN.
  const auto f = [](const Eigen::VectorXd& x) { return Eigen::Vector2d(x[0], std::sqrt(x[1] - 1)); };
  const JacobianCheck c = check_jacobian(f, Eigen::Vector2d(4.0, 1.0), Eigen::Matrix2d::Identity());
  EXPECT_EQ(c.max_absolute_error, std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.worst_absolute_column, 1);
  EXPECT_LT(c.column_error[0], 1e-9);
}

TEST(JacobianCheck, ShapeMismatchThrows) {
  EXPECT_THROW(check_jacobian(smooth, kPoint, Eigen::MatrixXd::Zero(3, 3)), std::invalid_argument);
  EXPECT_THROW(check_jacobian(smooth, kPoint, Eigen::MatrixXd::Zero(4, 2)), std::invalid_argument);
}

TEST(JacobianCheck, NoParameters) {
  const JacobianCheck c = check_jacobian(smooth, Eigen::VectorXd(0), Eigen::MatrixXd(4, 0));
  EXPECT_EQ(c.numeric.rows(), 4);
  EXPECT_EQ(c.worst_absolute_column, -1);
  EXPECT_EQ(c.max_absolute_error, 0);
}

}  // namespace
}  // namespace poecal
