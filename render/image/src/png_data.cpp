#include "poecal/image/png_data.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>

namespace poecal::image {

namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

}  // namespace

std::optional<PngRgbData> png_rgb_data(std::span<const unsigned char> png) {
  static constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 33 || !std::equal(kSignature.begin(), kSignature.end(), png.begin())) return std::nullopt;
  PngRgbData d;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = be32(&png[at]);
    if (length > png.size() - at - 12) return std::nullopt;
    const std::string_view type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    const unsigned char* data = &png[at + 8];
    if (type == "IHDR") {
      // 8 bits, RGB, deflate, adaptive filters, not interlaced
      if (length != 13 || data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 || data[12] != 0)
        return std::nullopt;
      d.width = static_cast<int>(be32(data));
      d.height = static_cast<int>(be32(data + 4));
    } else if (type == "IDAT") {
      d.idat.append(reinterpret_cast<const char*>(data), length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (d.width <= 0 || d.height <= 0 || d.idat.empty()) return std::nullopt;
  return d;
}

std::optional<std::string> inflate_at_most(std::string_view deflated, std::size_t most) {
  std::string out(most + 1, '\0');  // one more: a longer stream does not fit
  uLongf size = static_cast<uLongf>(out.size());
  const int status = uncompress(reinterpret_cast<Bytef*>(out.data()), &size,
                                reinterpret_cast<const Bytef*>(deflated.data()), static_cast<uLong>(deflated.size()));
  if (status != Z_OK || size > most) return std::nullopt;
  out.resize(size);
  return out;
}

}  // namespace poecal::image
