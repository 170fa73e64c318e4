// The error statistics that result.json and compare.json share: a set's
// position and orientation errors, and the RMS errors per iteration. Values
// in the files' units (metres, radians).
#pragma once

#include <optional>

namespace poecal::record {

struct ErrorSummary {
  double mean = 0, max = 0, rms = 0;
  friend bool operator==(const ErrorSummary&, const ErrorSummary&) = default;
};

struct SetStatistics {
  ErrorSummary position_m;
  std::optional<ErrorSummary> orientation_rad;  // absent for point data
  friend bool operator==(const SetStatistics&, const SetStatistics&) = default;
};

/// The calibration set's RMS errors at one iterate (index 0: the nominal model).
struct IterationRecord {
  int index = 0;
  double position_rms_m = 0;
  std::optional<double> orientation_rms_rad;  // absent for point data
  friend bool operator==(const IterationRecord&, const IterationRecord&) = default;
};

/// A position RMS and, except for point data, an orientation RMS: a
/// statistical floor, or what measurement noise adds to measured errors.
struct RmsPair {
  double position_rms_m = 0;
  std::optional<double> orientation_rms_rad;
  friend bool operator==(const RmsPair&, const RmsPair&) = default;
};

}  // namespace poecal::record
