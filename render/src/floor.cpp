#include "floor.hpp"

#include "gpu_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace poecal::render {

namespace {

constexpr double kFloorReach = 0.6;      // the floor reaches this many robot sizes beyond the robot
constexpr double kShadowHeight = 0.18;   // of the floor's half size: the height at which a surface shades e^-1 as much
constexpr int kBlurPasses = 3;           // box blurs: nearly Gaussian
constexpr double kBlurFraction = 0.024;  // box radius, of the floor's width

/// Three box blurs of radius r along rows, then columns: deterministic and separable.
void blur(std::vector<float>& v, int n, int r) {
  std::vector<float> tmp(v.size());
  for (int pass = 0; pass < kBlurPasses; ++pass)
    for (int axis = 0; axis < 2; ++axis) {
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          float sum = 0;
          for (int k = -r; k <= r; ++k) {
            const int c = std::clamp(b + k, 0, n - 1);
            sum += axis == 0 ? v[static_cast<std::size_t>(a * n + c)] : v[static_cast<std::size_t>(c * n + a)];
          }
          const std::size_t out = axis == 0 ? static_cast<std::size_t>(a * n + b) : static_cast<std::size_t>(b * n + a);
          tmp[out] = sum / static_cast<float>(2 * r + 1);
        }
      v.swap(tmp);
    }
}

}  // namespace

double grid_spacing(double size) {
  const double raw = std::max(size, 1e-6) / 12;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw / 1.5) return m * decade;
  return 10 * decade;
}

FloorPlacement place_floor(std::span<const Vec3> points) {
  FloorPlacement f;
  if (points.empty()) return f;
  Vec3 lo = points.front(), hi = lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = std::max((hi - lo).norm(), 1e-3);
  f.center = Vec3(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
  f.half_size = 0.5 * std::max(hi.x() - lo.x(), hi.y() - lo.y()) + kFloorReach * size;
  f.grid = grid_spacing(size);
  return f;
}

std::vector<float> contact_shadow(const FloorPlacement& floor, const std::vector<const GpuMesh*>& meshes,
                                  const std::vector<Eigen::Matrix4d>& models, int n) {
  std::vector<float> shade(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0f);
  const double texel = 2 * floor.half_size / n;
  const double height = kShadowHeight * floor.half_size;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const GpuMesh& mesh = *meshes[m];
    std::vector<Eigen::Vector3d> p(mesh.positions.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d w = models[m].topLeftCorner<3, 3>() * mesh.positions[i].cast<double>() +
                                models[m].topRightCorner<3, 1>();
      p[i] = {(w.x() - floor.center.x() + floor.half_size) / texel,
              (w.y() - floor.center.y() + floor.half_size) / texel, std::max(0.0, w.z() - floor.center.z())};
    }
    for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
      const Eigen::Vector3d &a = p[mesh.triangles[t]], &b = p[mesh.triangles[t + 1]], &c = p[mesh.triangles[t + 2]];
      // the lowest corner sets the darkness: a thin band at any height would otherwise flicker
      const float dark = static_cast<float>(std::exp(-std::min({a.z(), b.z(), c.z()}) / height));
      if (dark < 0.02f) continue;
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
      const int x1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
      const int y1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
      const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          const double w0 = (b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px);
          const double w1 = (c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px);
          const double w2 = area - w0 - w1;
          // inside, either winding (edge-on triangles leave their vertices, below)
          const bool inside = std::abs(area) < 1e-9 ? false
                              : area > 0            ? w0 >= 0 && w1 >= 0 && w2 >= 0
                                                    : w0 <= 0 && w1 <= 0 && w2 <= 0;
          if (!inside) continue;
          float& s = shade[static_cast<std::size_t>(y * n + x)];
          s = std::max(s, dark);
        }
    }
    // vertices too, so that triangles smaller than a texel leave their mark
    for (const Eigen::Vector3d& v : p) {
      const int x = static_cast<int>(std::floor(v.x())), y = static_cast<int>(std::floor(v.y()));
      if (x < 0 || y < 0 || x >= n || y >= n) continue;
      float& s = shade[static_cast<std::size_t>(y * n + x)];
      s = std::max(s, static_cast<float>(std::exp(-v.z() / height)));
    }
  }
  blur(shade, n, std::max(1, static_cast<int>(std::lround(kBlurFraction * n))));
  return shade;
}

}  // namespace poecal::render
