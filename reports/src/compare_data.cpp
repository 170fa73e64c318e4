#include "compare_data.hpp"

namespace poecal::reports {

namespace {

MethodData method_data(const record::MethodData& m, const record::RunLog& log) {
  MethodData d;
  d.name = m.name;
  d.failed = m.failed;
  d.converged = m.converged;
  d.position_rms = m.position_rms;
  d.iterations = m.iterations;
  d.orientation_rms = m.orientation_rms;
  d.floor_ratio = m.floor_ratio;
  d.orientation_floor_ratio = m.orientation_floor_ratio;
  d.convergence_position = m.convergence_position();
  d.convergence_orientation = m.convergence_orientation();
  d.seconds = log.seconds_of(m.name);
  return d;
}

}  // namespace

CompareData compare_data(const record::CompareRecord& c, const record::RunLog& log) {
  CompareData d;
  d.robot = c.robot;
  d.kind = c.kind;
  d.noise_type = c.noise_type;
  d.noise_position = c.noise_position;
  d.noise_orientation = c.noise_orientation;
  d.calibration_poses = c.calibration_poses;
  d.verification_poses = c.verification_poses;
  d.trials = c.trials;
  d.seed = c.seed;
  for (const record::MethodData& m : c.methods) d.methods.push_back(method_data(m, log));
  for (const record::SkippedMethod& s : c.skipped) d.skipped.emplace_back(s.method, s.reason);
  d.before_position = c.before_position;
  d.before_orientation = c.before_orientation;
  d.floor_position = c.floor_position;
  d.floor_orientation = c.floor_orientation;
  d.threads = log.threads;
  d.wall_seconds = log.wall_seconds;
  return d;
}

}  // namespace poecal::reports
