// The error field's markers: a cube of half-edge 0.75 r covers fewer pixels
// than a sphere of radius r (2.25 r^2 against pi r^2 seen face on), a true-colour marker shows
// its colour where it faces the viewer, and Renderer::camera is the camera the
// frame was drawn with (checked with the tests' own pinhole projection).
#include "poecal/render/camera.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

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

bool background(Rgba8 c) { return c.r > 250 && c.g > 250 && c.b > 250; }

/// Pixels that are not the white background within `half` pixels of `centre`.
int covered(const Image& image, const Eigen::Vector2d& centre, int half) {
  int n = 0;
  for (int y = static_cast<int>(centre.y()) - half; y <= static_cast<int>(centre.y()) + half; ++y)
    for (int x = static_cast<int>(centre.x()) - half; x <= static_cast<int>(centre.x()) + half; ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && !background(image.color(x, y))) ++n;
  return n;
}

TEST(Markers, ACubeAndASphereOfOneRadiusDifferInArea) {
  RenderOptions o = test::test_options(View::front);
  const Scene scene = two_markers(true);
  const Image image = shared_renderer().render(scene, o);
  const Camera camera = shared_renderer().camera(scene, o);
  const Eigen::Vector2d sphere = test::project(camera, scene.markers[0].position, o.width, o.height);
  const Eigen::Vector2d cube = test::project(camera, scene.markers[1].position, o.width, o.height);
  const int half = static_cast<int>(std::abs(cube.x() - sphere.x()) / 2) - 1;
  const double a_sphere = covered(image, sphere, half), a_cube = covered(image, cube, half);
  ASSERT_GT(a_sphere, 50);
  // face on, (2 * 0.75)^2 / pi = 0.716; antialiased edges blur it a little
  EXPECT_NEAR(a_cube / a_sphere, 2.25 / M_PI, 0.08) << a_cube << " against " << a_sphere;
}

TEST(Markers, TrueColourShowsTheColourFacingTheViewer) {
  const RenderOptions o = test::test_options(View::front);
  for (const bool true_color : {true, false}) {
    const Scene scene = two_markers(true_color);
    const Image image = shared_renderer().render(scene, o);
    const Eigen::Vector2d c =
        test::project(shared_renderer().camera(scene, o), scene.markers[1].position, o.width, o.height);
    // the cube's face towards a front view faces the viewer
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
