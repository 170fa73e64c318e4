// Measurement files: CSV with one header row naming the joint columns q1..qn
// and the columns of the data's kind, in any order and with optional unit
// suffixes (docs/measurement-files.md); and the joint-value files of plans,
// seeds and limits.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_units.hpp"

#include <Eigen/Core>

#include <iosfwd>
#include <string>

namespace poecal {

/// Reads a measurement file; the kind is recognised from the header. Every
/// defect is an InputError naming the file, line and column. Values are
/// converted to SI; the warnings (ignored columns) and the units read go to
/// `notes` when given.
MeasurementSet read_measurements(const std::string& path, const ReadOptions& options = {}, ReadNotes* notes = nullptr);
MeasurementSet parse_measurements(std::istream& in, const std::string& source, const ReadOptions& options = {},
                                  ReadNotes* notes = nullptr);

/// Compensation targets: pose data whose joint columns are optional (when
/// present they seed the solution); set.dof() is 0 without them.
MeasurementSet read_targets(const std::string& path, const ReadOptions& options = {}, ReadNotes* notes = nullptr);
MeasurementSet parse_targets(std::istream& in, const std::string& source, const ReadOptions& options = {},
                             ReadNotes* notes = nullptr);

/// Joint values only (dof x m): the columns q1..qn, anywhere; any further
/// columns are ignored without a warning (a plan, or a compensation's output
/// read back as seeds, has its own). options.strict_columns does not apply.
Eigen::MatrixXd read_joints(const std::string& path, const ReadOptions& options = {}, ReadNotes* notes = nullptr);
Eigen::MatrixXd parse_joints(std::istream& in, const std::string& source, const ReadOptions& options = {},
                             ReadNotes* notes = nullptr);
void write_joints(std::ostream& out, const Eigen::MatrixXd& joints);

/// Writes the file `read_measurements` reads back, with round-trip precision:
/// SI values under plain headers (q1..qn, then the kind's columns).
void write_measurements(std::ostream& out, const MeasurementSet& set);

}  // namespace poecal
