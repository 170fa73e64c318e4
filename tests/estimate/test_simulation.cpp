// Simulated robots and measurements (the paper's simulation protocol).
#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistics.hpp"
#include "poecal/pipeline/option_values.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace poecal {
using pipeline::parse_noise;
namespace {

using test::builtin;
using ::testing::HasSubstr;

TEST(Random, SameSeedSameSequenceAndSaneMoments) {
  Random a(5), b(5), c(6);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Random rng(1);
  const int n = 200000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    lo = std::min(lo, u), hi = std::max(hi, u);
    const double z = rng.normal();
    sum += z, sum2 += z * z;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Standard errors of the mean and variance of n normals: 1/sqrt(n), sqrt(2/n).
  EXPECT_NEAR(sum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5 * std::sqrt(2.0 / n));
}

TEST(Noise, ParsesEverySpec) {
  EXPECT_EQ(parse_noise("none").type, NoiseModel::Type::none);
  const NoiseModel u = parse_noise("uniform:1e-4,0.001");
  EXPECT_EQ(u.type, NoiseModel::Type::uniform);
  EXPECT_EQ(u.position, 1e-4);
  EXPECT_EQ(u.orientation, 0.001);
  const NoiseModel g = parse_noise("gauss:0.0005,0.005");
  EXPECT_EQ(g.type, NoiseModel::Type::gauss);
  EXPECT_EQ(g.orientation, 0.005);
  const NoiseModel s = parse_noise("smr:2.5e-5");
  EXPECT_EQ(s.type, NoiseModel::Type::smr);
  EXPECT_EQ(s.position, 2.5e-5);
}

TEST(Noise, RejectsBadSpecsByName) {
  for (const char* bad : {"", "gauss", "gauss:1", "gauss:1,2,3", "uniform:a,b", "smr:-1", "smr:nan", "laser:1",
                          "gauss:1,", "smr:1,2", "gauss:1e400,1"}) {
    try {
      parse_noise(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(fmt::format("--noise: invalid noise '{}'", bad)));
      EXPECT_THAT(e.what(), HasSubstr("expected none, uniform:A,B, gauss:SP,SR or smr:S"));
    }
  }
}

double max_pose_difference(const Model& a, const Model& b, int poses) {
  Random rng(3);
  double worst = 0;
  for (int i = 0; i < poses; ++i) {
    const Eigen::VectorXd q = test::random_joint_vector(a, rng);
    worst = std::max(worst, (forward_kinematics(a, q).p - forward_kinematics(b, q).p).norm());
  }
  return worst;
}

TEST(PerturbedRobot, IsSeededAndMillimetresAway) {
  for (const std::string& name : builtin_robot_names()) {
    const Model nominal = builtin(name);
    const Model a = perturbed_robot(nominal, 11), b = perturbed_robot(nominal, 11), c = perturbed_robot(nominal, 12);
    EXPECT_EQ(max_pose_difference(a, b, 20), 0.0) << name;
    EXPECT_GT(max_pose_difference(a, c, 20), 1e-4) << name;
    // About 1 mm per length and 1 mrad per angle over a dozen parameters: millimetres, not centimetres.
    const double d = max_pose_difference(nominal, a, 50);
    EXPECT_GT(d, 5e-4) << name;
    EXPECT_LT(d, 5e-2) << name;
    ASSERT_TRUE(a.dh.has_value());  // DH robots are perturbed in their DH table
  }
}

TEST(PerturbedRobot, PoeModelsAreMovedAxisByAxis) {
  Model poe = builtin("kr500");
  poe.dh.reset();
  const Model a = perturbed_robot(poe, 4);
  EXPECT_FALSE(a.dh.has_value());
  for (std::size_t i = 0; i < poe.joints.size(); ++i) {
    const Vec3 w0 = poe.joints[i].twist.head<3>(), w1 = a.joints[i].twist.head<3>();
    EXPECT_NEAR(w1.norm(), 1.0, 1e-15);
    EXPECT_GT((w1 - w0).norm(), 1e-6);
    EXPECT_LT((w1 - w0).norm(), 1e-2);
  }
  const double d = max_pose_difference(poe, a, 50);
  EXPECT_GT(d, 5e-4);
  EXPECT_LT(d, 5e-2);
}

TEST(RandomJoints, StayWithinLimits) {
  const Model scara = builtin("scara");
  Random rng(2);
  const Eigen::MatrixXd q = random_joints(scara, 500, rng);
  for (Eigen::Index k = 0; k < q.cols(); ++k)
    for (int i = 0; i < scara.dof(); ++i) {
      EXPECT_GE(q(i, k), scara.joints[static_cast<std::size_t>(i)].limits.lower);
      EXPECT_LE(q(i, k), scara.joints[static_cast<std::size_t>(i)].limits.upper);
    }
}

TEST(SimulateMeasurements, NoiseFreeDataIsTheActualKinematics) {
  const Model actual = perturbed_robot(builtin("ur5"), 1);
  Random rng(1);
  const Eigen::MatrixXd q = random_joints(actual, 30, rng);
  for (MeasurementKind kind : {MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point}) {
    const MeasurementSet set = simulate_measurements(actual, q, kind, {}, rng, "sim.csv");
    ASSERT_EQ(set.size(), 30u);
    const PoseErrors e = pose_errors(actual, set);
    EXPECT_LT(summarize(e.position).max, 1e-15);
    if (kind != MeasurementKind::point) {
      EXPECT_LT(summarize(e.orientation).max, 1e-14);
    }
    if (kind == MeasurementKind::smr3) {
      ASSERT_EQ(set.smr.size(), 30u);
      const SE3 f = forward_kinematics(actual, q.col(0));
      for (std::size_t i = 0; i < 3; ++i) EXPECT_LT((set.smr[0][i] - f * simulated_smr_layout()[i]).norm(), 1e-15);
    }
  }
}

TEST(SimulateMeasurements, GaussianNoiseHasTheGivenSigmas) {
  const Model actual = builtin("kr500");
  Random rng(7);
  const int n = 4000;
  const Eigen::MatrixXd q = random_joints(actual, n, rng);
  const MeasurementSet set =
      simulate_measurements(actual, q, MeasurementKind::pose, parse_noise("gauss:5e-4,5e-3"), rng, "g.csv");
  double sp = 0, sr = 0;
  for (int k = 0; k < n; ++k) {
    const SE3 f = forward_kinematics(actual, q.col(k));
    sp += (set.poses[static_cast<std::size_t>(k)].p - f.p).squaredNorm();
    sr += log_so3(set.poses[static_cast<std::size_t>(k)].R * f.R.transpose()).squaredNorm();
  }
  // 3n squared normals: relative standard error of the variance sqrt(2 / 3n) = 1.3%.
  EXPECT_NEAR(std::sqrt(sp / (3 * n)), 5e-4, 5e-4 * 0.03);
  EXPECT_NEAR(std::sqrt(sr / (3 * n)), 5e-3, 5e-3 * 0.03);
}

TEST(SimulateMeasurements, UniformNoiseStaysInItsBox) {
  const Model actual = builtin("ur5");
  Random rng(8);
  const Eigen::MatrixXd q = random_joints(actual, 500, rng);
  const MeasurementSet set =
      simulate_measurements(actual, q, MeasurementKind::point, parse_noise("uniform:1e-4,1e-3"), rng, "u.csv");
  double widest = 0;
  for (Eigen::Index k = 0; k < q.cols(); ++k)
    widest = std::max(widest, (set.poses[static_cast<std::size_t>(k)].p - forward_kinematics(actual, q.col(k)).p)
                                  .lpNorm<Eigen::Infinity>());
  EXPECT_LE(widest, 1e-4);
  EXPECT_GT(widest, 0.9e-4);
}

}  // namespace
}  // namespace poecal
