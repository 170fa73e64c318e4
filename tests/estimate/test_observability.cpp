// Observability indices and parameter covariance (identifiability in
// result.json): hand-computed small cases, and the identification's own
// figures against a covariance built independently from the stacked Jacobian.
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/observability.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>

namespace poecal {
namespace {

using test::builtin;
using ::testing::HasSubstr;

/// Jacobi SVD of a 2x2 is exact to a few ulps of the largest entry.
constexpr double kExact = 1e-14;

TEST(Observability, HandComputedTwoByTwo) {
  // Columns (1, 0) and (1, 1): scaled, B^T B = [[1, s], [s, 1]] with s = 1/sqrt(2),
  // eigenvalues 1 +- s, so the singular values are sqrt(1 +- s).
  Eigen::Matrix2d A;
  A << 1, 1, 0, 1;
  const double s = 1 / std::sqrt(2.0);
  const Observability o = observability(A, 4, 1e-10);
  ASSERT_EQ(o.singular_values.size(), 2);
  EXPECT_NEAR(o.singular_values[0], std::sqrt(1 + s), kExact);
  EXPECT_NEAR(o.singular_values[1], std::sqrt(1 - s), kExact);
  EXPECT_EQ(o.rank, 2);
  EXPECT_NEAR(o.condition_number, std::sqrt((1 + s) / (1 - s)), 1e-13);
  // det(B^T B) = 1 - s^2 = 1/2; O1 = det^(1/4) / sqrt(m) with m = 4 poses.
  EXPECT_NEAR(o.log_det, std::log(0.5), kExact);
  EXPECT_NEAR(o.o1, std::pow(0.5, 0.25) / 2, kExact);
  EXPECT_NEAR(o.o5, (1 - s) / std::sqrt(1 + s), kExact);
}

TEST(Observability, DoesNotDependOnParameterUnits) {
  Random rng(3);
  Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(12, 4, [&] { return rng.uniform(-1, 1); });
  const Observability a = observability(A, 2, 1e-10);
  const Eigen::Vector4d units(1e3, 1e-3, 1, 7);
  const Observability b = observability(A * units.asDiagonal(), 2, 1e-10);
  EXPECT_LT((a.singular_values - b.singular_values).norm(), 1e-13);
  EXPECT_NEAR(a.o1, b.o1, 1e-14);
  EXPECT_NEAR(a.o5, b.o5, 1e-14);
}

TEST(Observability, SingularJacobian) {
  Eigen::Matrix2d A;
  A << 1, 2, 1, 2;
  const Observability o = observability(A, 1, 1e-10);
  EXPECT_EQ(o.rank, 1);
  EXPECT_TRUE(std::isinf(o.condition_number));
  EXPECT_TRUE(std::isinf(o.log_det) && o.log_det < 0);
  EXPECT_EQ(o.o1, 0.0);
  EXPECT_NEAR(o.singular_values[0], std::sqrt(2.0), kExact);  // two equal unit columns
}

TEST(ParameterCovariance, HandComputedTwoByTwo) {
  // A^T A = [[1, 1], [1, 2]], inverse [[2, -1], [-1, 1]].
  Eigen::Matrix2d A;
  A << 1, 1, 0, 1;
  const ParameterCovariance c = parameter_covariance(A, 1e-10);
  EXPECT_NEAR(c.standard_deviations[0], std::sqrt(2.0), kExact);
  EXPECT_NEAR(c.standard_deviations[1], 1.0, kExact);
  EXPECT_NEAR(c.correlation(0, 1), -1 / std::sqrt(2.0), kExact);
  EXPECT_NEAR(c.correlation(1, 0), -1 / std::sqrt(2.0), kExact);
  EXPECT_NEAR(c.correlation(0, 0), 1.0, kExact);
}

TEST(ParameterCovariance, RankDeficientUsesThePseudoInverse) {
  // A^T A = [[2, 2], [2, 2]], pseudo-inverse [[1, 1], [1, 1]] / 8.
  Eigen::Matrix2d A;
  A << 1, 1, 1, 1;
  const ParameterCovariance c = parameter_covariance(A, 1e-10);
  EXPECT_NEAR(c.standard_deviations[0], std::sqrt(1 / 8.0), kExact);
  EXPECT_NEAR(c.correlation(0, 1), 1.0, kExact);
}

TEST(StrongCorrelations, AboveThresholdStrongestFirst) {
  Eigen::Matrix3d rho;
  rho << 1, 0.96, -0.99, 0.96, 1, 0.5, -0.99, 0.5, 1;
  const std::vector<Correlation> c = strong_correlations(rho, 0.95);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].i, 0);
  EXPECT_EQ(c[0].j, 2);
  EXPECT_EQ(c[0].rho, -0.99);
  EXPECT_EQ(c[1].j, 1);
}

/// Pose data of ur5 whose joint 5 stays within 0.01 rad of 0.7: full rank,
/// but its parameters and their neighbours' are nearly confounded.
MeasurementSet joint5_nearly_locked(const Model& nominal, int poses) {
  Random rng(5);
  Eigen::MatrixXd q = random_joints(nominal, poses, rng);
  for (Eigen::Index k = 0; k < q.cols(); ++k) q(4, k) = 0.7 + rng.normal(0.01);
  return simulate_measurements(perturbed_robot(nominal, 6), q, MeasurementKind::pose, {}, rng, "cal.csv");
}

TEST(IdentificationCovariance, MatchesTheStackedJacobian) {
  const Model nominal = builtin("ur5");
  const MinimalModel model(nominal);
  const MeasurementSet cal = joint5_nearly_locked(nominal, 40);
  IdentificationOptions options;
  options.sigma = NoiseSigma{1e-4, 1e-3};
  const IdentificationResult r = identify(model, cal, options);
  const Identifiability& id = r.identifiability;

  // Independently: J^T Sigma^-1 J of the split rows [p_meas - p; dw], inverted by Cholesky.
  const int n = model.parameter_count();
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(n, n);
  PoseJacobian J(6, n);
  for (Eigen::Index k = 0; k < cal.joints.cols(); ++k) {
    const SE3 f = model.identification_jacobian(cal.joints.col(k), r.eta, J);
    const Eigen::MatrixXd Jp = (J.bottomRows(3) - hat(f.p) * J.topRows(3)) / options.sigma->position;
    const Eigen::MatrixXd Jw = J.topRows(3) / options.sigma->orientation;
    info += Jp.transpose() * Jp + Jw.transpose() * Jw;
  }
  const Eigen::MatrixXd C = info.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  ASSERT_EQ(id.standard_deviations.size(), n);
  for (int j = 0; j < n; ++j)
    EXPECT_NEAR(id.standard_deviations[j], std::sqrt(C(j, j)), 1e-6 * std::sqrt(C(j, j))) << model.parameter_label(j);

  int strong = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) strong += std::abs(C(i, j) / std::sqrt(C(i, i) * C(j, j))) > kStrongCorrelation;
  EXPECT_GT(strong, 0);
  ASSERT_EQ(static_cast<int>(id.correlations.size()), strong);
  for (const Correlation& c : id.correlations) {
    EXPECT_NEAR(c.rho, C(c.i, c.j) / std::sqrt(C(c.i, c.i) * C(c.j, c.j)), 1e-6);
    EXPECT_LT(c.i, c.j);
  }
  EXPECT_EQ(id.scaled.rank, n);
  EXPECT_GT(id.scaled.o1, 0);
  EXPECT_LT(id.scaled.condition_number, id.condition_number);  // scaling removes the unit spread
}

TEST(IdentificationHint, NamesTheJointsToMove) {
  const MinimalModel model(builtin("ur5"));
  UnidentifiableCombination u;
  u.terms = {{model.parameter_count() - 3, 0.7}, {22, -0.7}};  // tool t_x and a joint 6 parameter
  HintGeometry narrow;
  narrow.joint_span.assign(6, {-0.3, 0.3});
  const std::string hint = unidentifiable_hint(model, u, narrow);
  EXPECT_THAT(hint, HasSubstr("move joint 6 over a wider range"));
  EXPECT_THAT(hint, HasSubstr("tool orientation"));
  u.terms = {{0, 0.7}, {5, 0.7}};
  EXPECT_THAT(unidentifiable_hint(model, u, narrow), HasSubstr("move joints 1, 2 over"));
}

TEST(IdentificationHint, IsCheckedAgainstTheGeometryItBlames) {
  const MinimalModel model(builtin("ur5"));
  UnidentifiableCombination u;
  u.terms = {{model.parameter_count() - 3, 0.7}, {22, -0.7}};
  HintGeometry wide;
  wide.joint_span.assign(6, {-M_PI, M_PI});
  // joint 6 already spans -pi..pi: more range is not the cure
  EXPECT_THAT(unidentifiable_hint(model, u, wide), testing::Not(HasSubstr("wider range")));
  EXPECT_THAT(unidentifiable_hint(model, u, wide), HasSubstr("joint 6 already spans a wide range"));
  // the measured point on joint 6's axis is the cause, and a point off the axis the fix
  wide.point_axis_distance = 1e-5;
  const std::string on_axis = unidentifiable_hint(model, u, wide);
  EXPECT_THAT(on_axis, HasSubstr("the measured point lies on joint 6's axis (0.01 mm from it)"));
  EXPECT_THAT(on_axis, HasSubstr("measure a point off the axis"));
  EXPECT_THAT(on_axis, testing::Not(HasSubstr("already spans")));
  wide.point_axis_distance = 0.05;  // 50 mm off: not the cause
  EXPECT_THAT(unidentifiable_hint(model, u, wide), testing::Not(HasSubstr("lies on")));
}

}  // namespace
}  // namespace poecal
