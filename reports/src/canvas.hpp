// Drawing primitives over one cairo context, in points (1/72 inch) with the
// origin at the top left. Text goes through pango with the font pinned to
// DejaVu Sans and hinting off, so a PDF and a PNG lay out the same.
#pragma once

#include <cairo.h>
#include <pango/pangocairo.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace poecal::reports {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

struct Point {
  double x = 0, y = 0;
};

struct Size {
  double w = 0, h = 0;
};

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

enum class Align { start, center, end };

struct TextStyle {
  double size = 9;  // points
  bool bold = false;
  bool italic = false;
  Color color{0.1, 0.1, 0.1};
  Align h = Align::start;  // of the anchor within the text box
  Align v = Align::start;
  double rotate_deg = 0;   // counter-clockwise, about the anchor
  double wrap_width = -1;  // points; < 0: one line
  bool markup = false;     // text is pango markup (<sup>, <i>, ...)
};

enum class Marker { none, circle, square, diamond };

struct LineStyle {
  Color color;
  double width = 1;
  std::vector<double> dash;  // points; empty: solid
};

/// Escapes a plain string (a file name) for use inside pango markup.
std::string markup_escape(std::string_view text);

struct ReportImage;  // report.hpp

/// A report image's pixels, decoded once, when first painted, to be painted on several
/// pages: a PDF holds the pixels of one Picture once. Use a Picture on one
/// thread at a time (cairo surfaces are not for sharing between threads).
class Picture {
 public:
  explicit Picture(const ReportImage& image) : image_(&image) {}
  /// Drawn as placeholder `index` of a width x height image (pdf_png_images.hpp).
  Picture(const ReportImage& image, int placeholder, int width, int height)
      : image_(&image), placeholder_(placeholder), width_(width), height_(height) {}
  ~Picture();
  Picture(Picture&& o) noexcept
      : image_(o.image_),
        placeholder_(o.placeholder_),
        width_(o.width_),
        height_(o.height_),
        surface_(std::exchange(o.surface_, nullptr)) {}
  Picture& operator=(Picture&&) = delete;
  Picture(const Picture&) = delete;
  Picture& operator=(const Picture&) = delete;
  /// Throws std::runtime_error if the bytes are not a PNG.
  cairo_surface_t* surface() const;
  /// The image's size in pixels (a placeholder's surface is smaller).
  int width() const;
  int height() const;

 private:
  const ReportImage* image_;  // outlives the picture
  int placeholder_ = -1, width_ = 0, height_ = 0;
  mutable cairo_surface_t* surface_ = nullptr;
};

class Canvas {
 public:
  explicit Canvas(cairo_t* cr);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  Size measure(std::string_view text, const TextStyle& style);
  /// Draws the text with its box aligned to `anchor`; returns the box size.
  Size text(Point anchor, std::string_view text, const TextStyle& style);

  void line(Point a, Point b, const LineStyle& style);
  void polyline(const std::vector<Point>& points, const LineStyle& style);
  void fill_rect(const Rect& r, const Color& c);
  void stroke_rect(const Rect& r, const LineStyle& style);
  void marker(Point p, Marker shape, double size, const Color& c);
  /// Paints the picture scaled to fit `box` (aspect kept, centred); returns
  /// the rectangle used.
  Rect image(const Rect& box, const Picture& picture);

  void save() { cairo_save(cr_); }
  void restore() { cairo_restore(cr_); }
  void clip(const Rect& r);

  cairo_t* cr() { return cr_; }

 private:
  void apply_style(const TextStyle& style, std::string_view text);
  void set_line(const LineStyle& style);

  cairo_t* cr_;
  PangoLayout* layout_;
  PangoFontDescription* font_;
};

}  // namespace poecal::reports
