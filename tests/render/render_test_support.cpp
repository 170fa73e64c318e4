#include "render_test_support.hpp"

#include "poecal/image/image_compare.hpp"
#include "poecal/image/png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace poecal::render::test {

Renderer& shared_renderer() {
  static Renderer renderer;
  return renderer;
}

RobotInstance mesh_instance(const std::string& mesh_path) {
  RobotInstance r;
  r.name = "mesh";
  r.links = {SE3::identity()};
  LinkVisual v;
  v.mesh = mesh_path;
  r.visuals.push_back(v);
  return r;
}

Eigen::Vector2d project(const Camera& c, const Vec3& p, int width, int height) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 r = f.cross(c.up).normalized();
  const Vec3 u = r.cross(f);
  const Vec3 d = p - c.eye;
  const double t = std::tan(0.5 * c.fov_y);
  const double aspect = static_cast<double>(width) / height;
  const double x = d.dot(r) / (d.dot(f) * t * aspect), y = d.dot(u) / (d.dot(f) * t);
  return {0.5 * (x + 1) * width, 0.5 * (1 - y) * height};
}

double hull_area(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const auto& p : pts) {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  double area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(area);
}

RenderOptions test_options(View view) {
  RenderOptions o;
  o.width = kTestWidth;
  o.height = kTestHeight;
  o.view = view;
  return o;
}

namespace {

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::string bytes = image::encode_png(image);
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

::testing::AssertionResult matches_baseline(const Image& image, const std::string& name) {
  const auto baseline = kBaselineDir / (name + ".png");
  const auto actual = kBaselineDir / (name + ".actual.png");
  if (const char* update = std::getenv("POECAL_UPDATE_BASELINES"); update && std::string(update) == "1") {
    write_png(baseline, image);
    return ::testing::AssertionSuccess() << "rewrote " << baseline;
  }
  if (!std::filesystem::exists(baseline)) {
    write_png(actual, image);
    return ::testing::AssertionFailure() << "no baseline " << baseline << "; the render is in " << actual;
  }
  const double difference = image::image_difference(image, image::read_png(baseline));
  if (difference > kBaselineThreshold) {
    write_png(actual, image);
    return ::testing::AssertionFailure() << name << " differs from its baseline by " << difference << " (threshold "
                                         << kBaselineThreshold << "); the render is in " << actual;
  }
  std::filesystem::remove(actual);
  return ::testing::AssertionSuccess();
}

}  // namespace poecal::render::test
