#include "axes.hpp"

#include "theme.hpp"

namespace poecal::reports {

namespace {

constexpr double kTickLength = 3;
constexpr double kMinorTickLength = 1.8;
constexpr double kLabelGap = 2;

}  // namespace

Rect plot_area(const Rect& panel) {
  constexpr double left = 50, right = 14, top = 22, bottom = 30;
  return {panel.x + left, panel.y + top, panel.w - left - right, panel.h - top - bottom};
}

void Axes::draw_grid(Canvas& canvas) const {
  const LineStyle grid{theme::kGrid, 0.5, {}};
  if (y_.grid)
    for (const Tick& t : y_ticks())
      if (!t.label.empty()) canvas.line({plot_.x, py(t.value)}, {plot_.right(), py(t.value)}, grid);
  if (x_.grid)
    for (const Tick& t : x_ticks())
      if (!t.label.empty()) canvas.line({px(t.value), plot_.y}, {px(t.value), plot_.bottom()}, grid);
}

void Axes::draw_frame(Canvas& canvas) const {
  const LineStyle axis{theme::kAxis, theme::kAxisWidth, {}};
  // Spines extend by half a line width so the corner closes cleanly.
  const double e = theme::kAxisWidth / 2;
  canvas.line({plot_.x, plot_.bottom() + e}, {plot_.x, plot_.y}, axis);
  canvas.line({plot_.x - e, plot_.bottom()}, {plot_.right(), plot_.bottom()}, axis);

  TextStyle label{.size = theme::kTickFont, .color = theme::kAxis, .h = Align::center, .v = Align::start};
  label.markup = true;
  for (const Tick& t : x_ticks()) {
    const double x = px(t.value), length = t.label.empty() ? kMinorTickLength : kTickLength;
    canvas.line({x, plot_.bottom()}, {x, plot_.bottom() + length}, axis);
    if (!t.label.empty()) canvas.text({x, plot_.bottom() + kTickLength + kLabelGap}, t.label, label);
  }
  label.h = Align::end;
  label.v = Align::center;
  for (const Tick& t : y_ticks()) {
    const double y = py(t.value), length = t.label.empty() ? kMinorTickLength : kTickLength;
    canvas.line({plot_.x, y}, {plot_.x - length, y}, axis);
    if (!t.label.empty()) canvas.text({plot_.x - kTickLength - kLabelGap, y}, t.label, label);
  }

  TextStyle title{.size = theme::kLabelFont, .color = theme::kText, .h = Align::center, .v = Align::end};
  canvas.text({plot_.x + plot_.w / 2, plot_.bottom() + 29}, x_.title, title);
  title.rotate_deg = 90;
  title.v = Align::start;
  canvas.text({plot_.x - 49, plot_.y + plot_.h / 2}, y_.title, title);
}

}  // namespace poecal::reports
