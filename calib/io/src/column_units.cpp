#include "column_units.hpp"

#include "csv_lines.hpp"

#include "poecal/core/error.hpp"

#include <algorithm>

namespace poecal::detail {

SuffixedName split_unit_suffix(std::string_view header_name, std::string_view source, std::size_t line) {
  const std::size_t open = header_name.find('[');
  if (open == std::string_view::npos) return {header_name, {}, false};
  if (header_name.back() != ']' || header_name.find('[', open + 1) != std::string_view::npos)
    throw_input_error(source, line, header_name,
                      "header: a unit is written as a suffix in brackets at the end of the name, as in 'x[mm]'");
  return {trim(header_name.substr(0, open)), trim(header_name.substr(open + 1, header_name.size() - open - 2)), true};
}

ColumnQuantity joint_quantity(std::size_t joint, const SuffixedName& name, const ReadOptions& options) {
  if (joint < options.joint_types.size())
    return options.joint_types[joint] == JointType::revolute
               ? ColumnQuantity{Quantity::angle, fmt::format("joint {} is revolute", joint + 1)}
               : ColumnQuantity{Quantity::length, fmt::format("joint {} is prismatic", joint + 1)};
  if (name.has_unit && parse_length_unit(name.unit)) return {Quantity::length, "a prismatic joint"};
  return {Quantity::angle, "a revolute joint"};
}

namespace {

constexpr std::string_view kLengthUnits = "m, mm, um or in";
constexpr std::string_view kAngleUnits = "rad or deg";

}  // namespace

ColumnUnit column_unit(std::string column, const SuffixedName& name, const ColumnQuantity& q,
                       const ReadOptions& options, std::string_view source, std::size_t line) {
  ColumnUnit out{std::move(column), q.quantity, {}, 1};
  if (q.quantity == Quantity::unitless) {
    if (name.has_unit)
      throw_input_error(source, line, out.column, "header: {} is unitless; remove the unit '[{}]'", q.what, name.unit);
    return out;
  }
  const bool length = q.quantity == Quantity::length;
  if (!name.has_unit) {
    out.unit = length ? unit_name(options.length_unit) : unit_name(options.angle_unit);
    out.factor = length ? si_factor(options.length_unit) : si_factor(options.angle_unit);
    return out;
  }
  const std::optional<LengthUnit> as_length = parse_length_unit(name.unit);
  const std::optional<AngleUnit> as_angle = parse_angle_unit(name.unit);
  if (!as_length && !as_angle)
    throw_input_error(source, line, out.column, "header: unknown unit '{}': lengths are {}, angles {}", name.unit,
                      kLengthUnits, kAngleUnits);
  if (length && !as_length)
    throw_input_error(source, line, out.column, "header: {}, so its unit is a length ({}), not '{}'", q.what,
                      kLengthUnits, name.unit);
  if (!length && !as_angle)
    throw_input_error(source, line, out.column, "header: {}, so its unit is an angle ({}), not '{}'", q.what,
                      kAngleUnits, name.unit);
  out.unit = length ? unit_name(*as_length) : unit_name(*as_angle);
  out.factor = length ? si_factor(*as_length) : si_factor(*as_angle);
  return out;
}

namespace {

/// The unit every column of `quantity` has, else `fallback`.
std::string common_unit(std::span<const ColumnUnit> columns, Quantity quantity, std::string_view fallback) {
  std::string_view common;
  for (const ColumnUnit& c : columns) {
    if (c.quantity != quantity) continue;
    if (common.empty()) common = c.unit;
    if (c.unit != common) return std::string(fallback);
  }
  return std::string(common.empty() ? fallback : common);
}

}  // namespace

FileUnits summarise_units(std::span<const ColumnUnit> columns, const ReadOptions& options) {
  FileUnits u;
  u.length = common_unit(columns, Quantity::length, unit_name(options.length_unit));
  u.angle = common_unit(columns, Quantity::angle, unit_name(options.angle_unit));
  for (const ColumnUnit& c : columns)
    if ((c.quantity == Quantity::length && c.unit != u.length) || (c.quantity == Quantity::angle && c.unit != u.angle))
      u.columns.emplace_back(c.column, std::string(c.unit));
  return u;
}

}  // namespace poecal::detail
