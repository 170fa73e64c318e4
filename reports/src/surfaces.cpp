#include "surfaces.hpp"

#include "poecal/image/png.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace poecal::reports {

namespace {

/// A fixed date (the project's epoch): the PDF must not change from run to run.
constexpr const char* kCreationDate = "2024-01-01T00:00:00Z";

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, std::string_view what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("report: {} failed: {}", what, cairo_status_to_string(status)));
}

/// Draws with a white background and checks the context before it goes.
void draw_on(cairo_surface_t* surface, double scale, Size size, const DrawFunction& draw) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, size.w, size.h);
  cairo_fill(cr);
  try {
    Canvas canvas(cr);
    draw(canvas);
  } catch (...) {
    cairo_destroy(cr);
    throw;
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  check(status, "drawing");
}

/// Flat-coloured plots compress about as well with one filter and zlib level 3.
std::string encode_png(cairo_surface_t* rgb24) {
  cairo_surface_flush(rgb24);
  const image::ImageView view{cairo_image_surface_get_width(rgb24), cairo_image_surface_get_height(rgb24),
                              cairo_image_surface_get_stride(rgb24), cairo_image_surface_get_data(rgb24),
                              image::ImageView::Format::rgb24};
  return image::encode_png(view, {.compression_level = 3});
}

}  // namespace

int pixels(double points, int dpi) { return static_cast<int>(std::lround(points * dpi / 72.0)); }

std::string render_png(Size size, int dpi, const DrawFunction& draw) {
  // RGB24: figures are opaque, and the PNG needs no alpha channel.
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pixels(size.w, dpi), pixels(size.h, dpi));
  std::string bytes;
  try {
    check(cairo_surface_status(surface), "creating the image");
    draw_on(surface, dpi / 72.0, size, draw);
    bytes = encode_png(surface);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return bytes;
}

std::string render_svg(Size size, const DrawFunction& draw) {
  std::string bytes;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &bytes, size.w, size.h);
  try {
    check(cairo_surface_status(surface), "creating the SVG");
    draw_on(surface, 1.0, size, draw);
    cairo_surface_finish(surface);
    check(cairo_surface_status(surface), "writing the SVG");
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return bytes;
}

PdfDocument::PdfDocument(Size page) : surface_(cairo_pdf_surface_create_for_stream(append, &bytes_, page.w, page.h)) {
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw std::runtime_error("report: cannot create the PDF");
  }
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, kCreationDate);
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "poecal");
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, "poecal calibration report");
}

PdfDocument::~PdfDocument() { cairo_surface_destroy(surface_); }

void PdfDocument::add_page(const DrawFunction& draw) {
  cairo_t* cr = cairo_create(surface_);
  try {
    Canvas canvas(cr);
    draw(canvas);
  } catch (...) {
    cairo_destroy(cr);
    throw;
  }
  cairo_show_page(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  check(status, "drawing a PDF page");
}

std::string PdfDocument::finish() {
  cairo_surface_finish(surface_);
  check(cairo_surface_status(surface_), "writing the PDF");
  return std::move(bytes_);
}

image::Image draw_pixels(image::Image image, std::string_view what, const DrawFunction& draw) {
  // the image's own memory (cairo's ARGB32 layout): no surface to allocate and copy out
  cairo_surface_t* surface = cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(image.pixels.data()),
                                                                 CAIRO_FORMAT_ARGB32, image.width, image.height,
                                                                 4 * image.width);
  cairo_t* cr = cairo_create(surface);
  try {
    Canvas canvas(cr);
    draw(canvas);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  check(status, fmt::format("drawing the {}", what));
  return image;
}

}  // namespace poecal::reports
