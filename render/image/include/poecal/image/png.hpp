// PNG files of images, written and read with libpng: fixed settings and no
// time stamp, so that the same pixels always give the same bytes.
#pragma once

#include "poecal/image/image.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace poecal::image {

struct PngOptions {
  /// zlib's level: 1 for renders (large, smooth), 3 for flat-coloured plots,
  /// which compress much better for little more time.
  int compression_level = 1;
  /// tEXt chunks (keyword, Latin-1 text), e.g. {"Title", ...}, {"Description",
  /// caption}: what a figure shows travels with the file.
  std::vector<std::pair<std::string, std::string>> text = {};
};

/// 8-bit RGB when every pixel is opaque (always for rgb24 views), else RGBA
/// with the alpha divided out; one row filter (UP). Throws ImageError.
std::string encode_png(const ImageView& image, const PngOptions& options = {});
inline std::string encode_png(const Image& image, const PngOptions& options = {}) {
  return encode_png(ImageView::of(image), options);
}

/// Any PNG libpng reads, as premultiplied ARGB32 (cairo's rounding). Throws
/// ImageError naming `source`.
Image decode_png(std::string_view bytes, std::string_view source = "PNG data");
Image read_png(const std::filesystem::path& path);

}  // namespace poecal::image
