#include "screen_rectangle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace poecal::render {

namespace {

/// The box's corners in front of the near plane and the points where its
/// edges cross that plane, in pixels: their convex hull is what it covers.
/// Empty when the box lies wholly outside one plane of the view volume.
std::vector<Eigen::Vector2d> box_outline(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                         const Eigen::Matrix4d& model_view_projection, int width, int height) {
  std::array<Eigen::Vector4d, 8> clip;
  for (int c = 0; c < 8; ++c)
    clip[static_cast<std::size_t>(c)] = model_view_projection * Eigen::Vector4d(c & 1 ? hi.x() : lo.x(),
                                                                                c & 2 ? hi.y() : lo.y(),
                                                                                c & 4 ? hi.z() : lo.z(), 1.0);
  std::vector<Eigen::Vector2d> points;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0})
      if (std::all_of(clip.begin(), clip.end(), [&](const Eigen::Vector4d& p) { return side * p[axis] > p.w(); }))
        return points;
  const auto add = [&](const Eigen::Vector4d& p) {
    points.emplace_back((p.x() / p.w() + 1) * 0.5 * width, (p.y() / p.w() + 1) * 0.5 * height);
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
  return points;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain, counter-clockwise.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

/// The tiles a convex polygon reaches, one pixel wider on each side: per
/// row of tiles, the x range of the polygon's edges within the row.
void mark_polygon(const std::vector<Eigen::Vector2d>& hull, TileMask& tiles) {
  constexpr double kEdge = 1;  // pixels, for the edge samples
  double y_lo = hull.front().y(), y_hi = y_lo;
  for (const Eigen::Vector2d& v : hull) {
    y_lo = std::min(y_lo, v.y());
    y_hi = std::max(y_hi, v.y());
  }
  const int ty0 = std::max(0, static_cast<int>(std::floor((y_lo - kEdge) / TileMask::kTile)));
  const int ty1 = std::min(tiles.tiles_y() - 1, static_cast<int>(std::floor((y_hi + kEdge) / TileMask::kTile)));
  for (int ty = ty0; ty <= ty1; ++ty) {
    const double a = ty * TileMask::kTile - kEdge, b = (ty + 1) * TileMask::kTile + kEdge;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d& p = hull[i];
      const Eigen::Vector2d& q = hull[(i + 1) % hull.size()];
      const double lo = std::max(a, std::min(p.y(), q.y())), hi = std::min(b, std::max(p.y(), q.y()));
      if (lo > hi) continue;
      for (const double y : {lo, hi}) {  // the edge's ends within the row
        const double x = p.y() == q.y() ? std::min(p.x(), q.x())
                                        : p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
        const double x_far = p.y() == q.y() ? std::max(p.x(), q.x()) : x;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x_far);
      }
    }
    if (x1 < x0) continue;
    tiles.mark({static_cast<int>(std::floor(x0 - kEdge)), ty * TileMask::kTile, static_cast<int>(std::ceil(x1 + kEdge)),
                (ty + 1) * TileMask::kTile});
  }
}

}  // namespace

Rect box_rectangle(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix4d& model_view_projection,
                   int width, int height) {
  const std::vector<Eigen::Vector2d> points = box_outline(lo, hi, model_view_projection, width, height);
  if (points.empty()) return {};
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  for (const Eigen::Vector2d& p : points) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  if (x1 < x0) return {};
  return {static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
          static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
}

void mark_box_tiles(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix4d& model_view_projection,
                    TileMask& tiles, int width, int height) {
  const std::vector<Eigen::Vector2d> points = box_outline(lo, hi, model_view_projection, width, height);
  if (!points.empty()) mark_polygon(convex_hull(points), tiles);
}

void mark_tiles(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view_projection, int width, int height,
                TileMask& tiles, std::vector<Rect>& rectangles) {
  tiles.reset(width, height);
  rectangles.clear();
  for (const DrawItem& item : items) {
    if (item.floor) {  // drawn apart, with tiles of its own
      rectangles.emplace_back();
      continue;
    }
    const Eigen::Matrix4d mvp = view_projection * item.model;
    rectangles.push_back(box_rectangle(item.mesh->lo, item.mesh->hi, mvp, width, height));
    mark_box_tiles(item.mesh->lo, item.mesh->hi, mvp, tiles, width, height);
  }
}

}  // namespace poecal::render
