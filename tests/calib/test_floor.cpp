// The statistical floor in the result (METHOD.md, The statistical floor),
// against a Monte Carlo of the same configuration.
#include "poecal/calib/calibration.hpp"
#include "poecal/calib/identification.hpp"
#include "poecal/calib/simulation.hpp"
#include "poecal/calib/statistical_floor.hpp"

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
  std::printf("ur5 pose, 200 draws: verification RMS %.4f mm (floor %.4f), %.4f mrad (floor %.4f)\n",
              mc.position * 1e3, mc.floor_position * 1e3, mc.orientation * 1e3, mc.floor_orientation * 1e3);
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
  const nlohmann::json j = nlohmann::json::parse(result_to_json(with)).at("floor");
  EXPECT_EQ(j.at("configurations"), "verification");
  EXPECT_EQ(j.at("poses"), s.verification.size());
  EXPECT_DOUBLE_EQ(j.at("position_rms_m").get<double>(), direct.position_rms);
  EXPECT_DOUBLE_EQ(j.at("orientation_rms_rad").get<double>(), *direct.orientation_rms);

  const CalibrationResult without = calibrate(nominal, s.calibration, nullptr, {});
  const nlohmann::json k = nlohmann::json::parse(result_to_json(without)).at("floor");
  EXPECT_EQ(k.at("configurations"), "calibration");
  EXPECT_EQ(k.at("poses"), s.calibration.size());
  const StatisticalFloor own = statistical_floor(
      MinimalModel(nominal), without.identification.eta, s.calibration,
      {without.identification.sigma_position, 0}, s.calibration.joints);
  EXPECT_DOUBLE_EQ(k.at("position_rms_m").get<double>(), own.position_rms);
}

}  // namespace
}  // namespace poecal
