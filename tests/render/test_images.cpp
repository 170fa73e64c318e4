// Rendered images: baselines for the cube of every format, the UR5 and a
// three-robot overlay; and properties that need no baseline.
#include "poecal/core/error.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/image/image_compare.hpp"
#include "poecal/image/png.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/render/camera.hpp"
#include "poecal/render/colors.hpp"
#include "render_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace poecal::render {
namespace {

using image::encode_png;
using image::image_difference;
using image::Rgba8;
using pipeline::Comparison;
using pipeline::comparison_scene;
using test::hull_area;
using test::kDataDir;
using test::matches_baseline;
using test::mesh_instance;
using test::project;
using test::shared_renderer;
using test::test_options;
using ::testing::HasSubstr;

const std::string kDemoActual = std::string(POECAL_SOURCE_DIR) + "/assets/demo/ur5_actual.json";

Scene cube_scene(const std::string& file) {
  Scene s;
  s.robots.push_back(mesh_instance((kDataDir / file).string()));
  return s;
}

/// nominal, the demo's actual UR5, and a calibrated model between them, with
/// their deviations magnified 20 times, at a bent configuration.
Scene three_robot_scene() {
  const Model nominal = *builtin_robot("ur5");
  const Model actual = load_model_file(kDemoActual);
  const MinimalModel minimal(nominal);
  const Model calibrated =
      minimal.actual_model(Eigen::VectorXd::Constant(minimal.parameter_count(), 5e-4), "calibrated");
  Comparison c;
  c.actual = &actual;
  c.calibrated = &calibrated;
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, 1.3, -0.9, -1.4, 0.3;
  return comparison_scene(nominal, c, q, 20);
}

// ---------------------------------------------------------------------------
// Baselines

class CubeImage : public ::testing::TestWithParam<std::string> {};

TEST_P(CubeImage, MatchesBaseline) {
  EXPECT_TRUE(matches_baseline(shared_renderer().render(cube_scene(GetParam()), test_options()),
                               test::mesh_test_name(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Images, CubeImage, ::testing::ValuesIn(test::kCubeMeshes),
                         [](const auto& info) { return test::mesh_test_name(info.param); });

TEST(Images, Ur5AtZeroMatchesBaseline) {
  Scene s;
  s.robots.push_back(comparison_scene(*builtin_robot("ur5"), {}, Eigen::VectorXd::Zero(6), 1).robots.front());
  EXPECT_TRUE(matches_baseline(shared_renderer().render(s, test_options()), "ur5_zero_iso"));
}

TEST(Images, ThreeRobotOverlayMatchesBaseline) {
  EXPECT_TRUE(matches_baseline(shared_renderer().render(three_robot_scene(), test_options()), "ur5_overlay_iso"));
}

// ---------------------------------------------------------------------------
// Properties

class Silhouette : public ::testing::TestWithParam<View> {};

TEST_P(Silhouette, CubeCoversItsProjectedArea) {
  RenderOptions o = test_options(GetParam());
  o.background = Background::transparent;
  const Image image = shared_renderer().render(cube_scene("cube_binary.stl"), o);
  double covered = 0;
  for (const std::uint32_t p : image.pixels) covered += static_cast<double>(p >> 24) / 255.0;
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  const Camera camera = frame_points(corners, GetParam(), static_cast<double>(o.width) / o.height);
  std::vector<Eigen::Vector2d> projected;
  for (const Vec3& c : corners) projected.push_back(project(camera, c, o.width, o.height));
  const double expected = hull_area(projected);
  // coverage counts partial edge pixels by their alpha, so only rounding of
  // the 4 samples per pixel is left: well below 1% at this size
  EXPECT_NEAR(covered / expected, 1.0, 0.01) << covered << " pixels covered, " << expected << " expected";
}

INSTANTIATE_TEST_SUITE_P(Images, Silhouette, ::testing::Values(View::iso, View::front, View::top),
                         [](const auto& info) { return std::string(view_name(info.param)); });

/// The hue of a pixel in degrees, or -1 when it is nearly grey or white.
double hue(const Rgba8& c) {
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi - lo < 0.15 || c.a < 128) return -1;
  double h = hi == r   ? std::fmod((g - b) / (hi - lo), 6.0)
             : hi == g ? (b - r) / (hi - lo) + 2
                       : (r - g) / (hi - lo) + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

struct HueCount {
  int vermilion = 0, blue = 0, grey = 0;
};

HueCount count_hues(const Image& image, int x0, int x1) {
  HueCount n;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgba8 c = image.color(x, y);
      if (c.a < 128 || (c.r > 245 && c.g > 245 && c.b > 245)) continue;
      const double h = hue(c);
      if (h < 0) ++n.grey;
      else if (h < 40 || h > 340) ++n.vermilion;
      else if (h > 180 && h < 230) ++n.blue;
    }
  return n;
}

TEST(Images, EachRobotsColourIsInItsPanel) {
  RenderOptions o = test_options();
  o.layout = Layout::side_by_side;
  o.width = 3 * 160;
  const Image image = shared_renderer().render(three_robot_scene(), o);
  const HueCount nominal = count_hues(image, 0, 160), actual = count_hues(image, 160, 320),
                 calibrated = count_hues(image, 320, 480);
  // the triads add a few red, green and blue pixels to every panel
  EXPECT_GT(nominal.grey, 10 * (nominal.vermilion + nominal.blue));
  EXPECT_GT(actual.vermilion, 10 * actual.blue);
  EXPECT_GT(calibrated.blue, 10 * calibrated.vermilion);
  EXPECT_GT(actual.vermilion, 1000);
  EXPECT_GT(calibrated.blue, 1000);
}

TEST(Images, OverlayShowsEveryRobotsColour) {
  const HueCount n = count_hues(shared_renderer().render(three_robot_scene(), test_options()), 0, test::kTestWidth);
  EXPECT_GT(n.vermilion, 500);
  EXPECT_GT(n.blue, 500);
  EXPECT_GT(n.grey, 100);
}

TEST(Images, SameSceneGivesTheSameBytes) {
  const Scene scene = three_robot_scene();
  const std::string first = encode_png(shared_renderer().render(scene, test_options()));
  Renderer another;  // a fresh context, shaders and meshes
  EXPECT_EQ(encode_png(another.render(scene, test_options())), first);
  EXPECT_EQ(encode_png(shared_renderer().render(scene, test_options())), first);
}

// Scenes alike but for their markers' colours: the robots are drawn once,
// and each image is still the one render() gives its scene.
TEST(Images, RenderEachGivesEachScenesOwnImage) {
  Scene a = three_robot_scene();
  a.floor = false;
  a.markers.push_back({});
  a.markers.back().position = a.robots.front().links.back().p;
  a.markers.back().color = {0.9, 0.6, 0.0};
  Scene b = a;
  b.markers.back().color = {0.0, 0.45, 0.7};
  RenderOptions o = test_options();
  o.band_rows = 40;  // several bands
  const std::vector<Image> both = shared_renderer().render_each({a, b}, o);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(encode_png(both[0]), encode_png(shared_renderer().render(a, o)));
  EXPECT_EQ(encode_png(both[1]), encode_png(shared_renderer().render(b, o)));
  EXPECT_NE(encode_png(both[0]), encode_png(both[1]));
}

// A frame is drawn in bands of rows; where they meet, nothing may show.
TEST(Images, BandsDoNotChangeTheImage) {
  const Scene scene = three_robot_scene();
  RenderOptions whole = test_options();
  whole.height = 2 * test::kTestHeight;
  whole.band_rows = whole.height;
  RenderOptions bands = whole;
  bands.band_rows = 40;  // 64 rows: 8 bands, the last one short
  const Image a = shared_renderer().render(scene, whole), b = shared_renderer().render(scene, bands);
  EXPECT_LT(image_difference(a, b), 1e-4);
  bands.layout = whole.layout = Layout::side_by_side;
  EXPECT_LT(image_difference(shared_renderer().render(scene, whole), shared_renderer().render(scene, bands)), 1e-4);
}

TEST(Images, SizeAndBackgroundAreAsAsked) {
  RenderOptions o = test_options(View::front);
  o.width = 123;
  o.height = 77;
  o.background = Background::transparent;
  const Image image = shared_renderer().render(cube_scene("cube.obj"), o);
  EXPECT_EQ(image.width, 123);
  EXPECT_EQ(image.height, 77);
  EXPECT_EQ(image.at(0, 0), 0u);          // a transparent corner
  EXPECT_EQ(image.color(61, 38).a, 255);  // the cube's middle
  o.background = Background::white;
  EXPECT_EQ(shared_renderer().render(cube_scene("cube.obj"), o).at(0, 0), 0xffffffffu);
}

TEST(Images, MissingMeshIsAnErrorNamingTheFile) {
  Scene s = cube_scene("cube.obj");
  s.robots.push_back(mesh_instance("/nonexistent/folder/link3.stl"));
  try {
    shared_renderer().render(s, test_options());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/folder/link3.stl: no such mesh file"));
  }
}

// prepare() reads the meshes on another thread: the error still names the file
TEST(Images, MissingMeshIsAnErrorWhenPreparing) {
  Scene s = cube_scene("cube.obj");
  s.robots.push_back(mesh_instance("/nonexistent/folder/link3.stl"));
  Renderer renderer;
  try {
    renderer.prepare(s, test_options(), 2);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/folder/link3.stl: no such mesh file"));
  }
  EXPECT_NO_THROW(renderer.render(cube_scene("cube.obj"), test_options()));  // the renderer stays usable
}

TEST(Images, TinyOrHugeSizeIsAnError) {
  RenderOptions o = test_options();
  o.width = 0;
  EXPECT_THROW(shared_renderer().render(cube_scene("cube.obj"), o), InputError);
  o.width = 100000;
  EXPECT_THROW(shared_renderer().render(cube_scene("cube.obj"), o), InputError);
  o.height = 100000;  // prepare() allocates no 40 GB of frames for it first
  Renderer prepared;
  EXPECT_THROW(prepared.prepare(cube_scene("cube.obj"), o, 2), InputError);
}

}  // namespace
}  // namespace poecal::render
