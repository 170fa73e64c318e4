// The baselines of docs/method.md (cm2, cm3, cm4, dh): Jacobians against central
// differences of their own updates, and noise-free completeness.
#include "baseline_models.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>
#include <tuple>

namespace poecal {
namespace {

using test::builtin;
using test::NoiseFreeCase;
using test::Scenario;
using test::simulate;
using ::testing::HasSubstr;

using test::kNoiseFreeError;

const Method kBaselines[] = {Method::cm2, Method::cm3, Method::cm4, Method::dh};

using JacobianCase = std::tuple<std::string, Method>;
class BaselineJacobian : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(BaselineJacobian, MatchesCentralDifferencesOfItsUpdate) {
  const auto& [robot, method] = GetParam();
  const Model nominal = builtin(robot);
  const MinimalModel model(nominal);
  std::unique_ptr<detail::BaselineModel> m = detail::make_baseline(method, model);
  const int n = m->parameter_count();
  Random rng(17);
  // Away from the nominal geometry, where the bases of cm2 are rebuilt.
  Eigen::VectorXd d(n);
  for (int k = 0; k < n; ++k) d[k] = rng.normal(1e-2);
  m->update(d);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    PoseJacobian J(6, n);
    const SE3 f = m->jacobian(q, J);
    PoseJacobian scratch(6, n);
    // The pose after the update d: f(d) = exp(hat(J d)) f(0) to first order.
    const auto updated = [&](const Eigen::VectorXd& step) {
      std::unique_ptr<detail::BaselineModel> moved = m->clone();
      moved->update(step);
      return moved->jacobian(q, scratch);
    };
    const JacobianCheck c = check_pose_jacobian(updated, Eigen::VectorXd::Zero(n), J);
    EXPECT_LT(c.max_absolute_error, kCentralDifferenceTolerance) << c.summary();
    // The update by zero is the model itself, to the rounding of a 3 m arm.
    EXPECT_LT(test::pose_distance(updated(Eigen::VectorXd::Zero(n)), f), 100 * test::kEps);
  }
}

TEST_P(BaselineJacobian, PoeModelIsTheSameKinematics) {
  const auto& [robot, method] = GetParam();
  const Model nominal = builtin(robot);
  const MinimalModel model(nominal);
  std::unique_ptr<detail::BaselineModel> m = detail::make_baseline(method, model);
  Random rng(5);
  Eigen::VectorXd d(m->parameter_count());
  for (int k = 0; k < d.size(); ++k) d[k] = rng.normal(1e-2);
  m->update(d);
  const Model poe = m->poe_model();
  const Model minimal = model.actual_model(*model.eta_of(poe), "round trip");
  PoseJacobian J(6, m->parameter_count());
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    const SE3 f = m->jacobian(q, J);
    EXPECT_LT(test::pose_distance(forward_kinematics(poe, q), f), 1e-12);
    EXPECT_LT(test::pose_distance(forward_kinematics(minimal, q), f), 1e-12);
  }
}

std::string jacobian_name(const ::testing::TestParamInfo<JacobianCase>& info) {
  return fmt::format("{}_{}", std::get<0>(info.param), method_name(std::get<1>(info.param)));
}

INSTANTIATE_TEST_SUITE_P(AllRobots, BaselineJacobian,
                         ::testing::Combine(::testing::Values("ur5", "kr500", "scara"),
                                            ::testing::ValuesIn(kBaselines)),
                         jacobian_name);

class BaselineNoiseFree : public ::testing::TestWithParam<NoiseFreeCase> {};

TEST_P(BaselineNoiseFree, CalibratesToMachinePrecision) {
  const auto& [robot, kind, method] = GetParam();
  const CalibrationResult r = test::calibrate_noise_free(GetParam());
  const IdentificationResult& id = r.identification;
  ASSERT_TRUE(id.own_jacobian);
  RecordProperty("own_jacobian", fmt::format("rank {} of {}, condition {:.3g}", id.own_jacobian->rank,
                                             id.own_jacobian->parameters, id.own_jacobian->condition_number));
  EXPECT_TRUE(id.converged) << stop_reason_name(id.stop_reason);
  EXPECT_LT(r.verification->after_stats.position.max, kNoiseFreeError);
  if (kind != MeasurementKind::point) {
    EXPECT_LT(r.verification->after_stats.orientation->max, kNoiseFreeError);
  }
  // Without the tool's orientation DH's Jacobian loses rank (27 of 38 columns
  // on ur5, 27 of 37 on kr500, 17 of 31 on scara); it still converges, since
  // the damping starts below the one that worked last (it crept to 2.6e-6 m
  // on kr500 in 20 iterations when each update began again at 1e-4).
  if (method == Method::dh && kind == MeasurementKind::point) return;
  // The redundant models keep their redundancy to the end; the others are full rank.
  const int minimal = static_cast<int>(id.identified.size());
  EXPECT_EQ(id.own_jacobian->rank, minimal);
  if (method == Method::cm2 || method == Method::cm4) {
    EXPECT_EQ(id.own_jacobian->parameters, kind == MeasurementKind::point ? minimal + 3 : minimal);
  }
  EXPECT_GT(r.verification->before_stats.position.max, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(AllRobotsKinds, BaselineNoiseFree,
                         ::testing::Combine(::testing::Values("ur5", "kr500", "scara"),
                                            ::testing::Values(MeasurementKind::pose, MeasurementKind::smr3,
                                                              MeasurementKind::point),
                                            ::testing::ValuesIn(kBaselines)),
                         test::noise_free_name);

TEST(Baselines, DhNeedsADhTable) {
  Model nominal = builtin("ur5");
  nominal.dh.reset();
  const Scenario s = simulate(builtin("ur5"), MeasurementKind::pose, {}, 3);
  IdentificationOptions options;
  options.method = Method::dh;
  try {
    identify(MinimalModel(nominal), s.calibration, options);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("method dh needs a robot with a DH table; ur5 is given by its joint twists only"));
  }
}

}  // namespace
}  // namespace poecal
