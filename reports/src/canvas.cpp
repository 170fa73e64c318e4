#include "canvas.hpp"

#include "pdf_png_images.hpp"
#include "poecal/reports/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace poecal::reports {

namespace {

constexpr const char* kFontFamily = "DejaVu Sans";

/// Metrics unhinted and glyph positions unrounded: the same layout at any
/// resolution and on any surface.
void pin_font_options(PangoLayout* layout) {
  PangoContext* context = pango_layout_get_context(layout);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context, options);
  cairo_font_options_destroy(options);
  pango_context_set_round_glyph_positions(context, FALSE);
  pango_layout_context_changed(layout);
}

struct PngReader {
  const std::vector<unsigned char>* bytes;
  std::size_t offset = 0;
};

cairo_status_t read_png(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<PngReader*>(closure);
  if (r->offset + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->offset, length);
  r->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

double align_offset(Align a, double extent) {
  return a == Align::start ? 0 : a == Align::center ? -extent / 2 : -extent;
}

}  // namespace

std::string markup_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

Canvas::Canvas(cairo_t* cr) : cr_(cr), layout_(pango_cairo_create_layout(cr)), font_(pango_font_description_new()) {
  pango_font_description_set_family(font_, kFontFamily);
  pin_font_options(layout_);
}

Canvas::~Canvas() {
  pango_font_description_free(font_);
  g_object_unref(layout_);
}

void Canvas::apply_style(const TextStyle& s, std::string_view text) {
  pango_font_description_set_absolute_size(font_, s.size * PANGO_SCALE);
  pango_font_description_set_weight(font_, s.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_font_description_set_style(font_, s.italic ? PANGO_STYLE_ITALIC : PANGO_STYLE_NORMAL);
  pango_layout_set_font_description(layout_, font_);
  pango_layout_set_width(layout_, s.wrap_width < 0 ? -1 : static_cast<int>(s.wrap_width * PANGO_SCALE));
  pango_layout_set_wrap(layout_, PANGO_WRAP_WORD);
  pango_layout_set_alignment(layout_, s.h == Align::center ? PANGO_ALIGN_CENTER
                                      : s.h == Align::end  ? PANGO_ALIGN_RIGHT
                                                           : PANGO_ALIGN_LEFT);
  if (s.markup) pango_layout_set_markup(layout_, text.data(), static_cast<int>(text.size()));
  else {
    // set_text keeps the attributes of earlier markup (a <sup> would stay on
    // the same character range): clear them.
    pango_layout_set_attributes(layout_, nullptr);
    pango_layout_set_text(layout_, text.data(), static_cast<int>(text.size()));
  }
}

Size Canvas::measure(std::string_view text, const TextStyle& style) {
  apply_style(style, text);
  PangoRectangle logical;
  pango_layout_get_extents(layout_, nullptr, &logical);
  return {logical.width / double(PANGO_SCALE), logical.height / double(PANGO_SCALE)};
}

Size Canvas::text(Point anchor, std::string_view text, const TextStyle& style) {
  const Size size = measure(text, style);
  cairo_save(cr_);
  cairo_translate(cr_, anchor.x, anchor.y);
  cairo_rotate(cr_, -style.rotate_deg * std::numbers::pi / 180.0);
  // Wrapped text is aligned by pango inside its full wrap width.
  const double box_w = style.wrap_width >= 0 ? style.wrap_width : size.w;
  cairo_move_to(cr_, align_offset(style.h, box_w), align_offset(style.v, size.h));
  cairo_set_source_rgba(cr_, style.color.r, style.color.g, style.color.b, style.color.a);
  pango_cairo_update_layout(cr_, layout_);
  pango_cairo_show_layout(cr_, layout_);
  cairo_restore(cr_);
  return size;
}

void Canvas::set_line(const LineStyle& s) {
  cairo_set_source_rgba(cr_, s.color.r, s.color.g, s.color.b, s.color.a);
  cairo_set_line_width(cr_, s.width);
  cairo_set_dash(cr_, s.dash.data(), static_cast<int>(s.dash.size()), 0);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
}

void Canvas::line(Point a, Point b, const LineStyle& style) { polyline({a, b}, style); }

void Canvas::polyline(const std::vector<Point>& points, const LineStyle& style) {
  if (points.size() < 2) return;
  set_line(style);
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  cairo_stroke(cr_);
}

void Canvas::fill_rect(const Rect& r, const Color& c) {
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
  cairo_fill(cr_);
}

void Canvas::stroke_rect(const Rect& r, const LineStyle& style) {
  set_line(style);
  cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
  cairo_stroke(cr_);
}

void Canvas::marker(Point p, Marker shape, double size, const Color& c) {
  const double h = size / 2;
  switch (shape) {
    case Marker::none: return;
    case Marker::circle:
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, p.x, p.y, h, 0, 2 * std::numbers::pi);
      break;
    case Marker::square: cairo_rectangle(cr_, p.x - h, p.y - h, size, size); break;
    case Marker::diamond:
      cairo_move_to(cr_, p.x, p.y - h * 1.3);
      cairo_line_to(cr_, p.x + h * 1.3, p.y);
      cairo_line_to(cr_, p.x, p.y + h * 1.3);
      cairo_line_to(cr_, p.x - h * 1.3, p.y);
      cairo_close_path(cr_);
      break;
  }
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  cairo_fill_preserve(cr_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_set_line_width(cr_, 0.6);
  cairo_set_dash(cr_, nullptr, 0, 0);
  cairo_stroke(cr_);
}

Picture::~Picture() {
  if (surface_) cairo_surface_destroy(surface_);
}

namespace {

/// The image's own pixels, if they are all there and opaque: cairo reads an
/// opaque PNG into RGB24, so these draw the same.
cairo_surface_t* opaque_pixels(const ReportImage& image) {
  if (image.width <= 0 || image.height <= 0) return nullptr;
  const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const auto opaque = [](std::uint32_t p) { return p >> 24 == 0xff; };
  if (image.argb.size() != count || !std::all_of(image.argb.begin(), image.argb.end(), opaque)) return nullptr;
  // cairo only reads a source surface's data
  auto* data = reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.argb.data()));
  return cairo_image_surface_create_for_data(data, CAIRO_FORMAT_RGB24, image.width, image.height, 4 * image.width);
}

}  // namespace

cairo_surface_t* Picture::surface() const {
  if (surface_) return surface_;
  if (placeholder_ >= 0) return surface_ = placeholder_surface(placeholder_);
  if ((surface_ = opaque_pixels(*image_))) return surface_;
  PngReader reader{&image_->png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_png, &reader);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("report image: not a readable PNG");
  }
  return surface_ = s;
}

int Picture::width() const { return placeholder_ >= 0 ? width_ : cairo_image_surface_get_width(surface()); }
int Picture::height() const { return placeholder_ >= 0 ? height_ : cairo_image_surface_get_height(surface()); }

Rect Canvas::image(const Rect& box, const Picture& picture) {
  cairo_surface_t* img = picture.surface();
  const double iw = picture.width(), ih = picture.height();
  const double scale = std::min(box.w / iw, box.h / ih);
  const Rect used{box.x + (box.w - iw * scale) / 2, box.y + (box.h - ih * scale) / 2, iw * scale, ih * scale};
  cairo_save(cr_);
  cairo_translate(cr_, used.x, used.y);
  cairo_scale(cr_, scale, scale);
  const int sw = cairo_image_surface_get_width(img), sh = cairo_image_surface_get_height(img);
  if (sw != iw || sh != ih) cairo_scale(cr_, iw / sw, ih / sh);  // a placeholder fills the image's place
  cairo_set_source_surface(cr_, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_GOOD);
  cairo_paint(cr_);
  cairo_restore(cr_);
  return used;
}

void Canvas::clip(const Rect& r) {
  cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
  cairo_clip(cr_);
}

}  // namespace poecal::reports
