// A PNG's compressed pixel data as it is, for a PDF to embed without
// decoding it (FlateDecode with the PNG predictors, ISO 32000-1 7.4.4.4), and
// the small inflation a PDF writer needs to recognise its own streams.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace poecal::image {

/// An 8-bit RGB, non-interlaced PNG's size and its IDAT chunks' data, joined:
/// one zlib stream of filtered rows. None for other PNGs or bytes that are
/// not a PNG.
struct PngRgbData {
  int width = 0, height = 0;
  std::string idat;
};
std::optional<PngRgbData> png_rgb_data(std::span<const unsigned char> png);

/// The zlib stream `deflated`, inflated, when that is at most `most` bytes;
/// none when it is longer or not a zlib stream.
std::optional<std::string> inflate_at_most(std::string_view deflated, std::size_t most);

}  // namespace poecal::image
