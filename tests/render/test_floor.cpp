// The floor of documentation figures: its pixels below the robot, the contact
// shadow darker near the robot than farther out, and framing that keeps the
// robot and every marker inside the margin. Pixels are found by projecting
// known floor points with the renderer's camera (render_test_support's
// pinhole model, not the renderer's matrices).
#include "floor.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace poecal::render {
namespace {

using test::project;
using test::shared_renderer;
using test::test_options;

/// A red 0.2 x 0.2 x 0.4 m box standing on z = 0.
Scene box_scene(bool floor) {
  Scene s;
  RobotInstance& r = s.robots.emplace_back();
  r.name = "box";
  r.links = {SE3::identity()};
  LinkVisual v;
  v.shape = VisualShape::box;
  v.size = Vec3(0.2, 0.2, 0.4);
  v.origin = SE3{Mat3::Identity(), Vec3(0, 0, 0.2)};
  v.color = Eigen::Vector4d(0.8, 0.1, 0.1, 1);
  r.visuals.push_back(v);
  s.floor = floor;
  return s;
}

struct Pixel {
  int r, g, b;
};

Pixel at(const Image& image, const Camera& c, const Vec3& p) {
  const Eigen::Vector2d q = project(c, p, image.width, image.height);
  const std::uint32_t v =
      image.pixels[static_cast<std::size_t>(static_cast<int>(q.y()) * image.width + static_cast<int>(q.x()))];
  return {static_cast<int>((v >> 16) & 255), static_cast<int>((v >> 8) & 255), static_cast<int>(v & 255)};
}

bool grey(const Pixel& p) { return std::abs(p.r - p.g) <= 2 && std::abs(p.g - p.b) <= 2; }

// Floor points at grid cell centres (the grid is 5 cm here), on the two sides
// the iso camera sees: 2.5 cm from the box and 7.5 cm from it.
const Vec3 kNearX(0.125, 0.025, 0), kFarX(0.175, 0.025, 0), kNearY(0.025, -0.125, 0), kFarY(0.025, -0.175, 0);

TEST(Floor, IsBelowTheRobotInTheFloorColour) {
  const RenderOptions o = test_options();
  ASSERT_DOUBLE_EQ(grid_spacing(Vec3(0.2, 0.2, 0.4).norm()), 0.05);
  const Image with = shared_renderer().render(box_scene(true), o);
  const Image without = shared_renderer().render(box_scene(false), o);
  const Camera c = shared_renderer().camera(box_scene(true), o);
  for (const Vec3& p : {kFarX, kFarY}) {
    const Pixel f = at(with, c, p);
    EXPECT_TRUE(grey(f));
    EXPECT_NEAR(f.r, 240, 6);  // the floor's grey, 0.94
    const Pixel w = at(without, c, p);
    EXPECT_EQ(w.r + w.g + w.b, 3 * 255);  // white background without the floor
  }
}

TEST(Floor, ContactShadowDarkensTheFloorNearTheRobot) {
  const RenderOptions o = test_options();
  const Image image = shared_renderer().render(box_scene(true), o);
  const Camera c = shared_renderer().camera(box_scene(true), o);
  for (const auto& [near, far] : {std::pair{kNearX, kFarX}, std::pair{kNearY, kFarY}}) {
    const Pixel n = at(image, c, near), f = at(image, c, far);
    EXPECT_TRUE(grey(n));  // floor, not the box
    EXPECT_LT(n.r, f.r - 10);
  }
}

/// A red base box (link 0) 0.3 m above a green box (link 1) standing on z = 0:
/// an arm posed below its base.
Scene raised_base_scene(bool floor) {
  Scene s = box_scene(floor);
  RobotInstance& r = s.robots.front();
  r.links = {SE3{Mat3::Identity(), Vec3(0, 0, 0.5)}, SE3::identity()};
  r.visuals.front().size = Vec3(0.2, 0.2, 0.1);  // z 0.45 to 0.55
  r.visuals.front().origin = SE3::identity();
  LinkVisual below = r.visuals.front();
  below.link = 1;
  below.origin = SE3{Mat3::Identity(), Vec3(0.3, 0, 0.05)};  // z 0 to 0.1, beside the pedestal
  below.color = Eigen::Vector4d(0.1, 0.7, 0.1, 1);
  r.visuals.push_back(below);
  return s;
}

TEST(Floor, APedestalHoldsUpABasePosedAboveIt) {
  const RenderOptions o = test_options();
  for (const bool floor : {true, false}) {
    const Scene s = raised_base_scene(floor);
    const Image image = shared_renderer().render(s, o);
    const Camera c = shared_renderer().camera(s, o);
    const Pixel mid = at(image, c, Vec3(0, 0, 0.2));  // under the base, on the pedestal's axis
    if (floor) {
      // the pedestal's blue-grey (0.58, 0.59, 0.61, shaded), not the floor's 0.94 nor a box's red or green
      EXPECT_LE(mid.r, mid.b);
      EXPECT_LT(mid.b - mid.r, 16);
      EXPECT_LT(mid.r, 200) << mid.r << " " << mid.g << " " << mid.b;
    } else {
      EXPECT_EQ(mid.r + mid.g + mid.b, 3 * 255);  // no floor, nothing to stand on
    }
  }
  // a base on the floor needs none: the floor beside the box is the floor's grey
  const Image standing = shared_renderer().render(box_scene(true), o);
  EXPECT_NEAR(at(standing, shared_renderer().camera(box_scene(true), o), kFarX).r, 240, 6);
}

TEST(Floor, GridIsARoundLengthNearATwelfthOfTheScene) {
  EXPECT_DOUBLE_EQ(grid_spacing(1.2), 0.1);
  EXPECT_DOUBLE_EQ(grid_spacing(12), 1);
  EXPECT_DOUBLE_EQ(grid_spacing(0.3), 0.02);
}

TEST(Framing, KeepsEveryRobotPointAndMarkerInsideTheMargin) {
  RenderOptions o = test_options();
  Scene s = box_scene(true);
  Marker m;
  m.position = Vec3(0.7, 0.3, 0.5);  // far out: framing must include it
  s.markers.push_back(m);
  const Camera c = shared_renderer().camera(s, o);
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.4 : 0.0);
  points.push_back(m.position);
  const double margin = 0.05 * o.height;  // frame_points keeps 6% free at the tightest side
  for (const Vec3& p : points) {
    const Eigen::Vector2d q = project(c, p, o.width, o.height);
    EXPECT_GE(q.x(), margin);
    EXPECT_LE(q.x(), o.width - margin);
    EXPECT_GE(q.y(), margin);
    EXPECT_LE(q.y(), o.height - margin);
  }
}

}  // namespace
}  // namespace poecal::render
