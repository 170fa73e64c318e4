#include "poecal/render/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace poecal::render {

namespace {

// A long lens flattens perspective the way figures of machines usually are.
constexpr double kFovY = 28.0 * M_PI / 180.0;
// Framing is iterated: centring the projected extent changes the distance a
// little, and two more passes bring it below a pixel.
constexpr int kFramingPasses = 3;

struct Basis {
  Vec3 right, up, back;  // back = towards the eye
};

Basis view_basis(View view) {
  const Vec3 back = view_direction(view);
  const Vec3 up_hint = view == View::top ? Vec3::UnitY() : Vec3::UnitZ();
  const Vec3 right = up_hint.cross(back).normalized();
  return {right, back.cross(right), back};
}

}  // namespace

std::optional<View> parse_view(std::string_view name) {
  for (const View v : {View::iso, View::front, View::side, View::top, View::tool})
    if (view_name(v) == name) return v;
  return std::nullopt;
}

std::string_view view_name(View view) {
  switch (view) {
    case View::iso: return "iso";
    case View::front: return "front";
    case View::side: return "side";
    case View::top: return "top";
    case View::tool: return "tool";
  }
  return "";
}

Vec3 view_direction(View view) {
  switch (view) {
    case View::iso:
    case View::tool: return Vec3(0.55, -1.0, 0.62).normalized();
    case View::front: return -Vec3::UnitY();
    case View::side: return Vec3::UnitX();
    case View::top: return Vec3::UnitZ();
  }
  return Vec3::UnitZ();
}

Camera frame_points(std::span<const Vec3> points, View view, double aspect, double margin) {
  if (points.empty()) throw std::invalid_argument("frame_points: no points");
  const Basis b = view_basis(view);
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Vec3 target = 0.5 * (lo + hi);
  const double ty = std::tan(0.5 * kFovY) * (1 - 2 * margin);
  const double tx = ty * aspect;
  double distance = 0;
  for (int pass = 0; pass < kFramingPasses; ++pass) {
    // the nearest distance at which every point is inside the frustum
    distance = 0;
    for (const Vec3& p : points) {
      const Vec3 r = p - target;
      const double z = r.dot(b.back);
      distance = std::max({distance, z + std::abs(r.dot(b.right)) / tx, z + std::abs(r.dot(b.up)) / ty});
    }
    distance = std::max(distance, 1e-6);
    // move the target to the middle of the projected extent
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (const Vec3& p : points) {
      const Vec3 r = p - target;
      const double depth = distance - r.dot(b.back);
      x_lo = std::min(x_lo, r.dot(b.right) / depth);
      x_hi = std::max(x_hi, r.dot(b.right) / depth);
      y_lo = std::min(y_lo, r.dot(b.up) / depth);
      y_hi = std::max(y_hi, r.dot(b.up) / depth);
    }
    target += distance * (0.5 * (x_lo + x_hi) * b.right + 0.5 * (y_lo + y_hi) * b.up);
  }
  Camera camera;
  camera.target = target;
  camera.eye = target + distance * b.back;
  camera.up = b.up;
  camera.fov_y = kFovY;
  double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
  for (const Vec3& p : points) {
    const double depth = (camera.eye - p).dot(b.back);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  camera.near = std::max(0.5 * nearest, 1e-3 * distance);
  camera.far = 1.5 * farthest + camera.near;
  return camera;
}

Eigen::Matrix4d view_matrix(const Camera& c) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 r = f.cross(c.up).normalized();
  const Vec3 u = r.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& c, double aspect) {
  const double f = 1 / std::tan(0.5 * c.fov_y);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (c.far + c.near) / (c.near - c.far);
  m(2, 3) = 2 * c.far * c.near / (c.near - c.far);
  m(3, 2) = -1;
  return m;
}

std::optional<Eigen::Vector2d> project_to_image(const Camera& camera, const Vec3& p, int width, int height) {
  const Eigen::Vector4d clip = projection_matrix(camera, static_cast<double>(width) / height) * view_matrix(camera) *
                               Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (clip.w() <= 0) return std::nullopt;
  // normalised device coordinates: y up; the image's rows go down
  return Eigen::Vector2d((clip.x() / clip.w() + 1) * 0.5 * width, (1 - clip.y() / clip.w()) * 0.5 * height);
}

}  // namespace poecal::render
