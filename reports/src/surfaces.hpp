// The output formats: one drawing function, drawn in points, becomes a PNG at
// a resolution, an SVG, or a page of a PDF. Every function checks cairo's
// status after drawing and throws std::runtime_error on failure.
#pragma once

#include "canvas.hpp"
#include "poecal/image/image.hpp"

#include <functional>
#include <string>
#include <string_view>

namespace poecal::reports {

using DrawFunction = std::function<void(Canvas&)>;

/// Pixel extent of `points` at `dpi` (what the PNG of a figure measures).
int pixels(double points, int dpi);

std::string render_png(Size size, int dpi, const DrawFunction& draw);

/// Draws onto `image` and returns it; `what` names the drawing in the error.
image::Image draw_pixels(image::Image image, std::string_view what, const DrawFunction& draw);
std::string render_svg(Size size, const DrawFunction& draw);

/// A multi-page PDF in memory, its creation date fixed so that the same
/// report gives the same bytes.
class PdfDocument {
 public:
  explicit PdfDocument(Size page);
  ~PdfDocument();
  PdfDocument(const PdfDocument&) = delete;
  PdfDocument& operator=(const PdfDocument&) = delete;

  void add_page(const DrawFunction& draw);
  std::string finish();

 private:
  std::string bytes_;
  cairo_surface_t* surface_;
};

}  // namespace poecal::reports
