// Small hand-made result records for the report tests: the values follow
// simple formulas so that a test can predict what the report prints.
#pragma once

#include "poecal/record/result_record.hpp"

#include <cmath>
#include <string>

namespace poecal::reports::test {

struct FixtureOptions {
  int calibration_poses = 12;
  int verification_poses = 6;  // 0: no verification set
  bool orientation = true;     // false: point data
};

inline record::SetStatistics stats(double scale, bool orientation) {
  record::SetStatistics s{{1.1 * scale, 2.3 * scale, 1.25 * scale}, std::nullopt};
  if (orientation) s.orientation_rad = record::ErrorSummary{1.7 * scale, 3.1 * scale, 1.9 * scale};
  return s;
}

inline record::PoseErrors per_pose(int n, double scale, bool orientation) {
  record::PoseErrors p;
  for (int i = 0; i < n; ++i) {
    p.position_m.push_back(scale * (1.5 + std::sin(0.7 * i)));
    if (orientation) p.orientation_rad.push_back(scale * (1.8 + std::cos(0.3 * i)));
  }
  return p;
}

inline record::SetResult set(const std::string& file, int n, double before, double after, bool orientation) {
  record::SetResult s;
  s.file = file;
  s.kind = orientation ? "pose" : "point";
  s.poses = n;
  s.before = stats(before, orientation);
  s.after = stats(after, orientation);
  s.per_pose_before = per_pose(n, before, orientation);
  s.per_pose_after = per_pose(n, after, orientation);
  return s;
}

/// A 2-joint robot (one revolute, one prismatic): 4 + 2 + 6 = 12 parameters.
inline record::ResultRecord fixture(const FixtureOptions& o = {}) {
  record::ResultRecord r;
  r.robot = {"test-rp", 2, 1, 1};
  r.method = "ml";
  r.parameter_count = 12;
  r.converged = true;
  r.stop_reason = "step below tolerance";
  for (int k = 0; k < 4; ++k) {
    record::IterationRecord it{k, 4e-3 * std::pow(0.05, k), std::nullopt};
    if (o.orientation) it.orientation_rms_rad = 5e-3 * std::pow(0.1, k);
    r.iterations.push_back(it);
  }
  r.calibration = set("cal.csv", o.calibration_poses, 4.0e-3, 4.0e-5, o.orientation);
  if (o.verification_poses > 0) r.verification = set("ver.csv", o.verification_poses, 3.0e-3, 5.0e-5, o.orientation);
  r.identifiability.rank = 12;
  r.identifiability.condition_number = 1.0 / std::pow(0.6, 11);
  for (int k = 0; k < 12; ++k) r.identifiability.singular_values.push_back(1e5 * std::pow(0.6, k));
  r.noise = {true, 2.5e-5, std::nullopt};
  r.parameters.eta = {1e-3, -2e-3, 5e-4, -1e-3, 3e-4, -4e-4, 1e-4, 2e-4, -3e-4, 1e-3, 2e-3, -5e-4};
  r.parameters.names = {"joint 1 a",  "joint 1 b",  "joint 1 c",  "joint 1 d", "joint 2 a", "joint 2 b",
                        "tool phi_x", "tool phi_y", "tool phi_z", "tool t_x",  "tool t_y",  "tool t_z"};
  r.parameters.identified.assign(12, true);
  r.parameters.identified[11] = false;
  record::JointAxisPair revolute;
  revolute.joint = 1;
  revolute.type = "revolute";
  revolute.nominal_direction = {0, 0, 1};
  revolute.nominal_point = std::array<double, 3>{0, 0, 0.1};
  revolute.calibrated_direction = {1e-3, -2e-3, 1};
  revolute.calibrated_point = std::array<double, 3>{5e-4, -1e-3, 0.1};
  revolute.angle_rad = 2.236e-3;
  revolute.distance_m = 1.118e-3;
  record::JointAxisPair prismatic;
  prismatic.joint = 2;
  prismatic.type = "prismatic";
  prismatic.nominal_direction = {1, 0, 0};
  prismatic.calibrated_direction = {1, 3e-4, -4e-4};
  prismatic.angle_rad = 5e-4;
  r.axes = {revolute, prismatic};
  return r;
}

}  // namespace poecal::reports::test
