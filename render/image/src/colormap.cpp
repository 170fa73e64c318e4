#include "poecal/image/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace poecal::image {

namespace {

// matplotlib's viridis sampled at i/8 (also R's viridisLite::viridis(9)):
// viridis() interpolates linearly between them.
constexpr std::array<std::array<int, 3>, 9> kViridis{{{68, 1, 84},
                                                      {71, 44, 122},
                                                      {59, 81, 139},
                                                      {44, 113, 142},
                                                      {33, 144, 141},
                                                      {39, 173, 129},
                                                      {92, 200, 99},
                                                      {170, 220, 50},
                                                      {253, 231, 37}}};

}  // namespace

Rgba8 viridis(double t) {
  if (!(t > 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double x = t * (kViridis.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const double f = x - static_cast<double>(i);
  auto channel = [&](std::size_t c) {
    const double v = kViridis[i][c] + f * (kViridis[i + 1][c] - kViridis[i][c]);
    return static_cast<std::uint8_t>(std::lround(v));
  };
  return {channel(0), channel(1), channel(2), 255};
}

}  // namespace poecal::image
