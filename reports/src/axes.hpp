// A pair of axes in a plot rectangle: maps data to points and draws spines,
// outward ticks, tick labels, light grid lines and the axis titles.
#pragma once

#include "canvas.hpp"
#include "scale.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal::reports {

struct AxisSpec {
  Scale scale = Scale::linear(0, 1);
  std::string title;                       // with its unit: "position error (mm)"
  std::optional<std::vector<Tick>> ticks;  // default: the scale's
  bool grid = false;
};

class Axes {
 public:
  Axes(Rect plot, AxisSpec x, AxisSpec y) : plot_(plot), x_(std::move(x)), y_(std::move(y)) {}

  double px(double x) const { return plot_.x + x_.scale.fraction(x) * plot_.w; }
  double py(double y) const { return plot_.bottom() - y_.scale.fraction(y) * plot_.h; }
  Point at(double x, double y) const { return {px(x), py(y)}; }
  const Rect& plot() const { return plot_; }
  const Scale& x_scale() const { return x_.scale; }
  const Scale& y_scale() const { return y_.scale; }

  /// Grid lines, drawn before the data.
  void draw_grid(Canvas& canvas) const;
  /// Spines, ticks and labels, drawn after the data.
  void draw_frame(Canvas& canvas) const;

 private:
  std::vector<Tick> x_ticks() const { return x_.ticks ? *x_.ticks : x_.scale.ticks(); }
  std::vector<Tick> y_ticks() const { return y_.ticks ? *y_.ticks : y_.scale.ticks(); }

  Rect plot_;
  AxisSpec x_, y_;
};

/// The plot rectangle inside a panel, leaving room for tick labels and titles.
Rect plot_area(const Rect& panel);

}  // namespace poecal::reports
