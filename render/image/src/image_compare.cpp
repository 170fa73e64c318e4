#include "poecal/image/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

namespace poecal::image {

double image_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 1;
  if (a.pixels.empty()) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    int largest = 0;
    for (int shift = 0; shift < 32; shift += 8) {
      const int ca = static_cast<int>((a.pixels[i] >> shift) & 0xff),
                cb = static_cast<int>((b.pixels[i] >> shift) & 0xff);
      largest = std::max(largest, std::abs(ca - cb));
    }
    sum += largest / 255.0;
  }
  return sum / static_cast<double>(a.pixels.size());
}

}  // namespace poecal::image
