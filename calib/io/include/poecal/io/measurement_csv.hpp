// Measurement files: CSV with one header row naming the joint columns q1..qn
// and the columns of the data's kind; and the joint-value files of plans,
// seeds and limits.
#pragma once

#include "poecal/core/measurement.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <string>

namespace poecal {

/// Reads a measurement file; the kind is recognised from the header. Every
/// defect is an InputError naming the file, line and column.
MeasurementSet read_measurements(const std::string& path);
MeasurementSet parse_measurements(std::istream& in, const std::string& source);

/// Compensation targets: pose data whose joint columns are optional (when
/// present they seed the solution); set.dof() is 0 without them.
MeasurementSet read_targets(const std::string& path);
MeasurementSet parse_targets(std::istream& in, const std::string& source);

/// Joint values only (dof x m): the columns q1..qn, then any further columns,
/// which are ignored (a plan, or a compensation's output read back as seeds).
Eigen::MatrixXd read_joints(const std::string& path);
Eigen::MatrixXd parse_joints(std::istream& in, const std::string& source);
void write_joints(std::ostream& out, const Eigen::MatrixXd& joints);

/// Writes the file `read_measurements` reads back, with round-trip precision.
void write_measurements(std::ostream& out, const MeasurementSet& set);

}  // namespace poecal
