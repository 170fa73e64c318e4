// How the commands read measurement, target and joint files: the units and
// --strict-columns of the command line, with the robot's joint types, and the
// readers' warnings passed on to the log.
#pragma once

#include "poecal/core/model.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"

#include <Eigen/Core>

#include <string>

namespace poecal::pipeline {

/// `options` with the joint types of `model`: a revolute joint's column takes
/// the angle unit, a prismatic joint's the length unit.
ReadOptions read_options_for(ReadOptions options, const Model& model);

/// The joint values (dof x m) of a joint file for `model` (read_joints: any
/// columns beside q1..qn, such as a measurement file's data, are ignored);
/// a file with another number of joint columns is an InputError naming its header line.
Eigen::MatrixXd read_model_joints(const std::string& path, const ReadOptions& options, const Model& model,
                                  const Log& log);

/// Each of the reader's warnings ("cal.csv:1: ignored columns ...") to `log`.
void warn_all(const ReadNotes& notes, const Log& log);

}  // namespace poecal::pipeline
