// Internal: the unit of each column of a measurement file, from its header's
// suffix ("x[mm]", "q1 [deg]") or the reading options, and result.json's
// summary of them.
#pragma once

#include "poecal/io/measurement_units.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace poecal::detail {

/// A header name without its unit suffix, and the suffix ("" when none).
struct SuffixedName {
  std::string_view name, unit;
  bool has_unit = false;
};

/// "x[mm]", "x [mm]" -> {"x", "mm"}; InputError at `source:line` for a '['
/// without a closing ']' at the end.
SuffixedName split_unit_suffix(std::string_view header_name, std::string_view source, std::size_t line);

enum class Quantity { length, angle, unitless };

/// What a column holds, for its messages: "joint 1 (revolute)", "a position".
struct ColumnQuantity {
  Quantity quantity;
  std::string what;
};

/// The quantity of joint column `joint` (0-based): from the model's joint
/// type when known, else from the suffix (a length unit makes it prismatic).
ColumnQuantity joint_quantity(std::size_t joint, const SuffixedName& name, const ReadOptions& options);

struct ColumnUnit {
  std::string column;  // "q1", "x"
  Quantity quantity = Quantity::unitless;
  std::string_view unit;  // unit_name(), "" for unitless columns
  double factor = 1;      // to SI
};

/// The unit of a column: its suffix, else the option's; InputError naming the
/// column for an unknown unit or one of the wrong kind.
ColumnUnit column_unit(std::string column, const SuffixedName& name, const ColumnQuantity& quantity,
                       const ReadOptions& options, std::string_view source, std::size_t line);

/// result.json's units of a file (FileUnits' rule) from those of its columns.
FileUnits summarise_units(std::span<const ColumnUnit> columns, const ReadOptions& options);

}  // namespace poecal::detail
