// The report's look in one place: colours, type sizes, line widths, page.
#pragma once

#include "canvas.hpp"

namespace poecal::reports::theme {

// Before: a muted vermillion; after: a blue (Okabe-Ito, colour-blind safe).
inline constexpr Color kBefore{0.820, 0.376, 0.239};
inline constexpr Color kAfter{0.000, 0.447, 0.698};
inline constexpr Color kNeutral{0.35, 0.35, 0.35};
inline constexpr Color kText{0.1, 0.1, 0.1};
inline constexpr Color kMuted{0.42, 0.42, 0.42};
inline constexpr Color kAxis{0.2, 0.2, 0.2};
inline constexpr Color kGrid{0.88, 0.88, 0.88};
inline constexpr Color kUnidentified{0.70, 0.70, 0.70};

inline constexpr double kTickFont = 7.5;
inline constexpr double kLabelFont = 8.5;
inline constexpr double kPanelTitleFont = 9.5;
inline constexpr double kBodyFont = 9;
inline constexpr double kCaptionFont = 8.5;
inline constexpr double kAxisWidth = 0.7;

// A4 in points, 20 mm margins; figures are as wide as the text column.
inline constexpr Size kPage{595.276, 841.890};
inline constexpr double kMargin = 56.693;
inline constexpr double kFigureWidth = kPage.w - 2 * kMargin;

}  // namespace poecal::reports::theme
