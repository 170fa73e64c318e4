// Data drawn into Axes: grouped bars, lines with markers, empirical CDFs, and
// legends. Everything is clipped to the plot rectangle.
#pragma once

#include "axes.hpp"
#include "canvas.hpp"
#include "record_types.hpp"

#include <string>
#include <vector>

namespace poecal::reports {

struct BarSeries {
  std::string name;
  Color color;
  std::vector<double> values;  // category i at x = i
};

/// Fraction of a category's width the bars of a group fill.
inline constexpr double kGroupWidth = 0.8;

/// The x interval of bar `series` of `count` in category `category`, in data units.
struct BarSpan {
  double left, right;
};
BarSpan bar_span(int category, int series, int count);

/// Bars rise from the bottom of the axis (zero, or the lowest decade of a log
/// scale). Non-positive values on a log scale draw nothing.
void draw_grouped_bars(Canvas& canvas, const Axes& axes, const std::vector<BarSeries>& series);

struct LineSeries {
  std::vector<double> x, y;
  LineStyle line;
  Marker marker = Marker::circle;
  double marker_size = 4;
};
void draw_line_series(Canvas& canvas, const Axes& axes, const LineSeries& series);

/// The empirical CDF of `values` as a step line from 0 to 1.
void draw_ecdf(Canvas& canvas, const Axes& axes, std::vector<double> values, const LineStyle& line);

/// Horizontal reference line at y across the plot.
void draw_hline(Canvas& canvas, const Axes& axes, double y, const LineStyle& line);

struct LegendEntry {
  std::string label;
  LineStyle line;
  Marker marker = Marker::none;
  bool swatch = false;  // a filled box (bars) instead of a line
};

enum class Corner { top_left, top_right, bottom_right, above };  // above: one row over the plot

/// A framed legend in a corner of the plot rectangle, or a row above it.
void draw_legend(Canvas& canvas, const Rect& plot, Corner corner, const std::vector<LegendEntry>& entries);

/// A row of colour swatches with their labels from `at` (a render's legend,
/// colours as "#rrggbb"; grey for one that is not).
void draw_color_keys(Canvas& canvas, Point at, const std::vector<ColorKey>& keys);

/// A centred grey note where a plot would be (no data for it).
void draw_note(Canvas& canvas, const Rect& area, const std::string& text);

}  // namespace poecal::reports
