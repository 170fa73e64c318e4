// The Lie group property suite: identity, near-identity and random inputs.
#include "poecal/core/lie.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace poecal {
namespace {

using test::kDiffStep;
using test::kDiffTolerance;
using test::kEps;

/// Rotation vectors at the edges the code must get right: zero, tiny (Taylor
/// branch), around the series thresholds, random, and close to a half turn.
std::vector<Vec3> rotation_samples() {
  std::vector<Vec3> v{Vec3::Zero(), Vec3(1e-8, -2e-8, 3e-9), Vec3(4e-4, 5e-4, -6e-4), Vec3(0.3, -0.2, 0.35),
                      Vec3(0.3, 0.3, 0.3), Vec3(0, 0, M_PI - 1e-6), Vec3(1, 1, 1).normalized() * (M_PI - 1e-4)};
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

TEST(Lie, So3LeftJacobianAgainstCentralDifferences) {
  // d/de exp(hat(w + e u)) exp(-hat(w)) = hat(Jl(w) u).
  for (const Vec3& w : rotation_samples()) {
    if (w.norm() > M_PI - 1e-2) continue;  // log(.) of the difference stays small anyway
    const Mat3 Jl = left_jacobian_so3(w);
    for (int k = 0; k < 3; ++k) {
      const Vec3 h = kDiffStep * Vec3::Unit(k);
      const Vec3 d = (log_so3(exp_so3(w + h) * exp_so3(w).transpose()) -
                      log_so3(exp_so3(w - h) * exp_so3(w).transpose())) / (2 * kDiffStep);
      EXPECT_LT((d - Jl.col(k)).norm(), kDiffTolerance) << w.transpose();
    }
    EXPECT_LT((left_jacobian_so3_inverse(w) * Jl - Mat3::Identity()).norm(), 1e-13);
  }
}

TEST(Lie, Se3LeftJacobianAgainstCentralDifferences) {
  for (const Vec6& x : twist_samples()) {
    if (x.head<3>().norm() > M_PI - 1e-2) continue;
    const Mat6 Jl = left_jacobian_se3(x);
    const SE3 inv = exp_se3(x).inverse();
    for (int k = 0; k < 6; ++k) {
      const Vec6 h = kDiffStep * Vec6::Unit(k);
      const Vec6 d = (log_se3(exp_se3(x + h) * inv) - log_se3(exp_se3(x - h) * inv)) / (2 * kDiffStep);
      EXPECT_LT((d - Jl.col(k)).norm(), kDiffTolerance * std::max(1.0, x.norm())) << x.transpose();
    }
  }
}

TEST(Lie, Se3LeftJacobianEqualsSeries) {
  // Jl(x) = sum_k ad(x)^k / (k+1)!, the definition, against Barfoot's closed form.
  for (const Vec6& x : twist_samples()) {
    const Mat6 A = ad(x);
    Mat6 term = Mat6::Identity(), sum = Mat6::Identity();
    for (int k = 1; k < 60; ++k) {
      term = term * A / (k + 1);
      sum += term;
    }
    EXPECT_LT((left_jacobian_se3(x) - sum).norm(), 1e-13 * std::max(1.0, x.norm())) << x.transpose();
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
