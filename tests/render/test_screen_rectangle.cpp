// The pixels a mesh's box can reach, against boxes placed by hand in front
// of, around and behind a camera: no GL involved.
#include "screen_rectangle.hpp"

#include "poecal/render/camera.hpp"

#include <gtest/gtest.h>

namespace poecal::render {
namespace {

constexpr int kFrameWidth = 640, kFrameHeight = 480;

/// A camera at the origin looking down -z (GL's eye space), 60 degrees high.
Eigen::Matrix4d camera_projection() {
  Camera c;
  c.eye = Vec3::Zero();
  c.target = -Vec3::UnitZ();
  c.up = Vec3::UnitY();
  c.fov_y = 60.0 * M_PI / 180;
  c.near = 0.1;
  c.far = 100;
  return projection_matrix(c, static_cast<double>(kFrameWidth) / kFrameHeight) * view_matrix(c);
}

TEST(ScreenRectangle, ABoxInFrontIsItsProjectionOnePixelWider) {
  // a 0.2 m cube 2 m ahead: 0.1 / (2 tan 30 deg) of the half height each side of the centre
  const Rect r = box_rectangle({-0.1, -0.1, -2.1}, {0.1, 0.1, -1.9}, camera_projection(), kFrameWidth, kFrameHeight);
  const double half = 0.1 / (1.9 * std::tan(M_PI / 6)) * kFrameHeight / 2;  // its near face is the largest
  EXPECT_NEAR(r.x0, std::floor(kFrameWidth / 2 - half) - 1, 1.0);
  EXPECT_NEAR(r.x1, std::ceil(kFrameWidth / 2 + half) + 1, 1.0);
  EXPECT_NEAR(r.y0, std::floor(kFrameHeight / 2 - half) - 1, 1.0);
  EXPECT_NEAR(r.y1, std::ceil(kFrameHeight / 2 + half) + 1, 1.0);
}

TEST(ScreenRectangle, ABoxOutsideTheViewReachesNoPixel) {
  EXPECT_TRUE(
      box_rectangle({-0.1, -0.1, 1}, {0.1, 0.1, 2}, camera_projection(), kFrameWidth, kFrameHeight).empty());  // behind
  EXPECT_TRUE(
      box_rectangle({5, -0.1, -2.1}, {6, 0.1, -1.9}, camera_projection(), kFrameWidth, kFrameHeight).empty());  // right
  EXPECT_TRUE(
      box_rectangle({-0.1, 5, -2.1}, {0.1, 6, -1.9}, camera_projection(), kFrameWidth, kFrameHeight).empty());  // above
  EXPECT_TRUE(box_rectangle({-0.1, -0.1, -300}, {0.1, 0.1, -200}, camera_projection(), kFrameWidth, kFrameHeight)
                  .empty());  // far
}

// A long link passing beside the camera, in the right half of the view and
// behind it: clipped at the near plane, it stays in the right half instead
// of covering the frame, as its corners behind the camera would make it.
TEST(ScreenRectangle, ABoxReachingBehindTheCameraIsClippedAtTheNearPlane) {
  const Rect r = box_rectangle({0.5, -0.01, -3}, {0.7, 0.01, 2}, camera_projection(), kFrameWidth, kFrameHeight);
  ASSERT_FALSE(r.empty());
  EXPECT_GT(r.x0, kFrameWidth / 2);
  EXPECT_GT(r.y0, 0);
  EXPECT_LT(r.y1, kFrameHeight);
  EXPECT_GE(r.x1, kFrameWidth);  // it runs out of the frame on the right, towards the camera
}

/// A thin bar 2 m ahead, turned 45 degrees about the view axis.
struct SlantedBar {
  Eigen::Vector3d lo{-0.6, -0.02, -0.02}, hi{0.6, 0.02, 0.02};
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  SlantedBar() {
    model.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
    model(2, 3) = -2;
  }
};

int marked_tiles(const TileMask& t) {
  int n = 0;
  for (int ty = 0; ty < t.tiles_y(); ++ty)
    for (int tx = 0; tx < t.tiles_x(); ++tx) n += t.marked(tx, ty) ? 1 : 0;
  return n;
}

// Every point of the box lands in a marked tile, checked on a grid of points
// over its faces projected by hand; a slanted bar marks about its own tiles,
// far fewer than its rectangle holds.
TEST(ScreenRectangle, TilesOfABoxHoldItsProjectionAndLittleElse) {
  const SlantedBar bar;
  const Eigen::Matrix4d mvp = camera_projection() * bar.model;
  TileMask tiles;
  tiles.reset(kFrameWidth, kFrameHeight);
  mark_box_tiles(bar.lo, bar.hi, mvp, tiles, kFrameWidth, kFrameHeight);
  constexpr int kSteps = 40;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j)
      for (int k : {0, kSteps}) {  // two opposite faces of each pair, for each axis
        for (int axis = 0; axis < 3; ++axis) {
          Eigen::Vector3d t(i, j, k);
          std::swap(t[axis], t[2]);
          const Eigen::Vector3d p = bar.lo + (bar.hi - bar.lo).cwiseProduct(t / kSteps);
          const Eigen::Vector4d c = mvp * p.homogeneous();
          const int x = static_cast<int>(std::floor((c.x() / c.w() + 1) * 0.5 * kFrameWidth));
          const int y = static_cast<int>(std::floor((c.y() / c.w() + 1) * 0.5 * kFrameHeight));
          ASSERT_TRUE(tiles.marked(x / TileMask::kTile, y / TileMask::kTile)) << p.transpose();
        }
      }
  TileMask whole;
  whole.reset(kFrameWidth, kFrameHeight);
  whole.mark(box_rectangle(bar.lo, bar.hi, mvp, kFrameWidth, kFrameHeight));
  EXPECT_LT(marked_tiles(tiles), marked_tiles(whole) / 2);
}

}  // namespace
}  // namespace poecal::render
