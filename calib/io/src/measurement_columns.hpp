// Internal: the columns of measurement files, the header that names them and
// what a file's header says about its rows.
#pragma once

#include "poecal/core/measurement.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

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

/// The columns of a file as its header names them.
struct Layout {
  MeasurementKind kind;
  std::size_t dof;
  std::span<const std::string_view> data_columns;

  std::size_t field_count() const { return dof + data_columns.size(); }

  /// Built only for messages, so rows need no per-field strings.
  std::string column_name(std::size_t i) const {
    return i < dof ? fmt::format("q{}", i + 1) : std::string(data_columns[i - dof]);
  }

  std::string describe() const {
    if (dof == 0) return join(data_columns);  // targets without seed joints
    if (kind == MeasurementKind::points) {
      const std::size_t k = data_columns.size() / 3;
      return fmt::format("{},p1x,p1y,p1z,...,p{}x,p{}y,p{}z: {} points", joint_columns_text(dof), k, k, k, k);
    }
    return fmt::format("{},{}", joint_columns_text(dof), join(data_columns));
  }
};

/// The number of leading columns q1, q2, ..., qn; throws unless n >= 1 and they
/// come in order (or there are none and `joints_optional`).
std::size_t leading_joint_columns(std::span<const std::string_view> names, std::string_view source, std::size_t line,
                                  bool joints_optional);

/// The layout a header row names; InputError at `source:line` for any other.
Layout parse_header(std::span<const std::string_view> names, std::string_view source, std::size_t line,
                    bool joints_optional);

}  // namespace poecal::detail
