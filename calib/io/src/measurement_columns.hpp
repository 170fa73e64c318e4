// Internal: the columns of measurement files, the header that names them and
// what a file's header says about its rows.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_units.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::detail {

/// Points data: at least the three points that give the body's frame.
inline constexpr std::size_t kMinBodyPoints = 3;

/// "a,b,c".
std::string join(std::span<const std::string_view> names);

/// "q1" or "q1..qn".
std::string joint_columns_text(std::size_t dof);

/// "x,y,z,qw,qx,qy,qz (pose), t1x,...,t3z (smr3), x,y,z (point) or p1x,...", for messages.
std::string accepted_column_groups();

/// The data columns of a kind (points data: of k = points_per_pose points).
std::span<const std::string_view> data_columns(MeasurementKind kind, std::size_t points_per_pose = 0);

/// What a reader looks for in a header: joints and one kind's data
/// (measurements), pose data with optional joints (targets), or joints only,
/// where other columns are the file's own business (joints: plans, seeds).
enum class HeaderMode { measurements, targets, joints };

/// The columns of a file as its header names them: where each of q1..qn and
/// each of the kind's data columns stands, and the factor to SI of each.
struct Layout {
  MeasurementKind kind = MeasurementKind::pose;
  std::size_t dof = 0;
  std::span<const std::string_view> data_columns;  // in the kind's own order
  std::vector<std::size_t> joint_field, data_field;
  std::vector<double> joint_factor, data_factor;
  std::vector<std::string> names;  // of every field: "q1", "x" (lower case, no unit), or as written
  bool canonical = true;           // q1..qn, then the data columns in order, nothing else

  std::size_t field_count() const { return names.size(); }
  const std::string& column_name(std::size_t field) const { return names[field]; }
  /// The header, for messages about a row's field count.
  std::string describe() const;
};

/// The layout a header row names; InputError at `source:line` for any other.
/// The warnings about ignored columns and the units read go to `notes`.
Layout parse_header(std::span<const std::string_view> names, std::string_view source, std::size_t line, HeaderMode mode,
                    const ReadOptions& options, ReadNotes& notes);

}  // namespace poecal::detail
