#include "poecal/reports/format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace poecal::reports {

namespace {

/// "-0.0000" reads as a sign error in a table: print zero unsigned.
std::string fixed4(double value) {
  std::string s = fmt::format("{:.4f}", value);
  if (s == "-0.0000") s.erase(0, 1);
  return s;
}

}  // namespace

std::string format_mm(double metres) { return fixed4(metres * 1e3); }
std::string format_mrad(double radians) { return fixed4(radians * 1e3); }
std::string format_deg(double radians) { return fixed4(radians * 180.0 / std::numbers::pi); }
std::string format_general(double value) { return fmt::format("{:.4g}", value); }

}  // namespace poecal::reports
