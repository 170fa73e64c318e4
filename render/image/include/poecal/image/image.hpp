// Images as poecal's renders and figures hold them: pixels in cairo's ARGB32
// layout, so that the renderer's frames, the report's surfaces and PNG files
// (png.hpp) pass between them without conversion.
#pragma once

#include "poecal/image/large_allocation.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace poecal::image {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// An image's pixels: frame-sized, so in huge pages (large_allocation.hpp).
using Pixels = std::vector<std::uint32_t, LargeAllocator<std::uint32_t>>;

/// Pixels in cairo's ARGB32 layout (premultiplied alpha, one uint32 a pixel,
/// 0xAARRGGBB), top row first.
struct Image {
  int width = 0, height = 0;
  Pixels pixels;

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0) {}
  std::uint32_t& at(int x, int y) { return pixels[index(x, y)]; }
  std::uint32_t at(int x, int y) const { return pixels[index(x, y)]; }
  /// The pixel with its alpha divided out.
  Rgba8 color(int x, int y) const;
  /// Every pixel has alpha 255.
  bool opaque() const;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
};

/// Rows of 32-bit pixels that someone else owns (a cairo surface's data): a
/// stride in bytes, and whether the alpha byte means anything.
struct ImageView {
  enum class Format { argb32, rgb24 };  // rgb24: 0x00RRGGBB, the top byte unused
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;  // bytes from one row to the next
  const unsigned char* data = nullptr;
  Format format = Format::argb32;

  static ImageView of(const Image& image) {
    return {image.width, image.height, static_cast<std::ptrdiff_t>(image.width) * 4,
            reinterpret_cast<const unsigned char*>(image.pixels.data()), Format::argb32};
  }
  std::uint32_t at(int x, int y) const;
};

}  // namespace poecal::image
