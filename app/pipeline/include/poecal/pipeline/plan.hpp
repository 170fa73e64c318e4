// `poecal plan`: which configurations to measure, chosen from candidates to
// maximise an observability criterion, beside as many random ones, with the
// verification floor each selection predicts.
#pragma once

#include "poecal/estimate/pose_plan.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <cstdint>
#include <string>

namespace poecal::pipeline {

struct PlanCommandOptions {
  RobotSource robot;
  int candidates = 5000;
  std::string candidates_file;  // joints CSV instead of random candidates
  int select = 50;
  PlanOptions plan;       // kind, criterion, sigma, exchange passes
  std::string limits;     // joints CSV: row 1 lower, row 2 upper limits; empty: the model's
  double z_min = -1e300;  // workspace filter: tool origin above this plane
  std::uint64_t seed = 1;
  std::string out;   // CSV q1..qn of the selection
  ReadOptions read;  // units of --candidates-file and --limits (the joint types come from the robot)
};

struct PlanRun {
  std::string robot;
  Eigen::Index candidates = 0;
  PoseSelection selected;
  Observability random;  // of as many random candidates
  StatisticalFloor selected_floor, random_floor;
  double seconds = 0;  // of the selection
};

PlanRun run_plan(const PlanCommandOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
