// Identification end to end on simulated data (docs/method.md, Identification).
#include "poecal/core/error.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistical_floor.hpp"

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

class NoiseFree : public ::testing::TestWithParam<NoiseFreeCase> {};

TEST_P(NoiseFree, CalibratesToMachinePrecision) {
  const auto& [robot, kind, method] = GetParam();
  if (method == Method::robust && kind == MeasurementKind::points) {  // 4 points per pose: refused, exit 2
    EXPECT_THROW(test::calibrate_noise_free(GetParam()), UsageError);
    return;
  }
  const CalibrationResult r = test::calibrate_noise_free(GetParam());
  const IdentificationResult& id = r.identification;
  EXPECT_TRUE(id.converged) << stop_reason_name(id.stop_reason);
  EXPECT_LE(id.iterations.size() - 1, 10u);
  EXPECT_LT(r.verification->after_stats.position.max, kNoiseFreeError);
  if (kind != MeasurementKind::point) {
    EXPECT_LT(r.verification->after_stats.orientation->max, kNoiseFreeError);
  }
  EXPECT_GT(r.verification->before_stats.position.max, 1e-4);  // there was something to calibrate
}

INSTANTIATE_TEST_SUITE_P(AllRobotsKindsMethods, NoiseFree,
                         ::testing::Combine(::testing::Values("ur5", "kr500", "scara"),
                                            ::testing::Values(MeasurementKind::pose, MeasurementKind::smr3,
                                                              MeasurementKind::point, MeasurementKind::points),
                                            ::testing::Values(Method::ml, Method::mim, Method::tim, Method::robust)),
                         test::noise_free_name);

TEST(Identification, RecordsNominalAsIterationZero) {
  const Model nominal = builtin("ur5");
  const Scenario s = simulate(nominal, MeasurementKind::pose, {}, 3);
  const IdentificationResult id = identify(MinimalModel(nominal), s.calibration, {});
  const SetStatistics before = summarize(pose_errors(nominal, s.calibration));
  ASSERT_FALSE(id.iterations.empty());
  EXPECT_EQ(id.iterations[0].index, 0);
  const auto rms = [](const std::vector<double>& e) { return summarize(e).rms; };
  EXPECT_NEAR(id.iterations[0].position_rms, rms(pose_errors(nominal, s.calibration).position), 1e-15);
  EXPECT_NEAR(id.iterations[0].position_rms, before.position.rms, 1e-15);
  EXPECT_EQ(id.identifiability.rank, 30);
  EXPECT_TRUE(id.identifiability.unidentifiable.empty());
}

TEST(Identification, TooFewPosesIsNotIdentifiable) {
  const Model nominal = builtin("ur5");
  const Scenario s = simulate(nominal, MeasurementKind::pose, {}, 4, 5);
  try {
    identify(MinimalModel(nominal), s.calibration, {});
    FAIL() << "expected NotIdentifiableError";
  } catch (const NotIdentifiableError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cal.csv: 5 poses of pose data give 30 independent equations for 30 parameters; at "
                                    "least 6 poses are needed"));
  }
}

TEST(Identification, PointOnLastAxisIsSolvedInIdentifiableSubspace) {
  // The tool point on joint 6's axis: where that axis lies cannot be seen.
  const Model nominal = builtin("ur5");
  DhTable table = *nominal.dh;
  Random err(8);
  for (std::size_t i = 0; i + 1 < table.joints.size(); ++i) {
    table.joints[i].a += err.normal(1e-3);
    table.joints[i].alpha += err.normal(1e-3);
  }
  const Model actual = model_from_dh("ur5-actual", table);
  Random rng(9);
  const MeasurementSet cal =
      simulate_measurements(actual, random_joints(nominal, 50, rng), MeasurementKind::point, {}, rng, "cal.csv");
  const MeasurementSet ver =
      simulate_measurements(actual, random_joints(nominal, 20, rng), MeasurementKind::point, {}, rng, "ver.csv");
  const CalibrationResult r = calibrate(nominal, cal, &ver, {});
  const Identifiability& id = r.identification.identifiability;
  EXPECT_EQ(r.identification.identified.size(), 27u);
  EXPECT_EQ(id.rank, 25);
  ASSERT_EQ(id.unidentifiable.size(), 2u);
  for (const UnidentifiableCombination& u : id.unidentifiable) {
    bool names_joint6 = false;
    for (const auto& [k, w] : u.terms)
      names_joint6 |= r.parameter_names[static_cast<std::size_t>(k)].starts_with("joint 6");
    EXPECT_TRUE(names_joint6);
    EXPECT_THAT(u.hint, HasSubstr("the measured point lies on joint 6's axis"));
  }
  EXPECT_LT(r.verification->after_stats.position.max, kNoiseFreeError);
}

/// UR10 (Universal Robots' DH lengths on the ur5's table) whose measured point
/// lies on joint 6's axis, 10 um off it: two directions of eta (where axis 6
/// points) have singular values near 1 against thousands for the others.
TEST(Identification, WeakDirectionsStopWithinNoise) {
  Model ur10 = builtin("ur5");
  DhTable table = *ur10.dh;
  table.joints[0].d = 0.1273;
  table.joints[1].a = 0.612;
  table.joints[2].a = 0.5723;
  table.joints[3].d = 0.163941;
  table.joints[4].d = 0.1157;
  table.joints[5].d = 0.0922;
  ur10 = model_from_dh("ur10", table);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Model actual = perturbed_robot(ur10, seed);
    const Vec3 w = actual.joints[5].twist.head<3>(), p = joint_axis_point(actual.joints[5]);
    actual.home.p = p + (actual.home.p - p).dot(w) * w + 1e-5 * w.cross(Vec3::UnitX()).normalized();
    Random rng(seed);
    const MeasurementSet cal = simulate_measurements(actual, random_joints(ur10, 50, rng), MeasurementKind::point,
                                                     {NoiseModel::Type::gauss, 1e-4, 0}, rng, "cal.csv");
    const MeasurementSet ver =
        simulate_measurements(actual, random_joints(ur10, 20, rng), MeasurementKind::point, {}, rng, "ver.csv");
    const CalibrationResult r = calibrate(ur10, cal, &ver, {});
    const Eigen::VectorXd& sv = r.identification.identifiability.singular_values;
    EXPECT_LT(sv[sv.size() - 2], 2.0) << seed;
    EXPECT_GT(sv[sv.size() - 3], 1000.0) << seed;
    EXPECT_TRUE(r.identification.converged) << seed;
    EXPECT_EQ(r.identification.stop_reason, StopReason::within_noise) << seed;
    EXPECT_LE(r.identification.iterations.size(), 6u) << seed;
    // Where the creeping would go (1000 updates, not converged) the tool is no better placed.
    IdentificationOptions longer;
    longer.max_iterations = 1000;
    longer.noise_cost_tolerance = 1e-300;
    const CalibrationResult l = calibrate(ur10, cal, &ver, longer);
    EXPECT_FALSE(l.identification.converged) << seed;
    EXPECT_LT(r.verification->after_stats.position.rms, 1.05 * l.verification->after_stats.position.rms) << seed;
  }
}

/// The paper's Calibration I and II on kr500: 50 calibration poses with noise,
/// 20 noise-free verification poses. Each figure is the verification position
/// RMS over all trials (the root of the mean square, which is what the floor
/// predicts); `ml_orientation` in rad, the rest in m.
struct ProtocolResult {
  double before = 0, tim = 0, mim = 0, ml = 0, floor = 0, ml_orientation = 0, floor_orientation = 0;
};

ProtocolResult run_protocol(const NoiseModel& noise, const NoiseSigma& sigma, int seeds) {
  const Model nominal = builtin("kr500");
  const MinimalModel model(nominal);
  ProtocolResult mean;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = simulate(nominal, MeasurementKind::pose, noise, static_cast<std::uint64_t>(seed));
    double* out[] = {&mean.tim, &mean.mim, &mean.ml};
    int i = 0;
    for (Method method : {Method::tim, Method::mim, Method::ml}) {
      IdentificationOptions o;
      o.method = method;
      const CalibrationResult r = calibrate(nominal, s.calibration, &s.verification, o);
      *out[i++] += std::pow(r.verification->after_stats.position.rms, 2);
      if (method == Method::ml) {
        const StatisticalFloor f =
            statistical_floor(model, r.identification.eta, s.calibration, sigma, s.verification.joints);
        mean.before += std::pow(r.verification->before_stats.position.rms, 2);
        mean.floor += std::pow(f.position_rms, 2);
        mean.ml_orientation += std::pow(r.verification->after_stats.orientation->rms, 2);
        mean.floor_orientation += std::pow(*f.orientation_rms, 2);
      }
    }
  }
  for (double* x :
       {&mean.before, &mean.tim, &mean.mim, &mean.ml, &mean.floor, &mean.ml_orientation, &mean.floor_orientation})
    *x = std::sqrt(*x / seeds);
  return mean;
}

TEST(CalibrationProtocol, MlReachesFloorAndBeatsMimAndTim) {
  constexpr int kSeeds = 100;
  const ProtocolResult one =
      run_protocol({NoiseModel::Type::uniform, 1e-4, 1e-3}, {1e-4 / std::sqrt(3.0), 1e-3 / std::sqrt(3.0)}, kSeeds);
  const ProtocolResult two = run_protocol({NoiseModel::Type::gauss, 5e-4, 5e-3}, {5e-4, 5e-3}, kSeeds);
  for (const auto& [name, p] : {std::pair{"I", one}, std::pair{"II", two}}) {
    RecordProperty(fmt::format("calibration_{}", name),
                   fmt::format("before {:.4f} mm, TIM {:.4f}, MIM {:.4f}, ML {:.4f}, floor {:.4f}", p.before * 1e3,
                               p.tim * 1e3, p.mim * 1e3, p.ml * 1e3, p.floor * 1e3));
    std::printf("Calibration %s: verification position RMS before %.4f mm, TIM %.4f, MIM %.4f, ML %.4f, floor %.4f; "
                "ML orientation %.4f mrad, floor %.4f\n",
                name, p.before * 1e3, p.tim * 1e3, p.mim * 1e3, p.ml * 1e3, p.floor * 1e3, p.ml_orientation * 1e3,
                p.floor_orientation * 1e3);
    EXPECT_LT(p.ml, p.mim) << name;
    EXPECT_LT(p.mim, p.tim) << name;
    // ML is efficient: its RMS error sits on the floor. The band is the sampling
    // spread of 100 trials (a few percent; 30 trials gave 0.90 by chance, 300 gave 0.98-1.01).
    EXPECT_NEAR(p.ml / p.floor, 1.0, 0.08) << name;
    EXPECT_NEAR(p.ml_orientation / p.floor_orientation, 1.0, 0.08) << name;
  }
}

}  // namespace
}  // namespace poecal
