// The error field's frame: titles above the panels, below them the colour
// bar (sampled per pixel column from the map the markers were coloured with)
// and a legend whose grey shapes stand for the marker shapes, and a dark
// grey arrow for the error arrows with their factor.
#include "poecal/reports/error_field.hpp"

#include "canvas.hpp"
#include "poecal/image/colormap.hpp"
#include "scale.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poecal::reports {

namespace {

constexpr int kFieldMargin = 16;
constexpr int kFieldGap = 16;
constexpr int kFieldTitleRoom = 44;       // the figure's title
constexpr int kFieldPanelTitleRoom = 34;  // each panel's
constexpr int kFieldFooterRoom = 104;     // colour bar, its ticks and note, the legend
constexpr double kFieldTitleSize = 24, kFieldPanelTitleSize = 20, kFieldLabelSize = 17;
constexpr double kFieldBarWidthFraction = 0.4, kFieldBarHeight = 20;
constexpr Color kFieldShape{0.55, 0.55, 0.55};
constexpr Color kFieldArrow{image::kErrorArrowGrey, image::kErrorArrowGrey, image::kErrorArrowGrey};
constexpr double kFieldLegendRow = 32;  // the arrows' row under the shapes'

Color field_color(image::Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0}; }

void paint_panel(cairo_t* cr, const image::Image& image, double x, double y) {
  // a source only: cairo reads its data
  auto* data = reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels.data()));
  cairo_surface_t* s =
      cairo_image_surface_create_for_data(data, CAIRO_FORMAT_ARGB32, image.width, image.height, 4 * image.width);
  cairo_set_source_surface(cr, s, x, y);
  cairo_paint(cr);
  cairo_surface_destroy(s);
}

void draw_field_bar(Canvas& canvas, const Rect& bar, const ErrorFieldPanels& p) {
  canvas.text({bar.x - 8, bar.y + bar.h / 2}, "Position error (mm)",
              {.size = kFieldLabelSize, .color = theme::kText, .h = Align::end, .v = Align::center});
  const int columns = static_cast<int>(bar.w);
  for (int i = 0; i < columns; ++i)
    canvas.fill_rect({bar.x + i, bar.y, 1, bar.h}, field_color(image::viridis((i + 0.5) / columns)));
  canvas.stroke_rect(bar, {theme::kAxis, 1, {}});
  const double top = p.scale_max_mm > 0 ? p.scale_max_mm : 1;
  for (const Tick& t : Scale::nice_linear(0, top).ticks()) {
    if (t.value > top * (1 + 1e-9) || t.label.empty()) continue;
    const double x = bar.x + bar.w * t.value / top;
    canvas.line({x, bar.bottom()}, {x, bar.bottom() + 5}, {theme::kAxis, 1, {}});
    canvas.text({x, bar.bottom() + 6}, t.label,
                {.size = kFieldLabelSize, .color = theme::kText, .h = Align::center, .markup = true});
  }
  canvas.text({bar.x, bar.bottom() + 32}, p.scale_note, {.size = kFieldLabelSize, .color = theme::kMuted});
}

void draw_field_legend(Canvas& canvas, Point at, bool verification) {
  const TextStyle text{.size = kFieldLabelSize, .color = theme::kText, .v = Align::center};
  canvas.marker({at.x + 8, at.y}, Marker::circle, 16, kFieldShape);
  double x = at.x + 24 + canvas.text({at.x + 24, at.y}, "calibration (spheres)", text).w + 32;
  if (!verification) return;
  canvas.marker({x + 8, at.y}, Marker::square, 16, kFieldShape);
  canvas.text({x + 24, at.y}, "verification (cubes)", text);
}

/// A short arrow pointing right, then the note.
void draw_field_arrow_note(Canvas& canvas, Point at, const std::string& note) {
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, kFieldArrow.r, kFieldArrow.g, kFieldArrow.b);
  cairo_set_line_width(cr, 2.5);
  cairo_move_to(cr, at.x, at.y);
  cairo_line_to(cr, at.x + 14, at.y);
  cairo_stroke(cr);
  cairo_move_to(cr, at.x + 22, at.y);
  cairo_line_to(cr, at.x + 12, at.y - 5);
  cairo_line_to(cr, at.x + 12, at.y + 5);
  cairo_close_path(cr);
  cairo_fill(cr);
  canvas.text({at.x + 30, at.y}, note, {.size = kFieldLabelSize, .color = theme::kText, .v = Align::center});
}

void draw_field(Canvas& canvas, const ErrorFieldPanels& p, const ErrorFieldLayout& l) {
  const TextStyle title{.size = kFieldTitleSize, .bold = true, .color = theme::kText};
  const TextStyle panel{.size = kFieldPanelTitleSize, .bold = true, .color = theme::kText};
  canvas.text({kFieldMargin, 10}, p.title, title);
  canvas.text({static_cast<double>(l.before_x), l.panel_y - kFieldPanelTitleRoom + 4.0}, p.before_title, panel);
  canvas.text({static_cast<double>(l.after_x), l.panel_y - kFieldPanelTitleRoom + 4.0}, p.after_title, panel);
  paint_panel(canvas.cr(), p.before, l.before_x, l.panel_y);
  paint_panel(canvas.cr(), p.after, l.after_x, l.panel_y);
  const double footer = l.panel_y + p.before.height + 10.0;
  const double bar_width = std::round(kFieldBarWidthFraction * l.width);
  const Rect bar{kFieldMargin + 200.0, footer, bar_width, kFieldBarHeight};
  draw_field_bar(canvas, bar, p);
  draw_field_legend(canvas, {bar.right() + 40, bar.y + bar.h / 2}, p.verification);
  if (!p.arrows_note.empty())
    draw_field_arrow_note(canvas, {bar.right() + 40, bar.y + bar.h / 2 + kFieldLegendRow}, p.arrows_note);
}

}  // namespace

ErrorFieldLayout error_field_layout(int panel_width, int panel_height) {
  ErrorFieldLayout l;
  l.width = 2 * kFieldMargin + 2 * panel_width + kFieldGap;
  l.height = kFieldTitleRoom + kFieldPanelTitleRoom + panel_height + kFieldFooterRoom;
  l.before_x = kFieldMargin;
  l.after_x = kFieldMargin + panel_width + kFieldGap;
  l.panel_y = kFieldTitleRoom + kFieldPanelTitleRoom;
  return l;
}

image::Image compose_error_field(const ErrorFieldPanels& p) {
  if (p.before.width != p.after.width || p.before.height != p.after.height)
    throw std::invalid_argument("compose_error_field: the panels differ in size");
  const ErrorFieldLayout l = error_field_layout(p.before.width, p.before.height);
  return draw_pixels(image::Image(l.width, l.height), "error field", [&](Canvas& canvas) {
    cairo_set_source_rgb(canvas.cr(), 1, 1, 1);
    cairo_paint(canvas.cr());
    draw_field(canvas, p, l);
  });
}

}  // namespace poecal::reports
