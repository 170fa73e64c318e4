// Outliers: the rule on errors of known distribution, and every method's
// result lists a corrupted pose with its line; residuals far above the noise
// are warned of.
#include "poecal/estimate/outliers.hpp"

#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace poecal {
namespace outliers_test {

using ::testing::HasSubstr;

/// |e| of three Gaussian components of deviation `sigma`, for `poses` poses.
std::vector<double> chi3(std::mt19937_64& rng, int poses, double sigma) {
  std::normal_distribution<double> n(0, sigma);
  std::vector<double> e;
  for (int k = 0; k < poses; ++k)
    e.push_back(std::sqrt(std::pow(n(rng), 2) + std::pow(n(rng), 2) + std::pow(n(rng), 2)));
  return e;
}

TEST(Outliers, GaussianErrorsHaveFewAndACorruptedPoseIsFound) {
  std::mt19937_64 rng(5);
  std::size_t listed = 0, poses = 0;
  for (int trial = 0; trial < 200; ++trial) {
    PoseErrors e{chi3(rng, 50, 1e-4), chi3(rng, 50, 1e-3)};
    listed += find_outliers(e, {}).size();
    poses += 50;
  }
  // 0.001 per pose and kind: about 20 of 10000 poses.
  EXPECT_LT(static_cast<double>(listed) / static_cast<double>(poses), 0.004);

  PoseErrors e{chi3(rng, 50, 1e-4), chi3(rng, 50, 1e-3)};
  e.position[7] = 2e-3;  // 20 sigmas
  std::vector<std::size_t> lines(50);
  for (std::size_t k = 0; k < lines.size(); ++k) lines[k] = k + 2;
  const std::vector<Outlier> o = find_outliers(e, lines);
  ASSERT_FALSE(o.empty());
  EXPECT_EQ(o.front().index, 7u);
  EXPECT_EQ(o.front().line, 9u);
  EXPECT_GT(o.front().scales, 10);
  EXPECT_LT(o.front().weight, outlier_weight());
  EXPECT_NEAR(outlier_weight(), 0.4037, 1e-4);
}

TEST(Outliers, NoiseFreeResidualsHaveNone) {
  std::mt19937_64 rng(6);
  EXPECT_TRUE(find_outliers({chi3(rng, 50, 1e-13), chi3(rng, 50, 1e-13)}, {}).empty());
}

MeasurementSet simulated_set(const Model& actual, const Model& nominal, int poses, std::uint64_t seed,
                             const char* file) {
  Random rng(seed);
  return simulate_measurements(actual, random_joints(nominal, poses, rng), MeasurementKind::pose,
                               pipeline::parse_noise("gauss:0.0001,0.0005"), rng, file);
}

TEST(Outliers, EveryMethodListsACorruptedPose) {
  const Model nominal = test::builtin("ur5");
  const Model actual = perturbed_robot(nominal, 4);
  MeasurementSet data = simulated_set(actual, nominal, 60, 3, "cal.csv");
  data.poses[10].p.x() += 0.005;
  for (Method method : {Method::tim, Method::mim, Method::ml, Method::robust, Method::cm3, Method::dh}) {
    IdentificationOptions options;
    options.method = method;
    const CalibrationResult r = calibrate(nominal, data, nullptr, options);
    SCOPED_TRACE(std::string(method_name(method)));
    ASSERT_FALSE(r.calibration.outliers.empty());
    EXPECT_EQ(r.calibration.outliers.front().index, 10u);
    EXPECT_THAT(r.warnings(),
                ::testing::Contains(HasSubstr(fmt::format("cal.csv:{}: pose 11: outlier", data.lines[10]))));
  }
}

TEST(Outliers, ResidualsFarAboveTheNoiseAreWarnedOf) {
  const Model nominal = test::builtin("ur5");
  const Model actual = perturbed_robot(nominal, 4);
  const MeasurementSet calibration = simulated_set(actual, nominal, 60, 3, "cal.csv");
  const MeasurementSet same = simulated_set(actual, nominal, 30, 8, "ver.csv");
  const CalibrationResult fine = calibrate(nominal, calibration, &same, {});
  ASSERT_TRUE(fine.excess());
  EXPECT_LT(*fine.excess(), 1.5);
  EXPECT_THAT(fine.warnings(), ::testing::Not(::testing::Contains(HasSubstr("times what the statistical floor"))));
  // Verification poses of another robot: what calibration learnt does not hold there.
  const MeasurementSet other = simulated_set(perturbed_robot(nominal, 5), nominal, 30, 8, "ver.csv");
  const CalibrationResult off = calibrate(nominal, calibration, &other, {});
  ASSERT_TRUE(off.excess());
  EXPECT_GT(*off.excess(), kExcessRatio);
  EXPECT_THAT(off.warnings(), ::testing::Contains(HasSubstr("times what the statistical floor and the measurement")));
  // Without a verification set the estimated sigmas judge nothing.
  EXPECT_FALSE(calibrate(nominal, calibration, nullptr, {}).excess());
}

}  // namespace outliers_test
}  // namespace poecal
