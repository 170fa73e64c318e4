#include "screen_rectangle.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace poecal::render {

Rect box_rectangle(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix4d& model_view_projection,
                   int width, int height) {
  std::array<Eigen::Vector4d, 8> clip;
  for (int c = 0; c < 8; ++c)
    clip[static_cast<std::size_t>(c)] = model_view_projection * Eigen::Vector4d(c & 1 ? hi.x() : lo.x(),
                                                                                c & 2 ? hi.y() : lo.y(),
                                                                                c & 4 ? hi.z() : lo.z(), 1.0);
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0})
      if (std::all_of(clip.begin(), clip.end(), [&](const Eigen::Vector4d& p) { return side * p[axis] > p.w(); }))
        return {};
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  const auto add = [&](const Eigen::Vector4d& p) {
    const double x = (p.x() / p.w() + 1) * 0.5 * width, y = (p.y() / p.w() + 1) * 0.5 * height;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  const auto in_front = [](const Eigen::Vector4d& p) { return p.z() + p.w(); };  // >= 0: before the near plane
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector4d& a = clip[static_cast<std::size_t>(c)];
    if (in_front(a) >= 0) add(a);
    for (const int bit : {1, 2, 4}) {  // each edge of the box once, where it crosses the near plane
      if (c & bit) continue;
      const Eigen::Vector4d& b = clip[static_cast<std::size_t>(c | bit)];
      const double da = in_front(a), db = in_front(b);
      if ((da < 0) != (db < 0)) add(a + da / (da - db) * (b - a));
    }
  }
  if (x1 < x0) return {};
  return {static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
          static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
}

void mark_tiles(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view_projection, int width, int height,
                TileMask& tiles, std::vector<Rect>& rectangles) {
  tiles.reset(width, height);
  rectangles.clear();
  for (const DrawItem& item : items) {
    rectangles.push_back(box_rectangle(item.mesh->lo, item.mesh->hi, view_projection * item.model, width, height));
    tiles.mark(rectangles.back());
  }
}

}  // namespace poecal::render
