// How different two images are, for image tests against stored baselines (as
// f3d's image comparison): one number, 0 for equal pixels.
#pragma once

#include "poecal/image/image.hpp"

namespace poecal::image {

/// Per pixel, the largest difference of its four premultiplied ARGB channels
/// in [0, 1]; the image's difference is the mean over its pixels; 1 when the
/// sizes differ. A shape shifted by one pixel along its outline gives about
/// 0.003 at 320 x 240.
double image_difference(const Image& a, const Image& b);

}  // namespace poecal::image
