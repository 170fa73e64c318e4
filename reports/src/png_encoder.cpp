#include "png_encoder.hpp"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace poecal::reports {

namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush(png_structp) {}

/// cairo stores RGB24 pixels as native-endian 0x00RRGGBB words.
void to_rgb(const unsigned char* source, int width, unsigned char* row) {
  for (int x = 0; x < width; ++x) {
    std::uint32_t pixel;
    std::memcpy(&pixel, source + 4 * x, 4);
    row[3 * x] = static_cast<unsigned char>(pixel >> 16);
    row[3 * x + 1] = static_cast<unsigned char>(pixel >> 8);
    row[3 * x + 2] = static_cast<unsigned char>(pixel);
  }
}

/// libpng reports errors by longjmp: keep everything with a destructor
/// outside this function, which only touches what it is given.
bool write(png_structp png, png_infop info, cairo_surface_t* image, unsigned char* row, std::string* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  const int width = cairo_image_surface_get_width(image), height = cairo_image_surface_get_height(image);
  const int stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  png_set_write_fn(png, out, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    to_rgb(data + static_cast<std::ptrdiff_t>(y) * stride, width, row);
    png_write_row(png, row);
  }
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string encode_png(cairo_surface_t* image) {
  cairo_surface_flush(image);
  if (cairo_image_surface_get_format(image) != CAIRO_FORMAT_RGB24) throw std::logic_error("encode_png: not RGB24");
  std::vector<unsigned char> row(static_cast<std::size_t>(cairo_image_surface_get_width(image)) * 3);
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = info && write(png, info, image, row.data(), &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("report: writing the PNG failed");
  return out;
}

}  // namespace poecal::reports
