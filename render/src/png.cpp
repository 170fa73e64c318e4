// PNG files: written with libpng, read with cairo.
#include "poecal/render/image.hpp"

#include "poecal/core/error.hpp"

#include <cairo.h>
#include <png.h>
#include <fmt/format.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace poecal::render {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;


}  // namespace

Rgba8 Image::color(int x, int y) const {
  const std::uint32_t p = at(x, y);
  const auto a = static_cast<std::uint8_t>(p >> 24);
  auto channel = [a](std::uint32_t c) {
    return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
  };
  return {channel((p >> 16) & 0xff), channel((p >> 8) & 0xff), channel(p & 0xff), a};
}

namespace {

void append_png(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush_png(png_structp) {}

bool opaque(const Image& image) {
  for (std::uint32_t p : image.pixels)
    if ((p >> 24) != 0xff) return false;
  return true;
}

/// libpng reports errors by longjmp: nothing with a destructor lives in here.
bool write_png(png_structp png, png_infop info, const Image& image, bool rgba, unsigned char* row, std::string* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, append_png, flush_png);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               rgba ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  const int channels = rgba ? 4 : 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = image.at(x, y);
      // opaque pixels need no division by their alpha
      const Rgba8 c = p >> 24 == 0xff ? Rgba8{static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
                                              static_cast<std::uint8_t>(p), 0xff}
                                      : image.color(x, y);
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

// libpng directly, with fast settings (the UP filter, zlib level 1): cairo's
// own writer took 75 ms of a 220 ms frame. Fixed settings and no time stamp:
// the same pixels give the same bytes.
std::string encode_png(const Image& image) {
  const bool rgba = !opaque(image);
  std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * 4);
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = info && write_png(png, info, image, rgba, row.data(), &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("cannot encode the PNG");
  return out;
}

Image read_png(const std::filesystem::path& path) {
  Surface surface(cairo_image_surface_create_from_png(path.c_str()));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw_input_error(path.string(), 0, "", "cannot read the PNG: {}",
                      cairo_status_to_string(cairo_surface_status(surface.get())));
  cairo_surface_flush(surface.get());
  Image image(cairo_image_surface_get_width(surface.get()), cairo_image_surface_get_height(surface.get()));
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const cairo_format_t format = cairo_image_surface_get_format(surface.get());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(&image.at(0, y), data + static_cast<std::ptrdiff_t>(y) * stride, static_cast<std::size_t>(image.width) * 4);
    if (format == CAIRO_FORMAT_RGB24)
      for (int x = 0; x < image.width; ++x) image.at(x, y) |= 0xff000000u;
  }
  return image;
}

}  // namespace poecal::render
