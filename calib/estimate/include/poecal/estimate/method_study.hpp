// A Monte Carlo study of the paper's simulation protocol (its Section 4;
// docs/method.md, The paper's simulation): per trial an actual robot with its own
// random kinematic errors, noisy calibration data, noise-free verification
// poses; every method calibrates the same data and is verified against the
// actual robot, beside the trial's statistical floor.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "poecal/estimate/statistics.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

struct StudySettings {
  MeasurementKind kind = MeasurementKind::pose;
  /// k of points data: the markers of simulated_body_layout(k), 3 to kMaxPoints.
  std::size_t points = kSimulatedBodyPoints;
  NoiseModel noise{NoiseModel::Type::gauss, 5e-4, 5e-3};  // the paper's Calibration II
  int calibration_poses = 50;
  int verification_poses = 20;
  int trials = 100;
  /// Methods in the order given; empty: every method of all_methods() that can
  /// handle the robot and the kind (the others are skipped with their reason).
  std::vector<Method> methods;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: one per core
  int max_iterations = IdentificationOptions{}.max_iterations;

  static constexpr int kMaxTrials = 100000;
  static constexpr int kMaxPoses = 100000;  // per set
  static constexpr int kMaxThreads = 256;
  static constexpr std::size_t kMaxPoints = 80;
  /// UsageError naming the member unless every count is in its range (trials
  /// 1..kMaxTrials, poses 1..kMaxPoses, threads 0..kMaxThreads, iterations as
  /// IdentificationOptions, points 3..kMaxPoints for points data); run_method_study() checks.
  void validate() const;
};

/// Why `method` cannot calibrate `kind` data of `nominal` (points data: of
/// `points` markers per pose), or nothing if it can.
std::optional<std::string> unsupported_reason(Method method, const Model& nominal, MeasurementKind kind,
                                              std::size_t points = kSimulatedBodyPoints);

/// The fewest calibration poses of `kind` data that give more equations than
/// `nominal` has identifiable parameters (as identify() requires).
int minimum_calibration_poses(const Model& nominal, MeasurementKind kind);

struct SkippedMethod {
  Method method;
  std::string reason;
};

struct MethodSelection {
  std::vector<Method> methods;
  std::vector<SkippedMethod> skipped;
};

/// The methods a study runs. Throws UsageError when a method listed in
/// `requested` cannot handle the data (saying why); with `requested` empty,
/// such methods of all_methods() are skipped.
MethodSelection select_methods(const std::vector<Method>& requested, const Model& nominal, MeasurementKind kind,
                               std::size_t points = kSimulatedBodyPoints);

/// The noise sigmas the statistical floor assumes: gauss as given, uniform
/// +-A as A / sqrt(3); none when they are not per-coordinate and independent
/// (pose frames built from noisy SMR points) or zero.
std::optional<NoiseSigma> floor_sigma(const NoiseModel& noise, MeasurementKind kind);

/// The seeds of trial `trial` (0-based), from the study's seed and the trial
/// index only, so that a trial is the same whatever the thread count. With
/// them `poecal simulate` writes the very same data sets.
struct TrialSeeds {
  std::uint64_t actual = 0;        // perturbed_robot
  std::uint64_t calibration = 0;   // joint values and noise of the calibration set
  std::uint64_t verification = 0;  // joint values of the verification set
};
TrialSeeds trial_seeds(std::uint64_t seed, int trial);

/// The data of one trial: its actual robot, its calibration set, and its
/// noise-free verification set (pose data, or points for point calibration data);
/// points data has settings.points markers per pose.
struct TrialData {
  Model actual;
  MeasurementSet calibration, verification;
};
TrialData simulate_trial(const Model& nominal, const StudySettings& settings, const TrialSeeds& seeds);

/// One method on one trial's data.
struct MethodRun {
  Method method = Method::ml;
  std::vector<IterationRecord> iterations;  // on the calibration set, index 0 = nominal
  bool converged = false;
  StopReason stop_reason = StopReason::max_iterations;
  SetStatistics verification;          // after calibration, against the noise-free actual poses
  double seconds = 0;                  // wall time of the calibration (not reproducible)
  std::optional<std::string> failure;  // NotIdentifiableError (diverged): no result
};

struct TrialResult {
  TrialSeeds seeds;
  SetStatistics verification_before;  // the nominal model
  /// At ML's solution of the calibration data; absent without floor_sigma.
  std::optional<StatisticalFloor> floor;
  std::vector<MethodRun> runs;  // in MethodStudy::methods order
};

struct MethodStudy {
  std::string robot;
  StudySettings settings;
  std::vector<Method> methods;
  std::vector<SkippedMethod> skipped;
  std::optional<NoiseSigma> sigma;  // of the floor
  std::vector<TrialResult> trials;  // by trial index
  int threads = 1;                  // used (not in compare.json: the results do not depend on it)

  /// The settings, then per method the median [quartiles] of the verification
  /// errors, the median ratio to the floor, iterations and failures, the
  /// floor, and the skipped methods (one line each, ending in a newline).
  std::string full_report() const;
};

/// Called after each finished trial with the number done so far (from worker
/// threads, one call at a time).
using StudyProgress = std::function<void(int done, int total)>;

/// Runs the trials on settings.threads threads (a shared trial counter,
/// results stored by index: the same results for any thread count). Throws
/// UsageError for a listed method that cannot handle the data.
MethodStudy run_method_study(const Model& nominal, const StudySettings& settings, const StudyProgress& progress = {});

/// Quartiles of a sample (linear interpolation between order statistics).
struct Spread {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
  int count = 0;
};
Spread spread(std::vector<double> values);

/// Over the trials in which the method succeeded.
struct MethodSummary {
  Method method = Method::ml;
  int failed = 0, converged = 0;
  Spread position_rms, position_mean, position_max;                          // verification, m
  std::optional<Spread> orientation_rms, orientation_mean, orientation_max;  // rad
  std::optional<Spread> floor_ratio;                                         // verification position RMS / floor
  std::optional<Spread> orientation_floor_ratio;
  Spread iterations;  // updates of the parameters
  /// Calibration-set RMS after each iteration over the trials (a trial that
  /// stopped earlier keeps its last value), index 0 = nominal.
  std::vector<Spread> convergence_position;
  std::vector<Spread> convergence_orientation;  // empty for point data
};
MethodSummary summarize_method(const MethodStudy& study, std::size_t method_index);

}  // namespace poecal
