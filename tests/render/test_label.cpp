// `--label`: the labelled render differs from the plain one only in its
// bands, and the scale bar's drawn length is its stated length projected at
// the robot's depth (with the test's own pinhole projection).
#include "poecal/pipeline/comparison.hpp"
#include "poecal/pipeline/label.hpp"
#include "poecal/reports/image_label.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace poecal::render {
namespace {

using test::project;
using test::shared_renderer;

Scene ur5_scene() {
  const Model nominal = *builtin_robot("ur5");
  pipeline::Comparison c;
  c.actual = &nominal;
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, 1.3, -0.9, -1.4, 0.3;
  return pipeline::comparison_scene(nominal, c, q, 1);
}

/// The longest run of dark pixels in `row`.
int longest_dark_run(const Image& image, int row) {
  int best = 0, run = 0;
  for (int x = 0; x < image.width; ++x) {
    const image::Rgba8 c = image.color(x, row);
    run = std::max({c.r, c.g, c.b}) < 80 ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

class Label : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(Label, ChangesOnlyItsBandsAndItsScaleBarMatchesTheProjection) {
  RenderOptions o;
  std::tie(o.width, o.height) = GetParam();
  const Scene scene = ur5_scene();
  const Image plain = shared_renderer().render(scene, o);
  const Camera camera = shared_renderer().camera(scene, o);
  const pipeline::ScaleBar bar = pipeline::scale_bar(camera, o.width, o.height);
  const Image labelled = pipeline::label_render(plain, "ur5: nominal and actual", "deviations drawn 1x", bar);

  const reports::LabelBands bands = reports::label_bands(o.width, o.height);
  int changed_outside = 0, changed_inside = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * o.width + x);
      const bool differs = plain.pixels[i] != labelled.pixels[i];
      const bool in_band = y < bands.top || y >= o.height - bands.bottom;
      (in_band ? changed_inside : changed_outside) += differs ? 1 : 0;
    }
  EXPECT_EQ(changed_outside, 0);
  EXPECT_GT(changed_inside, o.width);

  // the stated length, projected across the view at the camera's target
  const Vec3 f = (camera.target - camera.eye).normalized();
  const Vec3 right = f.cross(camera.up).normalized();
  const double expected = (project(camera, camera.target + 0.5 * bar.metres * right, o.width, o.height) -
                           project(camera, camera.target - 0.5 * bar.metres * right, o.width, o.height))
                              .norm();
  const reports::ScaleBarPlacement placed = reports::scale_bar_placement(o.width, o.height, bar.pixels);
  EXPECT_NEAR(longest_dark_run(labelled, placed.row), expected, 2.0);
  EXPECT_GT(expected, 0.1 * o.width);  // a bar one can read
  const double mantissa = bar.metres / std::pow(10.0, std::floor(std::log10(bar.metres) + 1e-9));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
      << bar.metres;
}

INSTANTIATE_TEST_SUITE_P(Sizes, Label, ::testing::Values(std::pair{640, 480}, std::pair{1280, 960}));

}  // namespace
}  // namespace poecal::render
