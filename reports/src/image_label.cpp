#include "poecal/reports/image_label.hpp"

#include "canvas.hpp"
#include "surfaces.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poecal::reports {

namespace {

constexpr double kBandFraction = 0.055;  // of the image height
constexpr int kSmallestBand = 18;
constexpr double kTextFraction = 0.5;  // text size, of the band height
constexpr double kBandOpacity = 0.85;
constexpr double kBarThicknessFraction = 0.16;  // of the band height

int margin(int width) { return std::max(4, width / 60); }

}  // namespace

LabelBands label_bands(int, int height) {
  const int band = std::max(kSmallestBand, static_cast<int>(std::lround(kBandFraction * height)));
  return {band, band};
}

ScaleBarPlacement scale_bar_placement(int width, int height, double length_px) {
  const LabelBands b = label_bands(width, height);
  const int length = static_cast<int>(std::lround(length_px));
  return {height - b.bottom / 2, width - margin(width) - length, length};
}

image::Image burn_label(const image::Image& image, const ImageLabel& label) {
  const int w = image.width, h = image.height;
  const LabelBands bands = label_bands(w, h);
  return draw_pixels(image, "label", [&](Canvas& canvas) {
    cairo_t* cr = canvas.cr();
    const auto band = [&](int y0, int rows) {
      cairo_rectangle(cr, 0, y0, w, rows);
      cairo_set_source_rgba(cr, 1, 1, 1, kBandOpacity);
      cairo_fill(cr);
    };
    band(0, bands.top);
    band(h - bands.bottom, bands.bottom);
    const double size = kTextFraction * bands.top;
    const double m = margin(w);
    canvas.text({m, bands.top / 2.0}, label.title,
                {.size = size, .bold = true, .color = theme::kText, .h = Align::start, .v = Align::center});
    const double bottom_mid = h - bands.bottom / 2.0;
    if (!label.magnification.empty())
      canvas.text({m, bottom_mid}, label.magnification,
                  {.size = size, .color = theme::kText, .h = Align::start, .v = Align::center});
    if (label.scale_bar_px > 0) {
      const ScaleBarPlacement bar = scale_bar_placement(w, h, label.scale_bar_px);
      const int thick = std::max(2, static_cast<int>(std::lround(kBarThicknessFraction * bands.bottom)));
      // whole pixels, so that the bar's length is the one stated
      canvas.fill_rect({static_cast<double>(bar.x0), static_cast<double>(bar.row - thick / 2),
                        static_cast<double>(bar.length), static_cast<double>(thick)},
                       theme::kText);
      canvas.text({bar.x0 - m, bottom_mid}, label.scale_bar_text,
                  {.size = size, .color = theme::kText, .h = Align::end, .v = Align::center});
    }
  });
}

}  // namespace poecal::reports
