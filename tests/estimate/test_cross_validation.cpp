// K-fold cross-validation (cross_validation.hpp): noise-free data predicted
// exactly on every fold; noisy data predicted as the measurement noise and the
// statistical floor of the training parts explain; the folds; the held-out
// errors scored as a verification set is; folds that cannot identify.
#include "poecal/estimate/cross_validation.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/registration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace poecal {
namespace cross_validation_test {

using ::testing::HasSubstr;

std::vector<CrossValidationVariant> ml_only() { return {{"ml", {}}}; }

/// Counts of poses per fold.
std::vector<int> fold_sizes(const std::vector<int>& fold_of, int folds) {
  std::vector<int> n(static_cast<std::size_t>(folds), 0);
  for (int f : fold_of) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, folds);
    if (f >= 0 && f < folds) ++n[static_cast<std::size_t>(f)];
  }
  return n;
}

class CrossValidationKinds : public ::testing::TestWithParam<MeasurementKind> {};

TEST_P(CrossValidationKinds, NoiseFreeDataArePredictedExactlyOnEveryFold) {
  const Model nominal = test::builtin("ur5");
  const test::Scenario s = test::simulate(nominal, GetParam(), {}, 7, 30, 1);
  const CrossValidation cv = cross_validate(nominal, s.calibration, ml_only(), RegistrationMode::automatic, 4, 1);
  ASSERT_EQ(cv.variants.size(), 1u);
  const VariantValidation& v = cv.variants[0];
  EXPECT_EQ(v.failed_folds(), 0);
  ASSERT_EQ(v.fold_position_rms.size(), 4u);
  for (const std::optional<double>& f : v.fold_position_rms) {
    ASSERT_TRUE(f.has_value());
    EXPECT_LT(*f, test::kNoiseFreeError);
  }
  EXPECT_LT(v.position_rms, test::kNoiseFreeError);
  EXPECT_EQ(v.orientation_rms.has_value(), GetParam() != MeasurementKind::point);
  if (v.orientation_rms) {
    EXPECT_LT(*v.orientation_rms, test::kNoiseFreeError);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, CrossValidationKinds,
                         ::testing::Values(MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point,
                                           MeasurementKind::points),
                         [](const auto& info) { return std::string(kind_name(info.param)); });

/// Held-out poses carry the noise of their measurement (sqrt(3) sigma per
/// position or rotation, three axes) and the error of a model calibrated on
/// (K-1)/K of the poses: its floor at random configurations is the full set's
/// scaled by sqrt(K/(K-1)) (the covariance scales with 1/poses). The
/// calibration set's own residuals are below the noise instead (the fit
/// absorbs part of it), so the held-out RMS is above them.
TEST(CrossValidation, NoisyDataArePredictedAsNoiseAndFloorExplain) {
  const Model nominal = test::builtin("ur5");
  const NoiseSigma sigma{1e-4, 1e-3};
  const test::Scenario s =
      test::simulate(nominal, MeasurementKind::pose, {NoiseModel::Type::gauss, 1e-4, 1e-3}, 11, 40, 1);
  constexpr int kFolds = 5;
  const CrossValidation cv = cross_validate(nominal, s.calibration, ml_only(), RegistrationMode::automatic, kFolds, 3);
  const VariantValidation& v = cv.variants.at(0);
  ASSERT_EQ(v.failed_folds(), 0);

  const CalibrationResult full = calibrate(nominal, s.calibration, nullptr, {});
  const StatisticalFloor floor =
      statistical_floor(MinimalModel(nominal), full.identification.eta, s.calibration, sigma, s.calibration.joints);
  const double scale = std::sqrt(kFolds / (kFolds - 1.0));
  const double position = std::hypot(std::sqrt(3.0) * sigma.position, scale * floor.position_rms);
  const double orientation = std::hypot(std::sqrt(3.0) * sigma.orientation, scale * *floor.orientation_rms);
  std::printf("held-out %.4f mm (expected %.4f), %.4f mrad (expected %.4f); calibration set after %.4f mm\n",
              v.position_rms * 1e3, position * 1e3, *v.orientation_rms * 1e3, orientation * 1e3,
              full.calibration.after_stats.position.rms * 1e3);
  EXPECT_GT(v.position_rms, full.calibration.after_stats.position.rms);
  EXPECT_GT(*v.orientation_rms, full.calibration.after_stats.orientation->rms);
  // 40 poses: 120 squared noise terms, so the RMS scatters by about
  // 1/sqrt(2 * 120) = 6.5%; 20% is three of those.
  EXPECT_NEAR(v.position_rms / position, 1.0, 0.2);
  EXPECT_NEAR(*v.orientation_rms / orientation, 1.0, 0.2);
}

TEST(CrossValidation, FoldsPartitionThePosesAsEquallyAsPossible) {
  for (const auto& [poses, folds] : {std::pair{23u, 5}, std::pair{10u, 10}, std::pair{7u, 2}}) {
    const std::vector<int> fold_of = assign_folds(poses, folds, 9);
    ASSERT_EQ(fold_of.size(), poses);
    const std::vector<int> n = fold_sizes(fold_of, folds);
    EXPECT_LE(*std::max_element(n.begin(), n.end()) - *std::min_element(n.begin(), n.end()), 1);
    int total = 0;
    for (int k : n) total += k;
    EXPECT_EQ(total, static_cast<int>(poses));  // each pose in exactly one fold
  }
}

TEST(CrossValidation, TheSeedFixesTheFolds) {
  const std::vector<int> a = assign_folds(40, 5, 1);
  EXPECT_EQ(assign_folds(40, 5, 1), a);
  EXPECT_NE(assign_folds(40, 5, 2), a);
  // Not the file order dealt round: shuffled.
  std::vector<int> dealt(40);
  for (int k = 0; k < 40; ++k) dealt[static_cast<std::size_t>(k)] = k % 5;
  EXPECT_NE(a, dealt);
  // poecal::Random only (no standard-library distribution): these folds on every platform.
  EXPECT_EQ(assign_folds(8, 3, 1), (std::vector<int>{1, 2, 2, 1, 0, 1, 0, 0}));
}

TEST(CrossValidation, EachPoseIsHeldOutOnceAndScoredAsAVerificationSet) {
  // Data in a measurement frame far from the robot's: each training part is registered.
  const Model nominal = test::builtin("ur5");
  Random rng(4);
  Registration truth;
  truth.base = exp_se3(test::random_twist(rng, 2.0, 1.5));
  truth.tool = exp_se3(test::random_twist(rng, 1.0, 0.1));
  const Model actual = registered_model(perturbed_robot(nominal, 5), truth);
  const MeasurementSet data = simulate_measurements(actual, random_joints(nominal, 24, rng), MeasurementKind::pose,
                                                    {NoiseModel::Type::gauss, 1e-4, 1e-3}, rng, "far.csv");
  const CrossValidation cv = cross_validate(nominal, data, ml_only(), RegistrationMode::automatic, 3, 1);
  double sum = 0;
  for (int f = 0; f < 3; ++f) {
    std::vector<std::size_t> training, held_out;
    for (std::size_t k = 0; k < data.size(); ++k) (cv.fold_of[k] == f ? held_out : training).push_back(k);
    const MeasurementSet train = pose_subset(data, training), test = pose_subset(data, held_out);
    const CalibrationResult r = calibrate_registered(nominal, train, &test, {}, RegistrationMode::automatic);
    ASSERT_TRUE(r.registration.has_value());
    const double expected = r.verification->after_stats.position.rms;
    EXPECT_NEAR(*cv.variants[0].fold_position_rms[static_cast<std::size_t>(f)], expected, 1e-12 + 1e-9 * expected);
    sum += std::pow(expected, 2) * static_cast<double>(held_out.size());
  }
  EXPECT_NEAR(cv.variants[0].position_rms, std::sqrt(sum / static_cast<double>(data.size())), 1e-12);
}

TEST(CrossValidation, SubsetsKeepEachPosesLineAndPoints) {
  const Model nominal = test::builtin("ur5");
  Random rng(2);
  MeasurementSet data =
      simulate_measurements(nominal, random_joints(nominal, 6, rng), MeasurementKind::points, {}, rng, "p.csv", 4);
  for (std::size_t k = 0; k < data.size(); ++k) data.lines[k] = 10 + 3 * k;
  const MeasurementSet s = pose_subset(data, {1, 4});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.lines, (std::vector<std::size_t>{13, 22}));
  EXPECT_EQ(s.source, "p.csv");
  EXPECT_EQ(s.kind, MeasurementKind::points);
  ASSERT_EQ(s.points.size(), 8u);
  for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(s.points[4 + j], data.points[16 + j]);
  EXPECT_EQ(s.joints.col(1), data.joints.col(4));
  EXPECT_TRUE(s.poses[0].p == data.poses[1].p);
}

/// 8 poses in 3 folds hold out 3, 3 and 2: the training parts of 5 poses give
/// the 30 parameters only 30 equations, the one of 6 enough.
TEST(CrossValidation, AFoldThatCannotIdentifyIsCountedAndNamed) {
  const Model nominal = test::builtin("ur5");
  const test::Scenario s = test::simulate(nominal, MeasurementKind::pose, {}, 3, 8, 1);
  const CrossValidation cv = cross_validate(nominal, s.calibration, ml_only(), RegistrationMode::never, 3, 1);
  const VariantValidation& v = cv.variants.at(0);
  EXPECT_EQ(v.failed_folds(), 2);
  const std::vector<int> n = fold_sizes(cv.fold_of, 3);
  for (int f = 0; f < 3; ++f) {
    const bool small = n[static_cast<std::size_t>(f)] == 2;
    EXPECT_EQ(v.fold_position_rms[static_cast<std::size_t>(f)].has_value(), small) << "fold " << f + 1;
  }
  EXPECT_LT(v.position_rms, test::kNoiseFreeError);  // the fold that identified
  const std::vector<std::string> w = cv.warnings();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_THAT(w[0], HasSubstr("cross-validation (ml): fold "));
  EXPECT_THAT(w[0], HasSubstr("at least 6 poses are needed"));
  EXPECT_THAT(w[0], HasSubstr("holding out lines "));
}

TEST(CrossValidation, AVariantWithNoFoldThatIdentifiesIsTheError) {
  const Model nominal = test::builtin("ur5");
  const test::Scenario s = test::simulate(nominal, MeasurementKind::pose, {}, 3, 7, 1);
  try {
    cross_validate(nominal, s.calibration, {{"ml", {}}, {"wide", {}}}, RegistrationMode::never, 3, 1);
    ADD_FAILURE() << "expected NotIdentifiableError";
  } catch (const NotIdentifiableError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cross-validation (ml): no fold identified"));
  }
}

TEST(CrossValidation, TheFoldCountIsCheckedNamingTheOption) {
  for (const int folds : {1, 0, 9}) {
    try {
      assign_folds(8, folds, 1);
      ADD_FAILURE() << folds << " folds: expected UsageError";
    } catch (const UsageError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--cross-validate"));
      EXPECT_THAT(e.what(), HasSubstr("8 poses"));
    }
  }
}

}  // namespace cross_validation_test
}  // namespace poecal
