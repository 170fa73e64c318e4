// The error field's markers: a cube of half-edge 0.75 r and a sphere of
// radius r cover the areas their projections do, which differ, a true-colour marker shows
// its colour where it faces the viewer, and Renderer::camera is the camera the
// frame was drawn with (checked with the tests' own pinhole projection).
#include "poecal/render/camera.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace poecal::render {
namespace {

using image::Rgba8;
using test::shared_renderer;

constexpr double kRadius = 0.05;
constexpr Rgb kRed{0.8, 0.2, 0.1};

Scene two_markers(bool true_color) {
  Scene s;
  for (const auto& [x, shape] : {std::pair{-0.3, MarkerShape::sphere}, std::pair{0.3, MarkerShape::cube}}) {
    Marker& m = s.markers.emplace_back();
    m.position = Vec3(x, 0, 0);
    m.color = kRed;
    m.shape = shape;
    m.true_color = true_color;
  }
  s.marker_radius = kRadius;
  return s;
}

/// Pixels nearer the marker's colour than the white background (half-covered
/// edge pixels count half the time) within `half` pixels of `centre`.
int covered(const Image& image, const Eigen::Vector2d& centre, int half) {
  const double threshold = (3 * 255 + 255 * (kRed.r + kRed.g + kRed.b)) / 2;
  int n = 0;
  for (int y = static_cast<int>(centre.y()) - half; y <= static_cast<int>(centre.y()) + half; ++y)
    for (int x = static_cast<int>(centre.x()) - half; x <= static_cast<int>(centre.x()) + half; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const Rgba8 c = image.color(x, y);
      if (c.r + c.g + c.b < threshold) ++n;
    }
  return n;
}

// Expected areas from the tests' own projection: the hull of the cube's
// eight corners, and the disc of the sphere's projected radius.
TEST(Markers, ACubeAndASphereOfOneRadiusDifferInArea) {
  const RenderOptions o = test::test_options(View::iso);
  const Scene scene = two_markers(true);
  const Image image = shared_renderer().render(scene, o);
  const Camera camera = shared_renderer().camera(scene, o);
  auto at = [&](const Vec3& p) { return test::project(camera, p, o.width, o.height); };
  const Vec3 sphere = scene.markers[0].position, cube = scene.markers[1].position;
  const int half = static_cast<int>((at(cube) - at(sphere)).norm() / 2) - 1;
  const double a_sphere = covered(image, at(sphere), half), a_cube = covered(image, at(cube), half);

  std::vector<Eigen::Vector2d> corners;
  for (int c = 0; c < 8; ++c)
    corners.push_back(at(cube + 0.75 * kRadius * Vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1)));
  const Vec3 up = camera.up -
                  camera.up.dot((camera.target - camera.eye).normalized()) * (camera.target - camera.eye).normalized();
  const double rho = (at(sphere + kRadius * up.normalized()) - at(sphere)).norm();
  ASSERT_GT(rho, 5) << "markers too small to measure";
  EXPECT_NEAR(a_sphere / (M_PI * rho * rho), 1, 0.08);
  EXPECT_NEAR(a_cube / test::hull_area(corners), 1, 0.08);
  EXPECT_GT(std::abs(a_cube - a_sphere), 0.1 * a_sphere) << a_cube << " against " << a_sphere;
}

TEST(Markers, TrueColourShowsTheColourFacingTheViewer) {
  const RenderOptions o = test::test_options(View::front);
  for (const bool true_color : {true, false}) {
    const Scene scene = two_markers(true_color);
    const Image image = shared_renderer().render(scene, o);
    const Eigen::Vector2d c =
        test::project(shared_renderer().camera(scene, o), scene.markers[0].position, o.width, o.height);
    // at the sphere's projected centre its surface faces the eye
    const Rgba8 p = image.color(static_cast<int>(c.x()), static_cast<int>(c.y()));
    const int r = static_cast<int>(std::lround(kRed.r * 255)), g = static_cast<int>(std::lround(kRed.g * 255));
    if (true_color) {
      EXPECT_NEAR(p.r, r, 2);
      EXPECT_NEAR(p.g, g, 2);
    } else {
      EXPECT_LT(p.r, r - 4) << "shaded: darker than the colour where only the key and fill lights reach";
    }
  }
}

TEST(Markers, ProjectToImageAgreesWithTheRenderedFrame) {
  const RenderOptions o = test::test_options(View::iso);
  const Scene scene = two_markers(true);
  const Camera camera = shared_renderer().camera(scene, o);
  for (const Marker& m : scene.markers) {
    const auto mine = project_to_image(camera, m.position, o.width, o.height);
    ASSERT_TRUE(mine.has_value());
    EXPECT_LT((*mine - test::project(camera, m.position, o.width, o.height)).norm(), 1e-6);
  }
  Camera behind = camera;
  behind.target = 2 * camera.eye - camera.target;
  EXPECT_FALSE(project_to_image(behind, scene.markers[0].position, o.width, o.height).has_value());
}

}  // namespace
}  // namespace poecal::render
