// The units a measurement file's values may be written in, and how a file is
// read: everything is converted to SI (metres, radians) once, at reading.
#pragma once

#include "poecal/core/model.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace poecal {

enum class LengthUnit { m, mm, um, in };
enum class AngleUnit { rad, deg };

std::string_view unit_name(LengthUnit unit);
std::string_view unit_name(AngleUnit unit);

/// "m", "mm", "um" (also "µm"), "in"; case-insensitive. nullopt for any other.
std::optional<LengthUnit> parse_length_unit(std::string_view text);
/// "rad", "deg"; case-insensitive.
std::optional<AngleUnit> parse_angle_unit(std::string_view text);

/// Metres per unit, radians per unit.
double si_factor(LengthUnit unit);
double si_factor(AngleUnit unit);

/// How a measurement, targets or joints file is read.
struct ReadOptions {
  /// Of the columns whose header names no unit ("x", not "x[mm]").
  LengthUnit length_unit = LengthUnit::m;
  AngleUnit angle_unit = AngleUnit::rad;
  /// Columns that are neither joints nor the kind's data are an InputError
  /// instead of a warning.
  bool strict_columns = false;
  /// The model's joint types, so that a joint column takes the angle unit
  /// (revolute) or the length unit (prismatic). Empty: the model is not known,
  /// and a joint column is an angle unless its header names a length unit.
  std::vector<JointType> joint_types;
};

/// The units the values of a file were read in, as result.json records them.
struct FileUnits {
  /// Of the file's length and angle columns: the unit all of them had, or the
  /// option's when they differ (the option's when the file has none).
  std::string length = "m", angle = "rad";
  /// The columns whose unit is not the file's length or angle unit above, in
  /// file order: {"q3", "mm"}.
  std::vector<std::pair<std::string, std::string>> columns;
};

/// What reading a file noticed beside its values.
struct ReadNotes {
  /// "cal.csv:1: ignored columns 'time', 'index' (not a joint or pose column)".
  std::vector<std::string> warnings;
  FileUnits units;
  /// The line of the header row (1-based), for messages about its columns.
  std::size_t header_line = 0;
};

}  // namespace poecal
