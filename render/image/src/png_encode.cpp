// libpng directly, with fast settings (the UP filter, a low zlib level):
// cairo's own writer tries every row filter at zlib's default level, which
// took 75 ms of a 220 ms frame and three quarters of a report's time.
#include "poecal/image/image_error.hpp"
#include "poecal/image/png.hpp"

#include <png.h>

#include <csetjmp>
#include <vector>

namespace poecal::image {

namespace {

void append_png(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush_png(png_structp) {}

bool opaque(const ImageView& image) {
  if (image.format == ImageView::Format::rgb24) return true;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if ((image.at(x, y) >> 24) != 0xff) return false;
  return true;
}

/// A pixel with its alpha divided out; opaque pixels need no division.
Rgba8 unpremultiplied(std::uint32_t p) {
  const auto a = static_cast<std::uint8_t>(p >> 24);
  if (a == 0xff)
    return {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8), static_cast<std::uint8_t>(p), 0xff};
  auto channel = [a](std::uint32_t c) {
    return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
  };
  return {channel((p >> 16) & 0xff), channel((p >> 8) & 0xff), channel(p & 0xff), a};
}

/// libpng reports errors by longjmp: nothing with a destructor lives in here.
bool write_png(png_structp png, png_infop info, const ImageView& image, bool rgba, const PngOptions& options,
               unsigned char* row, std::vector<png_text>& text, std::string* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, append_png, flush_png);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, options.compression_level);
  if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
  png_write_info(png, info);
  const int channels = rgba ? 4 : 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 c = unpremultiplied(image.at(x, y));
      unsigned char* px = row + x * channels;
      px[0] = c.r, px[1] = c.g, px[2] = c.b;
      if (rgba) px[3] = c.a;
    }
    png_write_row(png, row);
  }
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string encode_png(const ImageView& image, const PngOptions& options) {
  const bool rgba = !opaque(image);
  std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * 4);
  std::string out;
  std::vector<png_text> text(options.text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(options.text[i].first.c_str());  // libpng only reads them
    text[i].text = const_cast<char*>(options.text[i].second.c_str());
    text[i].text_length = options.text[i].second.size();
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = info && write_png(png, info, image, rgba, options, row.data(), text, &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw ImageError("cannot encode the PNG");
  return out;
}

}  // namespace poecal::image
