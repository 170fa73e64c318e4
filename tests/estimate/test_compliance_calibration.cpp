// Calibrating an elastic robot (docs/compliance.md): noise-free data give back
// its geometry and compliances exactly, noisy data reach the extended model's
// floor, and the joints without a varying load are left out.
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/compliance.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace poecal {
namespace compliance_calibration_test {

using test::builtin;

/// The ur5 a little off in geometry, its joints 2-5 elastic: deflections of
/// a few mrad under its own weight.
Model elastic_ur5(const Model& nominal) {
  Model actual = perturbed_robot(nominal, 77);
  actual.compliance = Compliance{{0, 2e-4, 3e-4, 1e-3, 1.5e-3, 0}, Loading{}};
  return actual;
}

IdentificationOptions with_compliance(Method method, std::vector<int> joints) {
  IdentificationOptions o;
  o.method = method;
  o.compliance = ComplianceSpec{std::move(joints), Loading{}};
  return o;
}

TEST(ComplianceChoice, LeavesOutTheJointsGravityDoesNotLoad) {
  const Model nominal = builtin("ur5");
  Random rng(3);
  const MeasurementSet data =
      simulate_measurements(nominal, random_joints(nominal, 60, rng), MeasurementKind::pose, {}, rng, "cal.csv");
  const ComplianceChoice c = choose_compliant_joints(nominal, data, Loading{});
  EXPECT_EQ(c.joints, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(c.left_out, (std::vector<int>{0, 5}));  // a vertical axis; a centre of mass on the last axis
  EXPECT_LT(c.load_spread[0], 1e-12);
  EXPECT_GT(c.load_spread[1], 10.0);  // Nm: the shoulder carries the arm
  EXPECT_EQ(choose_compliant_joints(nominal, data, Loading{}, {0, 2}).joints, (std::vector<int>{0, 2}));
  EXPECT_THROW(choose_compliant_joints(builtin("kr500"), data, Loading{}), InputError);  // no masses
}

class NoiseFreeElastic : public ::testing::TestWithParam<std::tuple<MeasurementKind, Method>> {};

TEST_P(NoiseFreeElastic, RecoversGeometryAndCompliance) {
  const auto [kind, method] = GetParam();
  const Model nominal = builtin("ur5");
  const Model actual = elastic_ur5(nominal);
  Random rng(5);
  const MeasurementSet cal = simulate_measurements(actual, random_joints(nominal, 60, rng), kind, {}, rng, "cal.csv");
  const MeasurementSet ver = simulate_measurements(actual, random_joints(nominal, 20, rng), kind, {}, rng, "ver.csv");
  const CalibrationResult r = calibrate(nominal, cal, &ver, with_compliance(method, {1, 2, 3, 4}));
  EXPECT_TRUE(r.identification.converged);
  EXPECT_LT(r.calibration.after_stats.position.max, test::kNoiseFreeError);
  EXPECT_LT(r.verification->after_stats.position.max, test::kNoiseFreeError);
  ASSERT_TRUE(r.calibrated.compliance);
  for (int j = 1; j <= 4; ++j) {
    const double truth = actual.compliance->k[static_cast<std::size_t>(j)];
    EXPECT_NEAR(r.calibrated.compliance->k[static_cast<std::size_t>(j)] / truth, 1.0, 1e-9) << "joint " << j + 1;
  }
  // The geometric model cannot explain the deflections.
  const CalibrationResult geometric = calibrate(nominal, cal, &ver, IdentificationOptions{});
  EXPECT_GT(geometric.verification->after_stats.position.rms, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, NoiseFreeElastic,
    ::testing::Values(std::tuple{MeasurementKind::pose, Method::ml}, std::tuple{MeasurementKind::pose, Method::tim},
                      std::tuple{MeasurementKind::pose, Method::mim}, std::tuple{MeasurementKind::pose, Method::robust},
                      std::tuple{MeasurementKind::smr3, Method::ml}, std::tuple{MeasurementKind::point, Method::ml}));

// A 4 kg payload 10 cm out on the tool's z, its mass identified from 1 kg
// beside the compliances: the links' known masses fix the scale of k.
TEST(ElasticCalibration, NoiseFreeDataGiveThePayloadsMass) {
  const Model nominal = builtin("ur5");
  Model actual = elastic_ur5(nominal);
  actual.compliance->loading.payload = Payload{4.0, Vec3(0, 0, 0.1)};
  Random rng(10);
  const MeasurementSet cal =
      simulate_measurements(actual, random_joints(nominal, 60, rng), MeasurementKind::pose, {}, rng, "cal.csv");
  IdentificationOptions options = with_compliance(Method::ml, {1, 2, 3, 4});
  options.compliance->loading.payload = Payload{1.0, Vec3(0, 0, 0.1)};
  options.compliance->estimate_payload_mass = true;
  // k and the mass act as a product: from 1 kg the iteration takes a dozen slow
  // steps, which ML's noise estimate would end early on these noise-free data
  options.sigma = NoiseSigma{1e-7, 1e-7};
  CalibrationResult r = calibrate_registered(nominal, cal, nullptr, options, RegistrationMode::never);
  EXPECT_LT(r.calibration.after_stats.position.max, test::kNoiseFreeError);
  ASSERT_TRUE(r.calibrated.compliance && r.calibrated.compliance->loading.payload);
  EXPECT_NEAR(r.calibrated.compliance->loading.payload->mass / 4.0, 1.0, 1e-9);
  for (int j = 1; j <= 4; ++j)
    EXPECT_NEAR(r.calibrated.compliance->k[static_cast<std::size_t>(j)] /
                    actual.compliance->k[static_cast<std::size_t>(j)],
                1.0, 1e-9);
  r.compliance = compliance_report(r, cal, options, {});
  ASSERT_TRUE(r.compliance->payload_mass);
  EXPECT_NEAR(r.compliance->payload_mass->mass, 4.0, 1e-8);
  EXPECT_TRUE(compliance_warnings(*r.compliance, r.calibrated).empty());
}

TEST(ElasticCalibration, WarnsOfAPayloadMassNegativeOrNotSignificant) {
  const Model ur5 = builtin("ur5");
  ComplianceReport report;
  report.payload_mass = PayloadMassEstimate{0.21, 0.06, 0.14};  // the TIAGo's
  std::vector<std::string> w = compliance_warnings(report, ur5);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "payload mass 0.21 +- 0.06 (jackknife 0.14) kg is not significant (below twice its deviation)");
  report.payload_mass = PayloadMassEstimate{-3.0, 0.1, 0.2};
  w = compliance_warnings(report, ur5);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "payload mass -3 +- 0.1 (jackknife 0.2) kg is negative: it absorbs an error of another kind");
  report.payload_mass = PayloadMassEstimate{3.0, 0.1, 0.2};
  EXPECT_TRUE(compliance_warnings(report, ur5).empty());
}

TEST(ElasticCalibration, BaselinesRefuseCompliance) {
  const Model nominal = builtin("ur5");
  Random rng(6);
  const MeasurementSet cal =
      simulate_measurements(nominal, random_joints(nominal, 40, rng), MeasurementKind::pose, {}, rng, "cal.csv");
  EXPECT_THROW(calibrate(nominal, cal, nullptr, with_compliance(Method::cm3, {1})), UsageError);
}

TEST(ElasticCalibration, NoisyDataReachTheExtendedModelsFloor) {
  const Model nominal = builtin("ur5");
  const Model actual = elastic_ur5(nominal);
  Random rng(8);
  const Eigen::MatrixXd joints = random_joints(nominal, 80, rng);
  const MeasurementSet ver =
      simulate_measurements(actual, random_joints(nominal, 40, rng), MeasurementKind::pose, {}, rng, "ver.csv");
  double achieved = 0, floor = 0;
  const int draws = 30;
  for (int d = 0; d < draws; ++d) {
    const MeasurementSet cal = simulate_measurements(actual, joints, MeasurementKind::pose,
                                                     {NoiseModel::Type::gauss, 1e-4, 1e-3}, rng, "cal.csv");
    const CalibrationResult r = calibrate(nominal, cal, &ver, with_compliance(Method::ml, {1, 2, 3, 4}));
    achieved += std::pow(r.verification->after_stats.position.rms, 2) / draws;
    floor += std::pow(r.floor->floor.position_rms, 2) / draws;
  }
  // 30 draws of 40 poses: the ratio's spread is a few percent
  EXPECT_NEAR(std::sqrt(achieved / floor), 1.0, 0.2);
}

TEST(ElasticCalibration, ReportsEachCompliance) {
  const Model nominal = builtin("ur5");
  const Model actual = elastic_ur5(nominal);
  Random rng(9);
  const MeasurementSet cal = simulate_measurements(actual, random_joints(nominal, 60, rng), MeasurementKind::pose,
                                                   {NoiseModel::Type::gauss, 1e-4, 1e-3}, rng, "cal.csv");
  const IdentificationOptions options = with_compliance(Method::ml, {1, 2, 3, 4});
  CalibrationResult r = calibrate_registered(nominal, cal, nullptr, options, RegistrationMode::never);
  r.compliance = compliance_report(r, cal, options, {});
  ASSERT_TRUE(r.compliance);
  ASSERT_EQ(r.compliance->joints.size(), 4u);
  EXPECT_EQ(r.compliance->jackknife_blocks, kJackknifeBlocks);
  for (const JointCompliance& c : r.compliance->joints) {
    const double truth = actual.compliance->k[static_cast<std::size_t>(c.joint)];
    EXPECT_GT(c.standard_deviation, 0) << c.joint;
    EXPECT_GT(c.jackknife_deviation, 0) << c.joint;
    EXPECT_LT(std::abs(c.k - truth), 5 * c.standard_deviation) << c.joint;
    // The shoulder and elbow carry tens of Nm; a wrist's load of one Nm may deflect within the noise.
    if (c.joint <= 2) {
      EXPECT_TRUE(c.significant()) << c.joint << ": " << c.k << " +- " << c.standard_deviation;
    }
    EXPECT_LE(c.load_min, c.load_max);
    EXPECT_NEAR(c.deflection_max, std::max(c.k * c.load_min, c.k * c.load_max), 1e-15);
    EXPECT_LT(std::abs(c.correlation_after), std::abs(c.correlation_before)) << c.joint;
  }
  EXPECT_GT(std::abs(r.compliance->joints[0].correlation_before), 0.3);  // the shoulder's deflection shows
}

}  // namespace compliance_calibration_test
}  // namespace poecal
