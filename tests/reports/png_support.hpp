// Reading the PNG bytes the report writes, for pixel checks.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace poecal::reports::test {

class DecodedPng {
 public:
  explicit DecodedPng(const std::string& bytes) : bytes_(bytes) {
    surface_ = cairo_image_surface_create_from_png_stream(&DecodedPng::read, this);
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("not a PNG");
  }
  ~DecodedPng() { cairo_surface_destroy(surface_); }
  DecodedPng(const DecodedPng&) = delete;
  DecodedPng& operator=(const DecodedPng&) = delete;

  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  /// 0xRRGGBB (the figures are opaque).
  std::uint32_t rgb(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    std::uint32_t pixel;
    std::memcpy(&pixel, row + 4 * x, 4);
    return pixel & 0xFFFFFF;
  }
  /// Fraction of pixels that are not white, sampled on every other row and column.
  double ink() const {
    long count = 0, total = 0;
    for (int y = 0; y < height(); y += 2)
      for (int x = 0; x < width(); x += 2, ++total) count += rgb(x, y) != 0xFFFFFF;
    return double(count) / double(total);
  }

 private:
  static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
    auto* self = static_cast<DecodedPng*>(closure);
    if (self->offset_ + length > self->bytes_.size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, self->bytes_.data() + self->offset_, length);
    self->offset_ += length;
    return CAIRO_STATUS_SUCCESS;
  }
  const std::string& bytes_;
  std::size_t offset_ = 0;
  cairo_surface_t* surface_;
};

}  // namespace poecal::reports::test
