// Poses whose errors stand out from the rest of their set (docs/method.md,
// Outliers): judged on the robust scale of the set's errors, whatever method
// produced the model.
#pragma once

#include "poecal/estimate/statistics.hpp"

#include <cstddef>
#include <vector>

namespace poecal {

/// A pose's error of one kind (position or orientation, three components
/// each) over the set's robust scale s = sqrt(median(e^2) / chi-square(3)'s
/// median) beyond this is an outlier: Gaussian noise reaches it with
/// probability 0.001 per pose and kind (the 99.9% quantile of chi(3)).
inline constexpr double kOutlierScales = 4.0331;
/// Huber's weight for three rows at kOutlierScales (0.404): a pose is listed
/// when its weight is below this, which leaves out the clean poses that
/// Huber's weight puts a little below 1.
double outlier_weight();
/// The scale never goes below these (m, rad), so that noise-free data, at
/// rounding level, have no outliers.
inline constexpr double kOutlierScaleFloor = 1e-6;

struct Outlier {
  std::size_t index = 0, line = 0;  // in the set; in its file
  double position = 0;              // the pose's errors (m, rad)
  double orientation = 0;           // 0 for point data
  double scales = 0;                // the larger error over its robust scale
  double weight = 1;                // Huber's weight at `scales`
};

/// The outliers of a set's errors, largest first.
std::vector<Outlier> find_outliers(const PoseErrors& errors, const std::vector<std::size_t>& lines);

}  // namespace poecal
