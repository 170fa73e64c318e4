// PNG encoding tuned for figures: cairo's own writer tries every row filter
// at zlib's default level, which took three quarters of the report's time.
// Flat-coloured plots compress about as well with one filter and a fast level.
#pragma once

#include <cairo.h>

#include <string>

namespace poecal::reports {

/// Encodes an RGB24 image surface as an 8-bit RGB PNG; throws on failure.
std::string encode_png(cairo_surface_t* rgb24_image);

}  // namespace poecal::reports
