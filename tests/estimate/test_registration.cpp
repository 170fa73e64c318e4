// Registration of the measurement and tool frames: exact recovery from
// noise-free data of every kind, stationarity of the Gauss-Newton result
// against central differences of its cost, and the defects.
#include "poecal/estimate/registration.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace poecal {
using pipeline::parse_noise;
namespace {

using test::pose_distance;
using ::testing::HasSubstr;

/// The brief's bar for noise-free recovery.
constexpr double kRecovery = 1e-9;

/// A measurement frame metres away and turned arbitrarily; a tool frame
/// decimetres from the flange.
Registration random_truth(Random& rng) {
  Registration r;
  r.base = exp_se3(test::random_twist(rng, 3.0, 2.0));
  r.tool = exp_se3(test::random_twist(rng, 3.0, 0.15));
  return r;
}

MeasurementSet simulated(const Model& nominal, const Registration& truth, MeasurementKind kind, const char* noise,
                         int poses, std::uint64_t seed) {
  Random rng(seed);
  return simulate_measurements(registered_model(nominal, truth), random_joints(nominal, poses, rng), kind,
                               parse_noise(noise), rng, "data.csv");
}

TEST(Registration, RegisteredModelIsBaseTimesNominalTimesTool) {
  Random rng(5);
  const Model nominal = test::builtin("kr500");
  const Registration truth = random_truth(rng);
  const Model m = registered_model(nominal, truth);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    EXPECT_LT(pose_distance(forward_kinematics(m, q), truth.base * forward_kinematics(nominal, q) * truth.tool), 1e-12);
  }
}

class RegistrationKinds : public ::testing::TestWithParam<MeasurementKind> {};

TEST_P(RegistrationKinds, RecoversBaseAndToolFromNoiseFreeData) {
  const MeasurementKind kind = GetParam();
  for (const char* robot : {"ur5", "kr500"}) {
    Random rng(17);
    const Model nominal = test::builtin(robot);
    const Registration truth = random_truth(rng);
    const MeasurementSet data = simulated(nominal, truth, kind, "none", 30, 3);
    const Registration r = register_frames(nominal, data);
    EXPECT_TRUE(r.converged) << robot;
    EXPECT_LT(pose_distance(r.base, truth.base), kRecovery) << robot;
    if (kind == MeasurementKind::point) {
      EXPECT_LT((r.tool.p - truth.tool.p).norm(), kRecovery) << robot;
    } else {
      EXPECT_LT(pose_distance(r.tool, truth.tool), kRecovery) << robot;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, RegistrationKinds,
                         ::testing::Values(MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point),
                         [](const auto& info) { return std::string(kind_name(info.param)); });

/// The cost after perturbing the base on the left by d[0..5] and the tool on
/// the right by d[6..11] (point data: moving the tool point by d[6..8]).
double perturbed_cost(const Model& nominal, const MeasurementSet& data, Registration r, const Eigen::VectorXd& d) {
  r.base = exp_se3(Vec6(d.head<6>())) * r.base;
  if (data.kind == MeasurementKind::point) r.tool.p += d.segment<3>(6);
  else r.tool = r.tool * exp_se3(Vec6(d.tail<6>()));
  return registration_cost(nominal, data, r);
}

TEST_P(RegistrationKinds, NoisyResultIsAStationaryPointOfTheCost) {
  const MeasurementKind kind = GetParam();
  Random rng(23);
  const Model nominal = test::builtin("ur5");
  const Registration truth = random_truth(rng);
  const MeasurementSet data = simulated(nominal, truth, kind, "gauss:1e-3,2e-3", 40, 9);
  const Registration r = register_frames(nominal, data);
  const double cost = registration_cost(nominal, data, r);
  const int n = kind == MeasurementKind::point ? 9 : 12;
  // A step h shifts the cost by about C'' h^2 = O(poses h^2); the central
  // difference of the gradient errs by O(poses h^2) too: 4e-8 at h = 1e-5,
  // while the gradient at a point 1e-6 off the minimum is about 1e-4.
  constexpr double h = 1e-5, tolerance = 1e-6;
  const auto f = [&](const Eigen::VectorXd& d) { return perturbed_cost(nominal, data, r, d); };
  // The gradient is zero: the checker's error is |dC/dd_i|.
  const JacobianCheck c = check_jacobian(f, Eigen::VectorXd::Zero(n), Eigen::RowVectorXd::Zero(n), h);
  EXPECT_LT(c.max_absolute_error, tolerance) << "cost " << cost << ": " << c.summary();
  for (int i = 0; i < n; ++i)
    EXPECT_GT(perturbed_cost(nominal, data, r, Eigen::VectorXd::Unit(n, i) * 1e-4), cost) << "coordinate " << i;
}

TEST(Registration, PosesThatAreAllTheSameDetermineNothing) {
  const Model nominal = test::builtin("ur5");
  Random rng(2);
  MeasurementSet data = simulated(nominal, random_truth(rng), MeasurementKind::pose, "none", 20, 4);
  for (std::size_t k = 0; k < data.size(); ++k) {
    data.joints.col(static_cast<Eigen::Index>(k)) = data.joints.col(0);
    data.poses[k] = data.poses[0];
  }
  try {
    register_frames(nominal, data);
    FAIL() << "no NotIdentifiableError";
  } catch (const NotIdentifiableError& e) {
    EXPECT_THAT(e.what(), HasSubstr("data.csv: registration: the 20 poses do not determine the frame orientations"));
  }
}

TEST(Registration, ScaraTurnsAboutOneAxisOnly) {
  // R_X Rz(t) R_Y = (R_X Rz(a)) Rz(t) (Rz(-a) R_Y) for every a: AX = YB has no unique solution.
  Random rng(2);
  const Model nominal = test::builtin("scara");
  const MeasurementSet data = simulated(nominal, random_truth(rng), MeasurementKind::pose, "none", 30, 4);
  EXPECT_THROW(register_frames(nominal, data), NotIdentifiableError);
}

TEST(Registration, NeededBeyondTenMillimetresOrTenMilliradiansRms) {
  SetStatistics s;
  s.position.rms = 9e-3;
  EXPECT_FALSE(needs_registration(s));
  s.position.rms = 11e-3;
  EXPECT_TRUE(needs_registration(s));
  s.position.rms = 1e-3;
  s.orientation = ErrorSummary{0, 0, 11e-3};
  EXPECT_TRUE(needs_registration(s));
  s.orientation->rms = 9e-3;
  EXPECT_FALSE(needs_registration(s));
}

TEST(Registration, CalibrationStartsFromTheRegisteredModel) {
  Random rng(31);
  const Model nominal = test::builtin("ur5");
  const Registration truth = random_truth(rng);
  // a robot with kinematic errors, seen from elsewhere
  const Model actual = perturbed_robot(nominal, 4);
  const MeasurementSet cal = simulated(actual, truth, MeasurementKind::pose, "none", 30, 5);
  const MeasurementSet ver = simulated(actual, truth, MeasurementKind::point, "none", 10, 6);
  const CalibrationResult r = calibrate_registered(nominal, cal, &ver, {}, RegistrationMode::automatic);
  ASSERT_TRUE(r.registration);
  EXPECT_FALSE(r.registration->requested);
  EXPECT_GT(r.registration->calibration_unregistered.position.rms, 0.1);
  EXPECT_GT(r.registration->verification_unregistered->position.rms, 0.1);
  // registration leaves millimetres (the kinematic errors), calibration nothing
  EXPECT_LT(r.calibration.before_stats.position.rms, 0.02);
  EXPECT_GT(r.calibration.before_stats.position.rms, 1e-4);
  EXPECT_LT(r.verification->before_stats.position.rms, 0.02);
  EXPECT_LT(r.verification->after_stats.position.rms, kRecovery);
  EXPECT_LT(r.calibration.after_stats.position.rms, kRecovery);
  // the same robot measured in its own base frame: millimetres off, no registration
  const MeasurementSet own = simulated(actual, Registration{}, MeasurementKind::pose, "none", 30, 5);
  EXPECT_FALSE(calibrate_registered(nominal, own, nullptr, {}, RegistrationMode::automatic).registration);
  EXPECT_TRUE(calibrate_registered(nominal, own, nullptr, {}, RegistrationMode::always).registration->requested);
}

}  // namespace
}  // namespace poecal
