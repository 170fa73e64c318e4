// Where links are (each model's own exponentials) and models magnified: link
// placements, the built-in robots' flanges, magnified deviations.
#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/magnify.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/io/model_file.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

namespace poecal {
namespace {

constexpr double kTolerance = 1e-12;
const std::filesystem::path kDemoActual = std::filesystem::path(POECAL_SOURCE_DIR) / "assets/demo/ur5_actual.json";

Eigen::VectorXd random_q(const Model& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::VectorXd q(m.dof());
  for (int i = 0; i < m.dof(); ++i)
    q[i] = m.joints[static_cast<std::size_t>(i)].type == JointType::revolute ? u(rng) : 0.1 * (u(rng) + 1.5);
  return q;
}

double pose_difference(const SE3& a, const SE3& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

class BuiltinFlange : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinFlange, FollowsTheToolFrame) {
  // The last link's mesh is authored in the tool frame (the DH tool is the
  // identity), so its placement is f(q) at every q.
  const Model m = *builtin_robot(GetParam());
  const LinkVisual& flange = m.visuals.back();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q = random_q(m, seed);
    EXPECT_LT(pose_difference(link_placements(m, q).back() * flange.origin, forward_kinematics(m, q)), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinematics, BuiltinFlange, ::testing::ValuesIn(builtin_robot_names()));

TEST(Kinematics, LinkPlacementsAreTheProductsOfTheFirstIExponentials) {
  const Model m = *builtin_robot("kr500");
  const Eigen::VectorXd q = random_q(m, 3);
  const std::vector<SE3> motions = link_placements(m, q);
  ASSERT_EQ(motions.size(), 7u);
  EXPECT_LT(pose_difference(motions[0], SE3::identity()), kTolerance);
  SE3 product;
  for (int i = 0; i < m.dof(); ++i) {
    product = product * joint_exp(m.joints[static_cast<std::size_t>(i)], q[i]);
    EXPECT_LT(pose_difference(motions[static_cast<std::size_t>(i + 1)], product), kTolerance);
  }
  EXPECT_LT(pose_difference(motions.back() * m.home, forward_kinematics(m, q)), kTolerance);
}

TEST(Kinematics, LinkPlacementsNeedOneValuePerJoint) {
  const Model m = *builtin_robot("ur5");
  EXPECT_THROW(link_placements(m, Eigen::VectorXd::Zero(5)), InputError);
}

TEST(Magnify, ZeroIsTheNominalAndOneTheModel) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual.string());
  const Eigen::VectorXd q = random_q(nominal, 4);
  EXPECT_LT(pose_difference(forward_kinematics(magnified_model(nominal, actual, 0), q), forward_kinematics(nominal, q)),
            1e-12);
  EXPECT_LT(pose_difference(forward_kinematics(magnified_model(nominal, actual, 1), q), forward_kinematics(actual, q)),
            1e-12);
}

TEST(Magnify, DeviationGrowsByTheFactor) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual.string());
  const Eigen::VectorXd q = random_q(nominal, 5);
  const Vec3 p_nom = forward_kinematics(nominal, q).p;
  const double d1 = (forward_kinematics(actual, q).p - p_nom).norm();
  const double d10 = (forward_kinematics(magnified_model(nominal, actual, 10), q).p - p_nom).norm();
  // first order in the error; the mm-sized errors make the second order ~1%
  EXPECT_NEAR(d10 / d1, 10.0, 0.5);
}

TEST(Magnify, MagnifiedModelKeepsRevoluteAxesPure) {
  const Model nominal = *builtin_robot("kr500");
  const MinimalModel minimal(nominal);
  const Model actual = minimal.actual_model(Eigen::VectorXd::Constant(minimal.parameter_count(), 1e-3), "actual");
  const Model m = magnified_model(nominal, actual, 20);
  for (const Joint& j : m.joints) {
    EXPECT_NEAR(j.twist.head<3>().norm(), 1.0, kTolerance);
    EXPECT_NEAR(j.twist.head<3>().dot(j.twist.tail<3>()), 0.0, kTolerance);
  }
}

TEST(Magnify, MinimalModelScalesEta) {
  const Model nominal = *builtin_robot("scara");
  const MinimalModel minimal(nominal);
  const Eigen::VectorXd eta = Eigen::VectorXd::LinSpaced(minimal.parameter_count(), -1e-3, 1e-3);
  const Model m = magnified_minimal_model(nominal, eta, 7);
  const Eigen::VectorXd q = random_q(nominal, 6);
  EXPECT_LT(pose_difference(forward_kinematics(m, q), minimal.forward_kinematics(q, 7 * eta)), 1e-12);
  EXPECT_EQ(m.visuals.size(), nominal.visuals.size());
}

TEST(Magnify, MeasuredPoseDeviationIsScaled) {
  const SE3 nominal{exp_so3(Vec3(0.1, 0.2, 0.3)), Vec3(1, 2, 3)};
  const SE3 measured = SE3{exp_so3(Vec3(0.001, 0, 0)), Vec3(0.002, 0, 0)} * nominal;
  EXPECT_LT(pose_difference(magnified_pose(nominal, measured, 1), measured), kTolerance);
  EXPECT_NEAR((magnified_pose(nominal, measured, 3).p - nominal.p).norm(), 3 * (measured.p - nominal.p).norm(), 1e-4);
}

TEST(Magnify, SuggestedFactorIsRoundAndMakesTheDeviationVisible) {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual.string());
  const Eigen::VectorXd q = random_q(nominal, 7);
  const std::array<const Model*, 1> models{&actual};
  const double k = suggested_magnification(nominal, models, q);
  const double mantissa = k / std::pow(10.0, std::floor(std::log10(k)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9) << k;
  const double deviation =
      (forward_kinematics(magnified_model(nominal, actual, k), q).p - forward_kinematics(nominal, q).p).norm();
  EXPECT_GT(deviation, 0.01);  // centimetres on a metre-sized robot
  const std::array<const Model*, 1> same{&nominal};
  EXPECT_EQ(suggested_magnification(nominal, same, q), 1.0);
}

}  // namespace
}  // namespace poecal
