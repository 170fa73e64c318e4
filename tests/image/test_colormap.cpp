// The colour map of the error field: viridis's published values at its ends
// and at its middle, and lightness (CIE L*, computed here from sRGB) rising
// all the way, so that a larger error always reads lighter.
#include "poecal/image/colormap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace poecal::image {
namespace {

/// CIE 1976 L* of an sRGB colour (IEC 61966-2-1 transfer, D65 luminance weights).
double lightness(Rgba8 c) {
  auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
  return y > 216.0 / 24389 ? 116 * std::cbrt(y) - 16 : y * 24389.0 / 27;
}

void expect_near(Rgba8 c, int r, int g, int b, int tolerance) {
  EXPECT_NEAR(c.r, r, tolerance);
  EXPECT_NEAR(c.g, g, tolerance);
  EXPECT_NEAR(c.b, b, tolerance);
  EXPECT_EQ(c.a, 255);
}

// matplotlib's _cm_listed.py: viridis's first (#440154), middle (entry 128 of
// 256, #21918c) and last (#fde725) colours
TEST(Colormap, ViridisEndsAndMiddleAreThePublishedColours) {
  expect_near(viridis(0), 0x44, 0x01, 0x54, 0);
  expect_near(viridis(1), 0xfd, 0xe7, 0x25, 0);
  expect_near(viridis(0.5), 0x21, 0x91, 0x8c, 2);
}

TEST(Colormap, OutOfRangeClampsToTheEnds) {
  EXPECT_EQ(viridis(-3), viridis(0));
  EXPECT_EQ(viridis(7), viridis(1));
  EXPECT_EQ(viridis(std::nan("")), viridis(0));
}

TEST(Colormap, LightnessRisesMonotonically) {
  // 64 steps: neighbours differ by about 1.2 L*, far above the 8-bit rounding
  double previous = lightness(viridis(0));
  for (int i = 1; i <= 64; ++i) {
    const double l = lightness(viridis(i / 64.0));
    EXPECT_GT(l, previous) << "at t = " << i / 64.0;
    previous = l;
  }
  // 1024 steps: never falls by more than what rounding each channel to 8 bits moves L* (< 0.25)
  previous = lightness(viridis(0));
  for (int i = 1; i <= 1024; ++i) {
    const double l = lightness(viridis(i / 1024.0));
    EXPECT_GT(l, previous - 0.25) << "at t = " << i / 1024.0;
    previous = std::max(previous, l);
  }
  // from dark violet to light yellow: L* from about 16 to about 92
  EXPECT_LT(lightness(viridis(0)), 20);
  EXPECT_GT(lightness(viridis(1)), 85);
}

}  // namespace
}  // namespace poecal::image
