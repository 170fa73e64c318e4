// Rendered images and their PNG files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::render {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// Pixels in cairo's ARGB32 layout (premultiplied alpha, one uint32 a pixel,
/// 0xAARRGGBB), top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0) {}
  std::uint32_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  /// The pixel with its alpha divided out.
  Rgba8 color(int x, int y) const;
};

/// PNG bytes, written by cairo: the same image always gives the same bytes.
std::string encode_png(const Image& image);

/// Reads a PNG file (the tests' baselines); an InputError when it cannot.
Image read_png(const std::filesystem::path& path);

}  // namespace poecal::render
