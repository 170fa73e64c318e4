// Reading PNG files with libpng's simplified API into premultiplied ARGB32,
// rounded as cairo rounds, so a decoded render equals the frame it came from.
#include "poecal/image/image_error.hpp"
#include "poecal/image/png.hpp"

#include <fmt/format.h>
#include <png.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace poecal::image {

namespace {

/// c a / 255, rounded as cairo's multiply_alpha does.
std::uint32_t premultiply(std::uint32_t c, std::uint32_t a) {
  const std::uint32_t t = c * a + 0x80;
  return (t + (t >> 8)) >> 8;
}

/// Frees libpng's state whichever way decoding leaves.
struct ReadState {
  png_image png{};
  ~ReadState() { png_image_free(&png); }
};

}  // namespace

Image decode_png(std::string_view bytes, std::string_view source) {
  ReadState s;
  s.png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&s.png, bytes.data(), bytes.size()))
    throw ImageError(fmt::format("{}: cannot read the PNG: {}", source, s.png.message));
  s.png.format = PNG_FORMAT_BGRA;
  std::vector<unsigned char> bgra(PNG_IMAGE_SIZE(s.png));
  if (!png_image_finish_read(&s.png, nullptr, bgra.data(), 0, nullptr))
    throw ImageError(fmt::format("{}: cannot read the PNG: {}", source, s.png.message));
  Image image(static_cast<int>(s.png.width), static_cast<int>(s.png.height));
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const unsigned char* p = &bgra[4 * i];
    const std::uint32_t a = p[3];
    image.pixels[i] = a << 24 | premultiply(p[2], a) << 16 | premultiply(p[1], a) << 8 | premultiply(p[0], a);
  }
  return image;
}

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError(fmt::format("{}: cannot open the PNG", path.string()));
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return decode_png(bytes, path.string());
}

}  // namespace poecal::image
