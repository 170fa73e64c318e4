// The content of compare.json (schema poecal.compare/1) and of its run log
// run_log.json (schema poecal.compare-run/1) as plain structs: what `poecal
// compare` writes and the comparison report draws from. compare.json holds
// no run times, so that two runs of a study give the same bytes; the run log
// holds them. Values in the files' units (metres, radians, seconds).
// Reading and writing are in compare_json.hpp.
#pragma once

#include "poecal/record/error_statistics.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::record {

/// Quartiles over the trials (in the file: count first, then min ... mean).
struct SpreadData {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
  int count = 0;  // 0 when absent
  friend bool operator==(const SpreadData&, const SpreadData&) = default;
};

/// The calibration-set RMS after one iteration, over the trials.
struct ConvergenceStep {
  int index = 0;  // 0 when absent
  SpreadData position_rms_m;
  std::optional<SpreadData> orientation_rms_rad;  // absent for point data
  friend bool operator==(const ConvergenceStep&, const ConvergenceStep&) = default;
};

/// One method over the trials in which it succeeded (an entry of "summary").
/// Orientation spreads and floor ratios are null for point data, and when no
/// trial gave a value.
struct MethodData {
  std::string name;  // "method"
  int failed = 0, converged = 0;
  /// "verification": position_mean and position_max are SpreadData{} when
  /// absent (older readers did not read them).
  SpreadData position_rms, position_mean, position_max;
  std::optional<SpreadData> orientation_rms, orientation_mean, orientation_max;
  std::optional<SpreadData> floor_ratio, orientation_floor_ratio;  // "floor_ratio": position, orientation
  SpreadData iterations;
  std::vector<ConvergenceStep> convergence;

  std::vector<SpreadData> convergence_position() const;
  std::vector<SpreadData> convergence_orientation() const;  // the steps that have one
  friend bool operator==(const MethodData&, const MethodData&) = default;
};

struct SkippedMethod {
  std::string method, reason;
  friend bool operator==(const SkippedMethod&, const SkippedMethod&) = default;
};

/// The noise sigmas the statistical floor assumes (settings.floor_sigma).
struct FloorSigma {
  double position_m = 0;
  std::optional<double> orientation_rad;  // pose data only
  friend bool operator==(const FloorSigma&, const FloorSigma&) = default;
};

struct TrialSeeds {
  std::uint64_t actual = 0, calibration = 0, verification = 0;
  friend bool operator==(const TrialSeeds&, const TrialSeeds&) = default;
};

/// One method on one trial. With a failure the file has only the method and
/// the failure, and the other members stay default.
struct MethodRun {
  std::string method;
  std::optional<std::string> failure;
  bool converged = false;
  std::string stop_reason;
  std::vector<IterationRecord> iterations;
  SetStatistics verification;
  friend bool operator==(const MethodRun&, const MethodRun&) = default;
};

struct TrialRecord {
  int index = 0;
  TrialSeeds seeds;
  SetStatistics before;          // verification errors of the nominal model
  std::optional<RmsPair> floor;  // null without floor sigmas
  std::vector<MethodRun> runs;   // in the study's method order
  friend bool operator==(const TrialRecord&, const TrialRecord&) = default;
};

/// compare.json. The settings are flattened into the record as the report
/// reads them; `methods` is the file's "summary", `method_names` its "methods".
struct CompareRecord {
  std::string robot;
  std::string kind, noise_type;  // settings.kind, settings.noise.type
  double noise_position = 0, noise_orientation = 0;
  std::optional<FloorSigma> floor_sigma;  // null without floor sigmas
  int calibration_poses = 0, verification_poses = 0, trials = 0;
  std::uint64_t seed = 0;
  int max_iterations = 0;                 // 0 when absent
  std::vector<std::string> method_names;  // "methods"; empty when absent
  std::vector<SkippedMethod> skipped;
  /// "before" and "floor": over the trials; null when no trial has one.
  std::optional<SpreadData> before_position, before_orientation, floor_position, floor_orientation;
  std::vector<MethodData> methods;         // "summary"
  std::vector<TrialRecord> trial_results;  // "trials"; empty when absent

  bool has_orientation() const { return kind != "point"; }
  friend bool operator==(const CompareRecord&, const CompareRecord&) = default;
};

/// A method's run times over the trials (seconds), and their sum.
struct MethodSeconds {
  std::string method;
  SpreadData seconds;
  double total = 0;  // inside "seconds" in the file; 0 when absent
  friend bool operator==(const MethodSeconds&, const MethodSeconds&) = default;
};

/// run_log.json: what compare.json leaves out because it differs between runs.
struct RunLog {
  int threads = 0;
  double wall_seconds = 0;
  std::vector<MethodSeconds> methods;

  /// The run times of `method`, if the log has them.
  std::optional<SpreadData> seconds_of(std::string_view method) const;
  friend bool operator==(const RunLog&, const RunLog&) = default;
};

}  // namespace poecal::record
