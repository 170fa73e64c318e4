// `poecal compensate`: the joint commands that put the calibrated robot at
// target tool poses (the compensation step of calibration), as a CSV file.
#pragma once

#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <string>

namespace poecal::pipeline {

struct CompensateOptions {
  RobotSource robot;        // the nominal robot, whose inverse solution seeds the calibrated one
  std::string model;        // calibrated.json
  std::string targets;      // pose CSV, joint columns optional (seeds)
  std::string seed_joints;  // joints CSV, one row per target; empty: none
  std::string out;          // q1..qn,status,position_residual_m,orientation_residual_rad
  ReadOptions read;         // of the targets and seeds (the joint types come from the robot)
};

struct CompensationRun {
  std::size_t targets = 0, reached = 0, singular = 0, unreachable = 0;
  double worst_position = 0, worst_orientation = 0;  // of the reached targets
  double seconds = 0;                                // seeds and solutions
};

/// Each target not reached is a warning naming its file line. An unreachable
/// row has empty joint fields: a controller reading the file must not move there.
CompensationRun run_compensation(const CompensateOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
