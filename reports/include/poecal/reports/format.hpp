// Every number the report prints goes through these functions, so the PDF,
// the figures and the console table show one value one way.
#pragma once

#include <string>

namespace poecal::reports {

/// Metres shown as millimetres with four decimals ("4.2234"), as the
/// console table of `poecal calibrate` prints them.
std::string format_mm(double metres);

/// Radians shown as milliradians with four decimals.
std::string format_mrad(double radians);

/// Radians shown as degrees with four decimals.
std::string format_deg(double radians);

/// A dimensionless quantity spanning many decades (singular values,
/// condition numbers): four significant digits.
std::string format_general(double value);

}  // namespace poecal::reports
