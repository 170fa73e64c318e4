// The colours of poecal's figures, public so that reports draw legends that
// match the renders. Okabe-Ito hues: distinguishable with colour-vision
// deficiencies and in greyscale print.
#pragma once

#include <string_view>

namespace poecal::render {

/// sRGB components in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// What a robot in a figure is: the model the controller uses, the real (or
/// simulated true) robot, the identified model, and the tracker's readings.
enum class Role { nominal, actual, calibrated, measured };

inline constexpr Rgb kNominalColor{0.60, 0.60, 0.60};      // grey
inline constexpr Rgb kActualColor{0.835, 0.369, 0.0};      // vermilion #D55E00
inline constexpr Rgb kCalibratedColor{0.0, 0.447, 0.698};  // blue #0072B2
inline constexpr Rgb kMeasuredColor{0.902, 0.624, 0.0};    // orange #E69F00

/// Tool-frame triads: x red, y green, z blue, as every robotics viewer draws them.
inline constexpr Rgb kAxisXColor{0.85, 0.12, 0.10};
inline constexpr Rgb kAxisYColor{0.10, 0.62, 0.20};
inline constexpr Rgb kAxisZColor{0.12, 0.30, 0.85};

constexpr Rgb role_color(Role role) {
  switch (role) {
    case Role::nominal: return kNominalColor;
    case Role::actual: return kActualColor;
    case Role::calibrated: return kCalibratedColor;
    case Role::measured: return kMeasuredColor;
  }
  return kNominalColor;
}

/// "nominal", "actual", "calibrated", "measured": legend labels.
constexpr std::string_view role_name(Role role) {
  switch (role) {
    case Role::nominal: return "nominal";
    case Role::actual: return "actual";
    case Role::calibrated: return "calibrated";
    case Role::measured: return "measured";
  }
  return "";
}

}  // namespace poecal::render
