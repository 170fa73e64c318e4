// `poecal simulate`: synthetic measurements as in the paper's simulations, of
// an actual robot made from the nominal one with random kinematic errors (or
// one given as a model file), at random configurations within the joint limits
// (or given ones), written as a measurement file (and the actual robot as a
// model file).
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <cstdint>
#include <string>

namespace poecal::pipeline {

struct SimulateOptions {
  RobotSource robot;
  MeasurementKind kind = MeasurementKind::pose;
  std::size_t points = kSimulatedBodyPoints;  // k of points data
  int poses = 50;                             // of random configurations; not used with `joints`
  NoiseModel noise;
  std::uint64_t seed = 1;         // joint values and noise
  std::uint64_t actual_seed = 1;  // the actual robot's kinematic errors; not used with `actual`
  std::string actual;             // model file of the actual robot; empty: drawn from actual_seed
  std::string joints;             // CSV q1..qn of the configurations; empty: `poses` drawn from seed
  ReadOptions read;               // units of `joints` (the joint types come from the robot)
  std::string out;                // measurement CSV
  std::string write_actual;       // model file of the actual robot; empty: not written
  /// An elastic actual robot: k per joint (rad/Nm, prismatic m/N) under `loading`; empty: as the actual is.
  std::vector<double> compliance_values;
  Loading loading;
};

struct SimulationRun {
  MeasurementSet set;
  Model actual;
};

/// Refuses (UsageError) an --out that is one of the files it reads or writes;
/// an actual model or joint file that does not fit the robot is an InputError.
SimulationRun run_simulation(const SimulateOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
