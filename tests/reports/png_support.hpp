// Reading the PNG bytes the report writes, for pixel checks.
#pragma once

#include "poecal/image/png.hpp"

#include <cstdint>
#include <string>

namespace poecal::reports::test {

class DecodedPng {
 public:
  explicit DecodedPng(const std::string& bytes) : image_(image::decode_png(bytes)) {}

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  /// 0xRRGGBB (the figures are opaque).
  std::uint32_t rgb(int x, int y) const { return image_.at(x, y) & 0xFFFFFF; }
  /// Fraction of pixels that are not white, sampled on every other row and column.
  double ink() const {
    long count = 0, total = 0;
    for (int y = 0; y < height(); y += 2)
      for (int x = 0; x < width(); x += 2, ++total) count += rgb(x, y) != 0xFFFFFF;
    return double(count) / double(total);
  }

 private:
  image::Image image_;
};

}  // namespace poecal::reports::test
