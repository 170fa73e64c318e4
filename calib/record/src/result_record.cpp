#include "poecal/record/result_record.hpp"

namespace poecal::record {

namespace {

// What the accessors return for a set without rigidity.
const std::vector<double> kNoResiduals;
const std::vector<BadPose> kNoBadPoses;

}  // namespace

const std::vector<double>& SetResult::rigidity_m() const { return rigidity ? rigidity->per_pose_m : kNoResiduals; }

double SetResult::rigidity_threshold_m() const { return rigidity ? rigidity->rule.threshold_m : 0; }

const std::vector<BadPose>& SetResult::bad_poses() const { return rigidity ? rigidity->bad_poses : kNoBadPoses; }

std::optional<double> FloorInfo::noise_position_rms_m() const {
  if (!measurement_noise) return std::nullopt;
  return measurement_noise->position_rms_m;
}

std::optional<double> FloorInfo::noise_orientation_rms_rad() const {
  if (!measurement_noise) return std::nullopt;
  return measurement_noise->orientation_rms_rad;
}

}  // namespace poecal::record
