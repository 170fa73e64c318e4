// How the commands read measurement, target and joint files: the units and
// --strict-columns of the command line, with the robot's joint types, and the
// readers' warnings passed on to the log.
#pragma once

#include "poecal/core/model.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/pipeline/log.hpp"

namespace poecal::pipeline {

/// `options` with the joint types of `model`: a revolute joint's column takes
/// the angle unit, a prismatic joint's the length unit.
ReadOptions read_options_for(ReadOptions options, const Model& model);

/// Each of the reader's warnings ("cal.csv:1: ignored columns ...") to `log`.
void warn_all(const ReadNotes& notes, const Log& log);

}  // namespace poecal::pipeline
