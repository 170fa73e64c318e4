#include "table.hpp"

#include "theme.hpp"

#include <algorithm>

namespace poecal::reports {

namespace {

constexpr double kCellPad = 3;   // left/right inside a cell
constexpr double kRowPad = 2.2;  // above/below a row's text
constexpr double kHeavyRule = 0.8;
constexpr double kLightRule = 0.4;

double cell_x(const Table& t, Point origin, std::size_t column, Align align) {
  double x = origin.x;
  for (std::size_t c = 0; c < column; ++c) x += t.columns[c].width;
  const double w = t.columns[column].width;
  return align == Align::start ? x + kCellPad : align == Align::center ? x + w / 2 : x + w - kCellPad;
}

void rule(Canvas& canvas, double x0, double x1, double y, double width) {
  canvas.line({x0, y}, {x1, y}, {theme::kText, width, {}});
}

}  // namespace

double table_width(const Table& t) {
  double w = 0;
  for (const TableColumn& c : t.columns) w += c.width;
  return w;
}

double draw_table(Canvas& canvas, Point origin, const Table& t) {
  const double width = table_width(t);
  TextStyle style{.size = t.font_size, .color = theme::kText, .v = Align::start};
  const double row_h = canvas.measure("Xg", style).h + 2 * kRowPad;
  double y = origin.y;
  rule(canvas, origin.x, origin.x + width, y, kHeavyRule);
  y += kHeavyRule;

  TextStyle header = style;
  header.bold = true;
  if (!t.spans.empty()) {
    for (const TableSpan& s : t.spans) {
      double x0 = origin.x;
      for (int c = 0; c < s.first; ++c) x0 += t.columns[static_cast<std::size_t>(c)].width;
      double w = 0;
      for (int c = s.first; c < s.first + s.count; ++c) w += t.columns[static_cast<std::size_t>(c)].width;
      header.h = Align::center;
      canvas.text({x0 + w / 2, y + kRowPad}, s.text, header);
      rule(canvas, x0 + kCellPad, x0 + w - kCellPad, y + row_h - 0.5, kLightRule);
    }
    y += row_h;
  }
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    header.h = t.columns[c].align;
    canvas.text({cell_x(t, origin, c, header.h), y + kRowPad}, t.columns[c].header, header);
  }
  y += row_h;
  rule(canvas, origin.x, origin.x + width, y, kLightRule * 1.5);

  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t c = 0; c < t.columns.size() && c < t.rows[r].size(); ++c) {
      style.h = t.columns[c].align;
      canvas.text({cell_x(t, origin, c, style.h), y + kRowPad}, t.rows[r][c], style);
    }
    y += row_h;
    if (std::find(t.rules_after.begin(), t.rules_after.end(), r) != t.rules_after.end() && r + 1 < t.rows.size())
      rule(canvas, origin.x, origin.x + width, y, kLightRule);
  }
  rule(canvas, origin.x, origin.x + width, y, kHeavyRule);
  return y + kHeavyRule - origin.y;
}

}  // namespace poecal::reports
