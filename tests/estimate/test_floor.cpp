// The statistical floor in the result (docs/method.md, The statistical floor),
// against a Monte Carlo of the same configuration.
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "poecal/pipeline/result_record.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace poecal {
namespace {

using test::builtin;

/// One actual robot, one set of calibration and verification configurations;
/// `draws` independent noise draws on the calibration measurements, each
/// calibrated with ML (sigmas estimated) and verified against the noise-free
/// actual poses. The RMS over draws and poses is what the floor predicts.
struct MonteCarlo {
  double position = 0, orientation = 0;              // achieved verification RMS
  double floor_position = 0, floor_orientation = 0;  // the results' floors, RMS over draws
};

MonteCarlo monte_carlo(const std::string& robot, MeasurementKind kind, const NoiseModel& noise, int draws) {
  const Model nominal = builtin(robot);
  const Model actual = perturbed_robot(nominal, 31);
  Random rng(17);
  const Eigen::MatrixXd cal_joints = random_joints(nominal, 40, rng);
  const MeasurementSet ver = simulate_measurements(actual, random_joints(nominal, 20, rng), kind, {}, rng, "ver.csv");
  MonteCarlo mc;
  for (int d = 0; d < draws; ++d) {
    const MeasurementSet cal = simulate_measurements(actual, cal_joints, kind, noise, rng, "cal.csv");
    const CalibrationResult r = calibrate(nominal, cal, &ver, {});
    const SetStatistics& after = r.verification->after_stats;
    mc.position += std::pow(after.position.rms, 2) / draws;
    mc.floor_position += std::pow(r.floor->floor.position_rms, 2) / draws;
    if (after.orientation) mc.orientation += std::pow(after.orientation->rms, 2) / draws;
    if (r.floor->floor.orientation_rms) mc.floor_orientation += std::pow(*r.floor->floor.orientation_rms, 2) / draws;
  }
  for (double* x : {&mc.position, &mc.orientation, &mc.floor_position, &mc.floor_orientation}) *x = std::sqrt(*x);
  return mc;
}

TEST(StatisticalFloor, PredictsTheMonteCarloErrorOfPoseData) {
  const MonteCarlo mc = monte_carlo("ur5", MeasurementKind::pose, {NoiseModel::Type::gauss, 2e-4, 2e-3}, 200);
  std::printf("ur5 pose, 200 draws: verification RMS %.4f mm (floor %.4f), %.4f mrad (floor %.4f)\n", mc.position * 1e3,
              mc.floor_position * 1e3, mc.orientation * 1e3, mc.floor_orientation * 1e3);
  EXPECT_NEAR(mc.position / mc.floor_position, 1.0, 0.15);
  EXPECT_NEAR(mc.orientation / mc.floor_orientation, 1.0, 0.15);
}

TEST(StatisticalFloor, PredictsTheMonteCarloErrorOfPointData) {
  const MonteCarlo mc = monte_carlo("scara", MeasurementKind::point, {NoiseModel::Type::gauss, 2e-4, 0}, 200);
  std::printf("scara point, 200 draws: verification RMS %.4f mm (floor %.4f)\n", mc.position * 1e3,
              mc.floor_position * 1e3);
  EXPECT_NEAR(mc.position / mc.floor_position, 1.0, 0.15);
  EXPECT_EQ(mc.floor_orientation, 0.0);  // no orientation floor from point data
}

TEST(StatisticalFloor, ResultJsonNamesTheConfigurationsAndTheSigmasUsed) {
  const Model nominal = builtin("ur5");
  const test::Scenario s = test::simulate(nominal, MeasurementKind::smr3, {NoiseModel::Type::gauss, 1e-4, 0}, 4);
  IdentificationOptions options;
  options.sigma = NoiseSigma{2e-4, 0};
  const CalibrationResult with = calibrate(nominal, s.calibration, &s.verification, options);
  const StatisticalFloor direct = statistical_floor(MinimalModel(nominal), with.identification.eta, s.calibration,
                                                    {2e-4, 0}, s.verification.joints);
  const nlohmann::json j = nlohmann::json::parse(pipeline::result_json(with)).at("floor");
  EXPECT_EQ(j.at("configurations"), "verification");
  EXPECT_EQ(j.at("poses"), s.verification.size());
  EXPECT_DOUBLE_EQ(j.at("position_rms_m").get<double>(), direct.position_rms);
  EXPECT_DOUBLE_EQ(j.at("orientation_rms_rad").get<double>(), *direct.orientation_rms);

  const CalibrationResult without = calibrate(nominal, s.calibration, nullptr, {});
  const nlohmann::json k = nlohmann::json::parse(pipeline::result_json(without)).at("floor");
  EXPECT_EQ(k.at("configurations"), "calibration");
  EXPECT_EQ(k.at("poses"), s.calibration.size());
  const StatisticalFloor own = statistical_floor(MinimalModel(nominal), without.identification.eta, s.calibration,
                                                 {without.identification.sigma_position, 0}, s.calibration.joints);
  EXPECT_DOUBLE_EQ(k.at("position_rms_m").get<double>(), own.position_rms);
}

/// RMS distance and angle between noisy and noise-free measurements of the
/// same poses, against what measurement_noise predicts for the noisy set.
struct NoiseCheck {
  double position = 0, orientation = 0;
  StatisticalFloor predicted;
};

NoiseCheck noise_check(MeasurementKind kind, const NoiseModel& noise) {
  const Model nominal = builtin("ur5");
  Random rng(23);
  const Eigen::MatrixXd joints = random_joints(nominal, 1500, rng);
  const MeasurementSet exact = simulate_measurements(nominal, joints, kind, {}, rng, "exact.csv");
  const MeasurementSet noisy = simulate_measurements(nominal, joints, kind, noise, rng, "noisy.csv");
  double p2 = 0, r2 = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    p2 += (noisy.poses[k].p - exact.poses[k].p).squaredNorm();
    r2 += std::pow(rotation_angle_between(noisy.poses[k].R, exact.poses[k].R), 2);
  }
  const auto m = static_cast<double>(exact.size());
  return {std::sqrt(p2 / m), std::sqrt(r2 / m), measurement_noise(noisy, {noise.position, noise.orientation})};
}

TEST(MeasurementNoise, PoseDataHoldsSqrt3SigmaInPositionAndOrientation) {
  const NoiseCheck c = noise_check(MeasurementKind::pose, {NoiseModel::Type::gauss, 1e-4, 1e-3});
  EXPECT_DOUBLE_EQ(c.predicted.position_rms, std::sqrt(3.0) * 1e-4);
  EXPECT_NEAR(c.position / c.predicted.position_rms, 1.0, 0.05);
  ASSERT_TRUE(c.predicted.orientation_rms);
  EXPECT_NEAR(c.orientation / *c.predicted.orientation_rms, 1.0, 0.05);
}

// the frame of three SMR points: its origin is T1, its axes turn with the
// points' noise over their distances (an independent Monte Carlo)
TEST(MeasurementNoise, FramesFromPointsCarryThePointNoise) {
  for (const MeasurementKind kind : {MeasurementKind::smr3, MeasurementKind::points}) {
    const NoiseCheck c = noise_check(kind, {NoiseModel::Type::gauss, 1e-4, 0});
    EXPECT_NEAR(c.position / c.predicted.position_rms, 1.0, 0.05) << kind_name(kind);
    ASSERT_TRUE(c.predicted.orientation_rms);
    EXPECT_NEAR(c.orientation / *c.predicted.orientation_rms, 1.0, 0.05) << kind_name(kind);
    EXPECT_GT(*c.predicted.orientation_rms, 1e-4 / 0.1);  // more than sigma over the 0.1 m side
  }
}

TEST(MeasurementNoise, PointDataAndUnknownRotationSigmaHaveNoOrientation) {
  EXPECT_FALSE(noise_check(MeasurementKind::point, {NoiseModel::Type::gauss, 1e-4, 0}).predicted.orientation_rms);
  const NoiseCheck c = noise_check(MeasurementKind::pose, {NoiseModel::Type::gauss, 1e-4, 0});
  EXPECT_FALSE(c.predicted.orientation_rms);
}

TEST(MeasurementNoise, ResultJsonHoldsItUnderTheFloor) {
  const Model nominal = builtin("ur5");
  const test::Scenario s = test::simulate(nominal, MeasurementKind::smr3, {NoiseModel::Type::gauss, 1e-4, 0}, 4);
  const CalibrationResult r = calibrate(nominal, s.calibration, &s.verification, {});
  const StatisticalFloor noise = measurement_noise(s.verification, {r.identification.sigma_position, 0});
  const nlohmann::json j = nlohmann::json::parse(pipeline::result_json(r)).at("floor").at("measurement_noise");
  EXPECT_DOUBLE_EQ(j.at("position_rms_m").get<double>(), noise.position_rms);
  EXPECT_DOUBLE_EQ(j.at("orientation_rms_rad").get<double>(), *noise.orientation_rms);
}

}  // namespace
}  // namespace poecal
