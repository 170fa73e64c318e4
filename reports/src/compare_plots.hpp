// What the comparison figures draw beyond plots.hpp: spreads over trials as
// box plots and as quartile bands around a median line, and one colour per
// method.
#pragma once

#include "axes.hpp"
#include "canvas.hpp"
#include "compare_data.hpp"

#include <string>
#include <vector>

namespace poecal::reports {

/// A fixed colour per method name (Okabe-Ito, colour-blind safe), so a
/// method looks the same in every figure and every study; grey otherwise.
Color method_color(const std::string& method);

/// A box from q1 to q3 with the median as a bar, whiskers to min and max, at
/// category x, `width` data units wide.
void draw_box(Canvas& canvas, const Axes& axes, double x, double width, const SpreadData& s, const Color& color);

/// The band between `lo` and `hi` over `x`, filled translucent.
void draw_band(Canvas& canvas, const Axes& axes, const std::vector<double>& x, const std::vector<double>& lo,
               const std::vector<double>& hi, const Color& color);

/// Ticks at categories 0..n-1 labelled with `names`.
std::vector<Tick> name_ticks(const std::vector<std::string>& names);

/// A scale over every value (log when they span more than a decade and a half).
Scale spread_scale(const std::vector<double>& values);

}  // namespace poecal::reports
