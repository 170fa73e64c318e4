// Options that check themselves, so that a C++ caller gets the command
// line's checks without the command line.
#include "poecal/core/error.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/method_study.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal {

namespace {

void check_range(std::string_view what, long value, long lo, long hi) {
  if (value < lo || value > hi) throw UsageError(fmt::format("{} is {}, expected {} to {}", what, value, lo, hi));
}

void check_positive(std::string_view what, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw UsageError(fmt::format("{} is {}, expected a positive finite number", what, value));
}

void check_not_negative(std::string_view what, double value) {
  if (!(value >= 0) || !std::isfinite(value))
    throw UsageError(fmt::format("{} is {}, expected a finite number >= 0", what, value));
}

}  // namespace

void IdentificationOptions::validate() const {
  check_range("max_iterations", max_iterations, 1, kMaxIterations);
  check_positive("step_tolerance", step_tolerance);
  check_positive("rms_tolerance", rms_tolerance);
  check_positive("noise_cost_tolerance", noise_cost_tolerance);
  check_positive("rank_tolerance", rank_tolerance);
  if (sigma) {
    check_positive("sigma.position", sigma->position);
    check_not_negative("sigma.orientation", sigma->orientation);  // unused by point data
  }
}

void StudySettings::validate() const {
  check_range("trials", trials, 1, kMaxTrials);
  check_range("calibration_poses", calibration_poses, 1, kMaxPoses);
  check_range("verification_poses", verification_poses, 1, kMaxPoses);
  check_range("threads", threads, 0, kMaxThreads);
  check_range("max_iterations", max_iterations, 1, IdentificationOptions::kMaxIterations);
  if (kind == MeasurementKind::points)
    check_range("points", static_cast<long>(points), 3, static_cast<long>(kMaxPoints));
}

}  // namespace poecal
