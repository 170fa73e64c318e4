// The Lie group property suite: identity, near-identity, random and half-turn
// inputs; the optional Jacobians of exp and log against the Jacobian checker.
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/lie.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace poecal {
namespace {

using test::kEps;

/// Rotation vectors at the edges the code must get right: zero, tiny (Taylor
/// branch), around the series thresholds, random, and close to a half turn.
std::vector<Vec3> rotation_samples() {
  std::vector<Vec3> v{Vec3::Zero(),
                      Vec3(1e-8, -2e-8, 3e-9),
                      Vec3(4e-4, 5e-4, -6e-4),
                      Vec3(0.3, -0.2, 0.35),
                      Vec3(0.3, 0.3, 0.3),
                      Vec3(0, 0, M_PI - 1e-6),
                      Vec3(1, 1, 1).normalized() * (M_PI - 1e-4)};
  Random rng(7);
  for (int i = 0; i < 20; ++i) {
    const Vec3 axis = test::random_vec3(rng, 1.0).normalized();
    v.push_back(axis * rng.uniform(0.0, 2.5));  // log is ill-conditioned near pi: tested apart
  }
  return v;
}

std::vector<Vec6> twist_samples() {
  std::vector<Vec6> v;
  Random rng(11);
  for (const Vec3& w : rotation_samples()) {
    Vec6 x;
    x << w, test::random_vec3(rng, 1.0);
    v.push_back(x);
  }
  return v;
}

TEST(Lie, HatVeeInverse) {
  const Vec3 w(0.1, -0.2, 0.3);
  EXPECT_EQ(vee(hat(w)), w);
  EXPECT_EQ(hat(w) * Vec3(1, 2, 3), w.cross(Vec3(1, 2, 3)));
}

TEST(Lie, So3ExpLogRoundTrip) {
  for (const Vec3& w : rotation_samples()) {
    const Mat3 R = exp_so3(w);
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 10 * kEps);
    EXPECT_NEAR(R.determinant(), 1.0, 10 * kEps);
    // Near a half turn the angle is ill-conditioned in R: 1e-4 from pi it costs ~4 digits.
    const double tol = w.norm() > M_PI - 1e-3 ? 1e-7 : 10 * kEps * std::max(1.0, w.norm());
    EXPECT_LT((log_so3(R) - w).norm(), tol) << w.transpose();
  }
}

TEST(Lie, So3LogAtExactHalfTurn) {
  for (const Vec3& axis : std::vector<Vec3>{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1, -2, 2).normalized()}) {
    const Mat3 R = Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
    const Vec3 w = log_so3(R);
    EXPECT_NEAR(w.norm(), M_PI, 1e-12);
    EXPECT_LT((exp_so3(w) - R).norm(), 1e-12);
  }
}

TEST(Lie, Se3ExpLogRoundTrip) {
  for (const Vec6& x : twist_samples()) {
    if (x.head<3>().norm() > M_PI - 1e-3) continue;  // covered by the SO(3) half-turn cases
    const Vec6 back = log_se3(exp_se3(x));
    EXPECT_LT((back - x).norm(), 100 * kEps * std::max(1.0, x.norm())) << x.transpose();
  }
}

TEST(Lie, Se3ExpMatchesMatrixExponential) {
  // Independent check: the power series of the 4x4 matrix exponential.
  for (const Vec6& x : twist_samples()) {
    const Mat4 X = hat(x);
    Mat4 term = Mat4::Identity(), sum = Mat4::Identity();
    for (int k = 1; k < 40; ++k) {
      term = term * X / k;
      sum += term;
    }
    EXPECT_LT((exp_se3(x).matrix() - sum).norm(), 1e-13) << x.transpose();
  }
}

TEST(Lie, AdjointIdentity) {
  // hat(Ad(g) x) = g hat(x) g^-1, and Ad_apply equals the matrix form.
  Random rng(3);
  for (int i = 0; i < 20; ++i) {
    const SE3 g = test::random_pose(rng);
    const Vec6 x = test::random_twist(rng, 1.0, 1.0);
    const Vec6 y = Ad(g) * x;
    EXPECT_LT((hat(y) - g.matrix() * hat(x) * g.inverse().matrix()).norm(), 1e-14);
    EXPECT_LT((Ad_apply(g, x) - y).norm(), 1e-14);
  }
}

TEST(Lie, SmallAdjointIsLieBracket) {
  Random rng(5);
  const Vec6 x = test::random_twist(rng, 1.0, 1.0), y = test::random_twist(rng, 1.0, 1.0);
  const Mat4 X = hat(x), Y = hat(y);
  EXPECT_LT((hat(Vec6(ad(x) * y)) - (X * Y - Y * X)).norm(), 1e-15);
}

/// Rotation vectors close to a half turn, about random axes: pi - 1e-2 up to
/// pi exactly (exp and its Jacobian are smooth there; log is not, see below).
std::vector<Vec3> half_turn_samples() {
  std::vector<Vec3> v;
  Random rng(13);
  for (const double gap : {1e-2, 1e-3, 1e-4, 1e-6, 0.0}) {
    for (int i = 0; i < 6; ++i) v.push_back(test::random_vec3(rng, 1.0).normalized() * (M_PI - gap));
  }
  return v;
}

std::vector<Vec3> all_rotation_samples() {
  std::vector<Vec3> v = rotation_samples();
  for (const Vec3& w : half_turn_samples()) v.push_back(w);
  return v;
}

/// twist_samples() and the half turns with random translations.
std::vector<Vec6> all_twist_samples() {
  std::vector<Vec6> v = twist_samples();
  Random rng(17);
  for (const Vec3& w : half_turn_samples()) v.push_back((Vec6() << w, test::random_vec3(rng, 1.0)).finished());
  return v;
}

TEST(Lie, So3ExpLeftJacobianAgainstCentralDifferences) {
  // exp(hat(w + e)) = exp(hat(Jl(w) e)) exp(hat(w)): the checker's left form.
  for (const Vec3& w : all_rotation_samples()) {
    Mat3 Jl;
    const Mat3 R = exp_so3(w, &Jl);
    EXPECT_EQ(R, exp_so3(w));  // asking for the Jacobian leaves the value's bits alone
    const JacobianCheck c = check_rotation_jacobian([](const Eigen::VectorXd& x) { return exp_so3(Vec3(x)); }, w, Jl);
    EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance) << w.transpose() << ": " << c.summary();
    EXPECT_LT((left_jacobian_so3_inverse(w) * Jl - Mat3::Identity()).norm(), 1e-13) << w.transpose();
  }
}

TEST(Lie, So3ExpRightJacobianIsLeftJacobianOfMinusW) {
  // exp(hat(w + e)) = exp(hat(w)) exp(hat(Jr(w) e)), Jr(w) = Jl(-w) = Jl(w)^T: the right form.
  for (const Vec3& w : all_rotation_samples()) {
    Mat3 Jl, Jr;
    exp_so3(w, &Jl);
    exp_so3(-w, &Jr);
    EXPECT_LT((Jr - Jl.transpose()).norm(), 10 * kEps) << w.transpose();
    const auto f = [](const Eigen::VectorXd& x) { return exp_so3(Vec3(x)); };
    const JacobianCheck c = check_rotation_jacobian(f, w, Jr, Perturbation::right);
    EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance) << w.transpose() << ": " << c.summary();
  }
}

TEST(Lie, So3LogRightJacobianInverseAgainstCentralDifferences) {
  // log(R exp(hat(e))) = log(R) + Jr(w)^-1 e: d/de of a vector function at e = 0.
  // log jumps at a half turn: the samples stop 1e-4 short of it, where the
  // steps of h = 6e-6 stay on one side.
  for (const Vec3& w : all_rotation_samples()) {
    const double gap = M_PI - w.norm();
    if (gap < 0.5e-4) continue;
    const Mat3 R = exp_so3(w);
    Mat3 J;
    const Vec3 v = log_so3(R, &J);
    EXPECT_EQ(v, log_so3(R));
    EXPECT_EQ(J, left_jacobian_so3_inverse(-v));
    const auto f = [&R](const Eigen::VectorXd& e) { return log_so3(R * exp_so3(Vec3(e))); };
    const JacobianCheck c = check_jacobian(f, Eigen::VectorXd::Zero(3), J);
    // Where log takes (t / sin t) u (gap above kSmallAngle, or the steps
    // straddling it), u's rounding eps grows by pi / gap: the central difference
    // errs by up to eps pi / (2 h gap) = 6e-11 / gap, 4e-8 at gap = 1e-3.
    const double conditioning = gap < 0.5 * kSmallAngle ? 1.0 : std::max(1.0, 1e-2 / gap);
    const double tolerance = kCentralDifferenceTolerance * conditioning;
    EXPECT_LT(c.max_absolute_error, tolerance) << w.transpose() << ": " << c.summary();
    Mat3 Jr;
    exp_so3(-v, &Jr);
    EXPECT_LT((J * Jr - Mat3::Identity()).norm(), 1e-12) << w.transpose();
  }
}

TEST(Lie, Se3ExpLeftJacobianAgainstCentralDifferences) {
  // exp(hat(x + e)) = exp(hat(Jl(x) e)) exp(hat(x)), Jl = [[Jl_SO3, 0], [Q, Jl_SO3]].
  for (const Vec6& x : all_twist_samples()) {
    Mat6 Jl;
    const SE3 g = exp_se3(x, &Jl);
    EXPECT_EQ(g.matrix(), exp_se3(x).matrix());
    Mat3 Jl_so3;
    exp_so3(x.head<3>(), &Jl_so3);
    EXPECT_EQ(Mat3(Jl.topLeftCorner<3, 3>()), Jl_so3);
    EXPECT_EQ(Mat3(Jl.bottomRightCorner<3, 3>()), Jl_so3);
    EXPECT_EQ(Mat3(Jl.topRightCorner<3, 3>()), Mat3::Zero());
    const JacobianCheck c = check_pose_jacobian([](const Eigen::VectorXd& y) { return exp_se3(Vec6(y)); }, x, Jl);
    EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance * std::max(1.0, x.norm()))
        << x.transpose() << ": " << c.summary();
  }
}

TEST(Lie, Se3ExpLeftJacobianEqualsSeries) {
  // Jl(x) = sum_k ad(x)^k / (k+1)!, the definition, against Barfoot's closed form.
  for (const Vec6& x : all_twist_samples()) {
    const Mat6 A = ad(x);
    Mat6 term = Mat6::Identity(), sum = Mat6::Identity();
    for (int k = 1; k < 60; ++k) {
      term = term * A / (k + 1);
      sum += term;
    }
    Mat6 Jl;
    exp_se3(x, &Jl);
    EXPECT_LT((Jl - sum).norm(), 1e-13 * std::max(1.0, x.norm())) << x.transpose();
  }
}

TEST(Lie, QuaternionRoundTrip) {
  for (const Vec3& w : rotation_samples()) {
    const Mat3 R = exp_so3(w);
    const Vec4 q = quaternion_from_rotation(R);
    EXPECT_GE(q[0], 0.0);
    EXPECT_LT((rotation_from_quaternion(q[0], q[1], q[2], q[3]) - R).norm(), 10 * kEps);
  }
}

TEST(Lie, RotationAngleBetweenIsAccurateWhenSmall) {
  const Mat3 R = exp_so3(Vec3(0.4, 0.1, -0.2));
  // Absolute accuracy near machine epsilon, where acos would give 1e-8.
  EXPECT_NEAR(rotation_angle_between(R, exp_so3(Vec3(1e-10, 0, 0)) * R), 1e-10, 10 * test::kEps);
}

}  // namespace
}  // namespace poecal
