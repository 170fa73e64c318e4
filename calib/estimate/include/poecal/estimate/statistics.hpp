// Pose errors per pose and per set (docs/method.md, Errors reported).
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"

#include <optional>
#include <vector>

namespace poecal {

/// Per pose: |p_meas - p_model| (m) and the angle of R_model^T R_meas (rad);
/// `orientation` is empty for point data. `position_vector` is p_meas -
/// p_model itself, in the measurement frame (the error field's arrows).
struct PoseErrors {
  std::vector<double> position;
  std::vector<double> orientation;
  std::vector<Vec3> position_vector = {};
};

struct ErrorSummary {
  double mean = 0, max = 0, rms = 0;
};

struct SetStatistics {
  ErrorSummary position;
  std::optional<ErrorSummary> orientation;
};

PoseErrors pose_errors(const Model& model, const MeasurementSet& data);
ErrorSummary summarize(const std::vector<double>& errors);
SetStatistics summarize(const PoseErrors& errors);

}  // namespace poecal
