#include "poecal/image/image.hpp"

#include <algorithm>
#include <cstring>

namespace poecal::image {

Rgba8 Image::color(int x, int y) const {
  const std::uint32_t p = at(x, y);
  const auto a = static_cast<std::uint8_t>(p >> 24);
  auto channel = [a](std::uint32_t c) {
    return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
  };
  return {channel((p >> 16) & 0xff), channel((p >> 8) & 0xff), channel(p & 0xff), a};
}

bool Image::opaque() const {
  return std::all_of(pixels.begin(), pixels.end(), [](std::uint32_t p) { return (p >> 24) == 0xff; });
}

std::uint32_t ImageView::at(int x, int y) const {
  std::uint32_t p;
  std::memcpy(&p, data + y * stride + 4 * static_cast<std::ptrdiff_t>(x), 4);
  return format == Format::rgb24 ? p | 0xff000000u : p;
}

}  // namespace poecal::image
