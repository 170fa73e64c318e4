// Internal: compare.json's record and its run log joined as the comparison
// report draws them (each method with its run times); values in the files'
// units (metres, radians, seconds).
#pragma once

#include "poecal/record/compare_record.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::reports {

using record::SpreadData;

struct MethodData {
  std::string name;
  int failed = 0, converged = 0;
  SpreadData position_rms, iterations;
  std::optional<SpreadData> orientation_rms, floor_ratio, orientation_floor_ratio;
  std::vector<SpreadData> convergence_position, convergence_orientation;  // per iteration
  std::optional<SpreadData> seconds;                                      // from the run log
};

struct CompareData {
  std::string robot, kind, noise_type;
  double noise_position = 0, noise_orientation = 0;
  int calibration_poses = 0, verification_poses = 0, trials = 0;
  std::uint64_t seed = 0;
  std::vector<MethodData> methods;
  std::vector<std::pair<std::string, std::string>> skipped;  // method, reason
  std::optional<SpreadData> before_position, before_orientation, floor_position, floor_orientation;
  int threads = 0;
  std::optional<double> wall_seconds;
  bool has_orientation() const { return kind != "point"; }
};

CompareData compare_data(const record::CompareRecord& compare, const record::RunLog& run_log);

}  // namespace poecal::reports
