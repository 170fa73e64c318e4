// The Monte Carlo study behind `poecal compare`: seeds per trial, method
// selection by data kind, results equal to calibrate() run on the same data,
// independent of the thread count, and the summaries' quartiles.
#include "poecal/estimate/method_study.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/pipeline/compare_record.hpp"
#include "poecal/record/compare_json.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace poecal {
namespace {

std::string study_json(const MethodStudy& study) { return record::to_json(pipeline::compare_record(study)); }

using test::builtin;
using ::testing::HasSubstr;

using test::kNoiseFreeError;

StudySettings small_study() {
  StudySettings s;
  s.calibration_poses = 20;
  s.verification_poses = 8;
  s.trials = 3;
  s.methods = {Method::tim, Method::mim, Method::ml};
  s.seed = 7;
  return s;
}

TEST(TrialSeeds, DependOnTheStudySeedAndTrialOnly) {
  EXPECT_EQ(trial_seeds(7, 4).actual, trial_seeds(7, 4).actual);
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed : {1u, 2u})
    for (int t = 0; t < 50; ++t) {
      const TrialSeeds s = trial_seeds(seed, t);
      seen.insert({s.actual, s.calibration, s.verification});
    }
  EXPECT_EQ(seen.size(), 2u * 50u * 3u);  // no two streams share a seed
}

TEST(SelectMethods, SkipsWhatCannotHandleTheKindUnlessListed) {
  const Model kr500 = builtin("kr500");
  const MethodSelection all = select_methods({}, kr500, MeasurementKind::point);
  ASSERT_EQ(all.skipped.size(), 1u);
  EXPECT_EQ(all.skipped[0].method, Method::mim);
  EXPECT_THAT(all.skipped[0].reason, HasSubstr("point data has none"));
  EXPECT_EQ(all.methods.size(), all_methods().size() - 1);
  EXPECT_TRUE(select_methods({}, kr500, MeasurementKind::pose).skipped.empty());
  try {
    select_methods({Method::ml, Method::mim}, kr500, MeasurementKind::point);
    FAIL() << "mim on point data was accepted";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--methods: mim cannot handle point data"));
  }
  Model twists_only = builtin("ur5");
  twists_only.dh.reset();
  const MethodSelection poe = select_methods({}, twists_only, MeasurementKind::pose);
  ASSERT_EQ(poe.skipped.size(), 1u);
  EXPECT_EQ(poe.skipped[0].method, Method::dh);
  EXPECT_THROW(select_methods({Method::dh}, twists_only, MeasurementKind::pose), UsageError);
  // A method listed twice runs once.
  EXPECT_EQ(select_methods({Method::ml, Method::ml}, kr500, MeasurementKind::pose).methods.size(), 1u);
}

TEST(SelectMethods, LeavesOutRobustForPointsDataOfOtherThanThreePoints) {
  const Model kr500 = builtin("kr500");
  EXPECT_TRUE(select_methods({}, kr500, MeasurementKind::points, 3).skipped.empty());
  const MethodSelection five = select_methods({}, kr500, MeasurementKind::points, 5);
  ASSERT_EQ(five.skipped.size(), 1u);
  EXPECT_EQ(five.skipped[0].method, Method::robust);
  // The reason is the one identify() gives when asked to do it.
  Random rng(1);
  const MeasurementSet data =
      simulate_measurements(kr500, random_joints(kr500, 12, rng), MeasurementKind::points, {}, rng, "five.csv", 5);
  IdentificationOptions o;
  o.method = Method::robust;
  try {
    (void)identify(MinimalModel(kr500), data, o);
    FAIL() << "robust took points data of 5 points";
  } catch (const UsageError& e) {
    EXPECT_EQ(e.what(), five.skipped[0].reason);
  }
  EXPECT_THROW(select_methods({Method::robust}, kr500, MeasurementKind::points, 5), UsageError);
}

TEST(MethodStudy, PointsDataHasTheSettingsMarkersAndRunsEqualCalibrate) {
  const Model kr500 = builtin("kr500");
  StudySettings s = small_study();
  s.kind = MeasurementKind::points;
  s.points = 6;
  s.trials = 2;
  s.methods = {Method::tim, Method::ml};
  const MethodStudy study = run_method_study(kr500, s);
  ASSERT_EQ(study.trials.size(), 2u);
  for (const TrialResult& trial : study.trials) {
    const TrialData d = simulate_trial(kr500, s, trial.seeds);
    EXPECT_EQ(d.calibration.kind, MeasurementKind::points);
    EXPECT_EQ(d.calibration.points_per_pose, 6u);
    EXPECT_EQ(d.calibration.points.size(), 6u * 20u);
    EXPECT_EQ(d.verification.kind, MeasurementKind::pose);
    ASSERT_TRUE(trial.floor);
    ASSERT_EQ(trial.runs.size(), 2u);
    for (const MethodRun& run : trial.runs) {
      IdentificationOptions o;
      o.method = run.method;
      const CalibrationResult r = calibrate(kr500, d.calibration, &d.verification, o);
      EXPECT_EQ(run.verification.position.rms, r.verification->after_stats.position.rms) << method_name(run.method);
      // Six noisy markers of a rigid body pin the robot down: ML's calibration helps (TIM's twist residual,
      // of frames built from noisy points, need not).
      if (run.method == Method::ml) {
        EXPECT_LT(run.verification.position.rms, trial.verification_before.position.rms);
      }
    }
  }
  s.points = 2;
  EXPECT_THROW(run_method_study(kr500, s), UsageError);
}

TEST(FloorSigma, IsTheNoiseStandardDeviation) {
  const auto uniform = floor_sigma({NoiseModel::Type::uniform, 3e-4, 3e-3}, MeasurementKind::pose);
  ASSERT_TRUE(uniform);
  EXPECT_DOUBLE_EQ(uniform->position, 3e-4 / std::sqrt(3.0));  // variance of U(-a, a) is a^2 / 3
  EXPECT_DOUBLE_EQ(uniform->orientation, 3e-3 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(floor_sigma({NoiseModel::Type::smr, 2e-5, 0}, MeasurementKind::smr3)->position, 2e-5);
  EXPECT_FALSE(floor_sigma({NoiseModel::Type::smr, 2e-5, 0}, MeasurementKind::pose));
  EXPECT_FALSE(floor_sigma({}, MeasurementKind::pose));
}

TEST(MinimumCalibrationPoses, GiveMoreEquationsThanParameters) {
  const Model kr500 = builtin("kr500");  // 30 parameters, 27 without the tool's orientation
  EXPECT_EQ(minimum_calibration_poses(kr500, MeasurementKind::pose), 6);
  EXPECT_EQ(minimum_calibration_poses(kr500, MeasurementKind::point), 10);
  StudySettings s = small_study();
  s.calibration_poses = 6;
  s.trials = 1;
  s.noise = {};
  EXPECT_NO_THROW(run_method_study(kr500, s));
}

TEST(Spread, QuartilesInterpolateBetweenOrderStatistics) {
  const Spread s = spread({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_EQ(spread({}).count, 0);
}

// Each run is what calibrate() gives on the trial's data, rebuilt here from
// the recorded seeds; the floor is statistical_floor at ML's solution.
TEST(MethodStudy, EachRunEqualsCalibrateOnTheTrialsData) {
  const Model kr500 = builtin("kr500");
  const StudySettings s = small_study();
  const MethodStudy study = run_method_study(kr500, s);
  ASSERT_EQ(study.trials.size(), 3u);
  const MinimalModel model(kr500);
  for (int t = 0; t < s.trials; ++t) {
    const TrialResult& trial = study.trials[static_cast<std::size_t>(t)];
    EXPECT_EQ(trial.seeds.actual, trial_seeds(s.seed, t).actual);
    const TrialData d = simulate_trial(kr500, s, trial.seeds);
    EXPECT_EQ(d.calibration.size(), 20u);
    EXPECT_EQ(d.verification.size(), 8u);
    // The verification set is noise-free: the actual robot's own poses.
    EXPECT_LT(pose_errors(d.actual, d.verification).position[0], 1e-15);
    ASSERT_EQ(trial.runs.size(), 3u);
    for (const MethodRun& run : trial.runs) {
      IdentificationOptions o;
      o.method = run.method;
      const CalibrationResult r = calibrate(kr500, d.calibration, &d.verification, o);
      EXPECT_EQ(run.verification.position.rms, r.verification->after_stats.position.rms) << method_name(run.method);
      EXPECT_EQ(run.verification.orientation->max, r.verification->after_stats.orientation->max);
      EXPECT_EQ(run.iterations.size(), r.identification.iterations.size());
      EXPECT_FALSE(run.failure);
      if (run.method != Method::ml) continue;
      const StatisticalFloor f =
          statistical_floor(model, r.identification.eta, d.calibration, *study.sigma, d.verification.joints);
      ASSERT_TRUE(trial.floor);
      EXPECT_EQ(trial.floor->position_rms, f.position_rms);
    }
    EXPECT_EQ(trial.verification_before.position.rms, summarize(pose_errors(kr500, d.verification)).position.rms);
  }
}

TEST(MethodStudy, IsTheSameForAnyThreadCount) {
  const Model kr500 = builtin("kr500");
  StudySettings s = small_study();
  s.threads = 1;
  const std::string one = study_json(run_method_study(kr500, s));
  s.threads = 2;
  int calls = 0, last = 0;
  const std::string two = study_json(run_method_study(kr500, s, [&](int done, int total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 3);
  }));
  EXPECT_EQ(one, two);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(last, 3);
}

// Noise-free, every complete method finds the actual robot; there is no floor.
TEST(MethodStudy, NoiseFreeTrialsReachTheActualRobot) {
  StudySettings s = small_study();
  s.noise = {};
  s.trials = 2;
  s.methods = {};
  s.calibration_poses = 30;
  const MethodStudy study = run_method_study(builtin("ur5"), s);
  EXPECT_FALSE(study.sigma);
  ASSERT_EQ(study.methods.size(), all_methods().size());
  for (const TrialResult& t : study.trials) {
    EXPECT_FALSE(t.floor);
    for (const MethodRun& r : t.runs) {
      if (r.method == Method::dh) continue;  // DH is not continuous on ur5's parallel axes (test_baselines)
      EXPECT_LT(r.verification.position.max, kNoiseFreeError) << method_name(r.method);
    }
  }
}

TEST(SummarizeMethod, CarriesShortRunsAtTheirLastIterate) {
  MethodStudy study;
  study.methods = {Method::ml};
  study.settings.kind = MeasurementKind::pose;
  const auto run = [](std::vector<double> rms, double verification) {
    MethodRun r;
    for (std::size_t k = 0; k < rms.size(); ++k) r.iterations.push_back({static_cast<int>(k), rms[k], rms[k], 0});
    r.converged = true;
    r.verification.position = {verification, verification, verification};
    r.verification.orientation = ErrorSummary{};
    return r;
  };
  TrialResult a, b, c;
  a.runs = {run({4, 2}, 1)};
  b.runs = {run({6, 3, 1}, 3)};
  a.floor = b.floor = StatisticalFloor{0.5, 0.1};
  c.runs = {MethodRun{}};
  c.runs[0].failure = "diverged";
  study.trials = {a, b, c};
  const MethodSummary s = summarize_method(study, 0);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.converged, 2);
  ASSERT_EQ(s.convergence_position.size(), 3u);
  EXPECT_DOUBLE_EQ(s.convergence_position[2].min, 1);  // b's last
  EXPECT_DOUBLE_EQ(s.convergence_position[2].max, 2);  // a held at its last
  EXPECT_DOUBLE_EQ(s.position_rms.median, 2);
  EXPECT_DOUBLE_EQ(s.floor_ratio->max, 6);
  EXPECT_DOUBLE_EQ(s.iterations.mean, 1.5);
}

TEST(StudyToJson, HasTheSettingsSummariesAndTrials) {
  StudySettings s = small_study();
  s.kind = MeasurementKind::point;
  s.methods = {};
  s.trials = 2;
  const nlohmann::json j = nlohmann::json::parse(study_json(run_method_study(builtin("kr500"), s)));
  EXPECT_EQ(j["schema"], "poecal.compare/1");
  EXPECT_EQ(j["settings"]["kind"], "point");
  EXPECT_EQ(j["skipped"][0]["method"], "mim");
  EXPECT_EQ(j["summary"].size(), all_methods().size() - 1);
  EXPECT_EQ(j["trials"].size(), 2u);
  EXPECT_FALSE(j["trials"][0]["runs"][0]["verification"].contains("orientation_rad"));
  EXPECT_TRUE(j["summary"][0]["verification"]["orientation_rms_rad"].is_null());
  EXPECT_EQ(j.dump().find("seconds"), std::string::npos);
}

}  // namespace
}  // namespace poecal
