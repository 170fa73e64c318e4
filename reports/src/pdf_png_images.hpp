// Renders go into the PDF as the zlib data their PNG files already hold,
// instead of cairo compressing their pixels again (at zlib's default level,
// a third of the report's time). PDF's FlateDecode with the PNG predictors
// (ISO 32000-1, 7.4.4.4) reads a PNG's IDAT data as it is. cairo has no way
// to take them, so each such image is drawn as a small placeholder that
// names it, and the placeholders' streams are replaced in the finished file.
#pragma once

#include "poecal/image/png_data.hpp"

#include <cairo.h>

#include <string>
#include <vector>

namespace poecal::reports {

using PngImageData = image::PngRgbData;

/// The placeholder of image `index` (0 to 255): a 2 x 1 RGB24 surface whose
/// pixels name it. The caller destroys it.
cairo_surface_t* placeholder_surface(int index);
inline constexpr int kPlaceholderWidth = 2, kPlaceholderHeight = 1;

/// `pdf` (as cairo wrote it) with the stream of each placeholder `index`
/// replaced by images[index]; placeholders of an index without data, and
/// everything else, stay as they are. `replaced`: how many streams were.
/// Throws std::runtime_error when the file is not laid out as cairo lays it
/// out.
std::string with_png_images(std::string pdf, const std::vector<const PngImageData*>& images, int* replaced = nullptr);

}  // namespace poecal::reports
