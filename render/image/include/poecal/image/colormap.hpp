// The colour scale of data figures: viridis (van der Walt and Smith, 2015,
// matplotlib's default), perceptually uniform, monotone in lightness and
// readable with the common colour-vision deficiencies. Shared by the renders
// (marker colours) and the reports (colour bars), so both show one scale; and
// the error arrows' grey, which the renders draw and the reports' legend shows.
#pragma once

#include "poecal/image/image.hpp"

namespace poecal::image {

/// viridis at t in [0, 1] (clamped; NaN gives the low end), as opaque sRGB:
/// linear between the map's published values at t = 0, 1/8, ..., 1.
Rgba8 viridis(double t);

/// The error arrows' dark grey (sRGB, 0 to 1 in each channel): distinct from
/// every colour of the scale, which starts at a dark violet.
inline constexpr double kErrorArrowGrey = 0.25;

}  // namespace poecal::image
