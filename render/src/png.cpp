// PNG files through cairo, which writes the same bytes for the same pixels
// (no time stamps, fixed compression settings).
#include "poecal/render/image.hpp"

#include "poecal/calib/error.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace poecal::render {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Rgba8 Image::color(int x, int y) const {
  const std::uint32_t p = at(x, y);
  const auto a = static_cast<std::uint8_t>(p >> 24);
  auto channel = [a](std::uint32_t c) {
    return static_cast<std::uint8_t>(a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
  };
  return {channel((p >> 16) & 0xff), channel((p >> 8) & 0xff), channel(p & 0xff), a};
}

std::string encode_png(const Image& image) {
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, image.width);
  if (stride != image.width * 4) throw std::logic_error("encode_png: unexpected cairo stride");
  // cairo only reads the pixels, but its API takes them non-const
  Surface surface(cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels.data())), CAIRO_FORMAT_ARGB32,
      image.width, image.height, stride));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo: {}", cairo_status_to_string(cairo_surface_status(surface.get()))));
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), append, &bytes);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo cannot write the PNG: {}", cairo_status_to_string(status)));
  return bytes;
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
