#include "poecal/io/measurement_units.hpp"

#include "csv_lines.hpp"

#include <numbers>

namespace poecal {

std::string_view unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return "m";
    case LengthUnit::mm: return "mm";
    case LengthUnit::um: return "um";
    case LengthUnit::in: return "in";
  }
  return "m";
}

std::string_view unit_name(AngleUnit unit) { return unit == AngleUnit::deg ? "deg" : "rad"; }

std::optional<LengthUnit> parse_length_unit(std::string_view text) {
  // U+00B5 (micro sign) and U+03BC (Greek mu), as tracker software writes them.
  if (text == "\xC2\xB5m" || text == "\xCE\xBCm") return LengthUnit::um;
  for (const LengthUnit u : {LengthUnit::m, LengthUnit::mm, LengthUnit::um, LengthUnit::in})
    if (detail::iequals(text, unit_name(u))) return u;
  return std::nullopt;
}

std::optional<AngleUnit> parse_angle_unit(std::string_view text) {
  for (const AngleUnit u : {AngleUnit::rad, AngleUnit::deg})
    if (detail::iequals(text, unit_name(u))) return u;
  return std::nullopt;
}

double si_factor(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return 1;
    case LengthUnit::mm: return 1e-3;
    case LengthUnit::um: return 1e-6;
    case LengthUnit::in: return 0.0254;  // the international inch, exactly
  }
  return 1;
}

double si_factor(AngleUnit unit) { return unit == AngleUnit::deg ? std::numbers::pi / 180 : 1; }

}  // namespace poecal
