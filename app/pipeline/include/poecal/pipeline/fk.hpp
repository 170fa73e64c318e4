// `poecal fk`: what a model predicts at given joint values (its tool poses,
// SMR points or markers), written as a measurement file, so that measured data
// can be put beside the model's prediction and joint commands checked against it.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <cstddef>
#include <string>

namespace poecal::pipeline {

struct FkOptions {
  RobotSource robot;   // built-in name, model file (calibrated.json) or URDF
  std::string joints;  // CSV q1..qn; other columns (a measurement file's) are ignored
  MeasurementKind kind = MeasurementKind::pose;
  std::size_t points = kSimulatedBodyPoints;  // k of points data, laid out as `simulate` lays them out
  ReadOptions read;                           // units of the joint file (the joint types come from the robot)
  std::string out;                            // measurement CSV
  bool force = false;                         // replace an existing --out
};

struct FkRun {
  std::string robot;  // the model's name
  MeasurementSet set;
};

/// The noise-free data `simulate` would write of this model at these joints.
/// An --out that is an input is a UsageError; an existing --out too, unless
/// `force`. The file is written whole or not at all.
FkRun run_fk(const FkOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
