#include "plots.hpp"

#include "theme.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace poecal::reports {

BarSpan bar_span(int category, int series, int count) {
  const double width = kGroupWidth / count;
  const double left = category - kGroupWidth / 2 + series * width;
  return {left, left + width};
}

void draw_grouped_bars(Canvas& canvas, const Axes& axes, const std::vector<BarSeries>& series) {
  const Rect& plot = axes.plot();
  canvas.save();
  canvas.clip(plot);
  // Linear bars rise from zero (parameters may be negative), log bars from the axis.
  const Scale& y = axes.y_scale();
  const double base = y.kind() == Scale::Kind::linear ? axes.py(std::clamp(0.0, y.lo(), y.hi())) : plot.bottom();
  const int count = static_cast<int>(series.size());
  for (int s = 0; s < count; ++s) {
    const BarSeries& bars = series[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i < bars.values.size(); ++i) {
      const double v = bars.values[i];
      if (!std::isfinite(v) || v == 0 || (y.kind() == Scale::Kind::log && v < 0)) continue;
      const BarSpan span = bar_span(static_cast<int>(i), s, count);
      const double x0 = axes.px(span.left), x1 = axes.px(span.right), top = axes.py(v);
      canvas.fill_rect({x0, std::min(top, base), x1 - x0, std::abs(base - top)}, bars.color);
    }
  }
  canvas.restore();
}

void draw_line_series(Canvas& canvas, const Axes& axes, const LineSeries& series) {
  std::vector<Point> points;
  for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i)
    points.push_back(axes.at(series.x[i], series.y[i]));
  canvas.save();
  canvas.clip({axes.plot().x - 4, axes.plot().y - 4, axes.plot().w + 8, axes.plot().h + 8});
  canvas.polyline(points, series.line);
  for (const Point& p : points) canvas.marker(p, series.marker, series.marker_size, series.line.color);
  canvas.restore();
}

void draw_ecdf(Canvas& canvas, const Axes& axes, std::vector<double> values, const LineStyle& line) {
  if (values.empty()) return;
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  std::vector<Point> points{axes.at(values.front(), 0)};
  for (std::size_t i = 0; i < values.size(); ++i) {
    points.push_back(axes.at(values[i], static_cast<double>(i) / n));
    points.push_back(axes.at(values[i], static_cast<double>(i + 1) / n));
  }
  points.push_back({axes.plot().right(), points.back().y});
  canvas.save();
  canvas.clip(axes.plot());
  canvas.polyline(points, line);
  canvas.restore();
}

void draw_hline(Canvas& canvas, const Axes& axes, double y, const LineStyle& line) {
  const double py = axes.py(y);
  if (py < axes.plot().y || py > axes.plot().bottom()) return;
  canvas.line({axes.plot().x, py}, {axes.plot().right(), py}, line);
}

namespace {

constexpr double kSample = 16;  // width of a legend's line sample
constexpr double kPad = 4;
constexpr double kRowGap = 2;

}  // namespace

namespace {

void draw_entry_sample(Canvas& canvas, const LegendEntry& e, double x, double cy) {
  if (e.swatch) canvas.fill_rect({x, cy - 3.5, kSample, 7}, e.line.color);
  else canvas.line({x, cy}, {x + kSample, cy}, e.line);
  canvas.marker({x + kSample / 2, cy}, e.marker, 4, e.line.color);
}

/// One row, right-aligned, in the room above the plot (beside the panel title).
void draw_legend_row(Canvas& canvas, const Rect& plot, const std::vector<LegendEntry>& entries) {
  const TextStyle style{.size = theme::kTickFont, .color = theme::kText, .v = Align::center};
  double x = plot.right();
  const double cy = plot.y - 11;
  for (auto e = entries.rbegin(); e != entries.rend(); ++e) {
    const double w = canvas.measure(e->label, style).w;
    x -= w;
    canvas.text({x, cy}, e->label, style);
    x -= kPad + kSample;
    draw_entry_sample(canvas, *e, x, cy);
    x -= 3 * kPad;
  }
}

}  // namespace

void draw_legend(Canvas& canvas, const Rect& plot, Corner corner, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  if (corner == Corner::above) return draw_legend_row(canvas, plot, entries);
  const TextStyle style{.size = theme::kTickFont, .color = theme::kText, .v = Align::center};
  double text_w = 0, row_h = 0;
  for (const LegendEntry& e : entries) {
    const Size s = canvas.measure(e.label, style);
    text_w = std::max(text_w, s.w);
    row_h = std::max(row_h, s.h);
  }
  const double w = kPad * 3 + kSample + text_w;
  const double h = kPad * 2 + static_cast<double>(entries.size()) * row_h + (entries.size() - 1) * kRowGap;
  const double x = corner == Corner::top_left ? plot.x + 6 : plot.right() - w - 6;
  const double y = corner == Corner::bottom_right ? plot.bottom() - h - 6 : plot.y + 6;
  canvas.fill_rect({x, y, w, h}, {1, 1, 1, 0.9});
  canvas.stroke_rect({x, y, w, h}, {theme::kGrid, 0.6, {}});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = y + kPad + row_h / 2 + static_cast<double>(i) * (row_h + kRowGap);
    draw_entry_sample(canvas, e, x + kPad, cy);
    canvas.text({x + kPad * 2 + kSample, cy}, e.label, style);
  }
}

void draw_note(Canvas& canvas, const Rect& area, const std::string& text) {
  canvas.stroke_rect(area, {theme::kGrid, 0.6, {3, 2}});
  const TextStyle style{.size = theme::kBodyFont,
                        .italic = true,
                        .color = theme::kMuted,
                        .h = Align::center,
                        .v = Align::center,
                        .wrap_width = area.w - 20};
  canvas.text({area.x + area.w / 2, area.y + area.h / 2}, text, style);
}

namespace {

Color parse_hex(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return theme::kMuted;
  const long v = std::strtol(hex.c_str() + 1, nullptr, 16);
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0};
}

}  // namespace

void draw_color_keys(Canvas& canvas, Point at, const std::vector<ColorKey>& keys) {
  constexpr double kSwatch = 7;
  for (const ColorKey& k : keys) {
    canvas.fill_rect({at.x, at.y + 1.5, kSwatch, kSwatch}, parse_hex(k.color));
    const Size s = canvas.text({at.x + kSwatch + 3, at.y}, k.label, {.size = theme::kCaptionFont});
    at.x += kSwatch + 3 + s.w + 12;
  }
}

}  // namespace poecal::reports
