// The actual robot's silhouette outline (issue 17): where the calibrated robot
// coincides with the actual one and covers it, the outline shows the actual
// robot. Checked against masks of the robot rendered alone with the same camera.
#include "poecal/core/kinematics.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/render/colors.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace poecal::render {
namespace {

using test::shared_renderer;
using test::test_options;

constexpr std::uint32_t kOutlineArgb = 0xffd55e00;  // kActualColor, opaque

RobotInstance ur5(const Eigen::VectorXd& q, const Rgb& color, const Vec3& shift = Vec3::Zero()) {
  const Model m = *builtin_robot("ur5");
  RobotInstance r;
  r.name = "ur5";
  for (const SE3& l : link_placements(m, q)) r.links.push_back(SE3{Mat3::Identity(), shift} * l);
  r.visuals = m.visuals;
  r.color = color;
  r.opacity = 0.62;
  return r;
}

Eigen::VectorXd bent() {
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, 1.3, -0.9, -1.4, 0.3;
  return q;
}

/// The actual robot (outlined unless `outline` is false) under a calibrated
/// one at the same place, or `shift` away.
Scene overlay(bool outline, const Vec3& shift = Vec3::Zero()) {
  Scene s;
  s.robots.push_back(ur5(bent(), kActualColor, shift));
  if (outline) s.robots.back().outline = kActualColor;
  s.robots.push_back(ur5(bent(), kCalibratedColor));
  return s;
}

/// Pixels the actual robot covers, rendered alone with the overlay's camera
/// (the calibrated robot there, but fully transparent, so that it frames).
std::vector<bool> actual_mask(const Vec3& shift, const RenderOptions& o) {
  Scene s = overlay(false, shift);
  s.robots[0].opacity = 1;
  s.robots[1].opacity = 0;
  const Image image = shared_renderer().render(s, o);
  std::vector<bool> mask(image.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.pixels[i] != 0xffffffffu;
  return mask;
}

/// Mask pixels with a pixel outside the mask among their 4 neighbours.
int silhouette_length(const std::vector<bool>& mask, int w, int h) {
  int n = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const auto at = [&](int u, int v) { return mask[static_cast<std::size_t>(v * w + u)]; };
      if (at(x, y) && (!at(x - 1, y) || !at(x + 1, y) || !at(x, y - 1) || !at(x, y + 1))) ++n;
    }
  return n;
}

/// Distance in pixels (Chebyshev) from (x, y) to the nearest pixel outside the mask.
int distance_to_outside(const std::vector<bool>& mask, int w, int h, int x, int y) {
  for (int r = 0; r < 8; ++r)
    for (int v = y - r; v <= y + r; ++v)
      for (int u = x - r; u <= x + r; ++u)
        if (u < 0 || v < 0 || u >= w || v >= h || !mask[static_cast<std::size_t>(v * w + u)]) return r;
  return 8;
}

int count_outline(const Image& image) {
  int n = 0;
  for (const std::uint32_t p : image.pixels) n += p == kOutlineArgb ? 1 : 0;
  return n;
}

TEST(Outline, ShowsTheCoveredActualRobotAlongItsSilhouette) {
  const RenderOptions o = test_options();
  const int length = silhouette_length(actual_mask(Vec3::Zero(), o), o.width, o.height);
  ASSERT_GT(length, 200);
  const Image with = shared_renderer().render(overlay(true), o);
  const Image without = shared_renderer().render(overlay(false), o);
  // the calibrated robot covers the actual one: only the outline shows it
  EXPECT_GT(count_outline(with), length / 2);
  EXPECT_LT(count_outline(without), length / 50);
}

TEST(Outline, FollowsTheActualRobotWhenItMoves) {
  const RenderOptions o = test_options();
  const Vec3 shift(0, 0.35, 0.1);
  const std::vector<bool> moved = actual_mask(shift, o), still = actual_mask(Vec3::Zero(), o);
  const Image image = shared_renderer().render(overlay(true, shift), o);
  int on_moved = 0, elsewhere = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      if (image.pixels[static_cast<std::size_t>(y * o.width + x)] != kOutlineArgb) continue;
      const std::size_t i = static_cast<std::size_t>(y * o.width + x);
      // on the moved robot: within the line width of its silhouette, or on an inner depth edge
      if (!moved[i]) ++elsewhere;
      else if (distance_to_outside(moved, o.width, o.height, x, y) <= 2) ++on_moved;
    }
  const int length = silhouette_length(moved, o.width, o.height);
  EXPECT_GT(on_moved, length / 3);
  EXPECT_EQ(elsewhere, 0);
  // not where the actual robot was
  int on_still_only = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    on_still_only += image.pixels[i] == kOutlineArgb && still[i] && !moved[i] ? 1 : 0;
  EXPECT_EQ(on_still_only, 0);
}

TEST(Outline, IsInTheOverlayCaption) {
  const Model nominal = *builtin_robot("ur5");
  pipeline::Comparison c;
  c.actual = &nominal;
  c.calibrated = &nominal;
  const Eigen::VectorXd q = bent();
  EXPECT_NE(pipeline::comparison_caption(nominal, c, q, 1).find("outlined in vermilion"), std::string::npos);
  EXPECT_TRUE(pipeline::comparison_scene(nominal, c, q, 1).robots[1].outline.has_value());
}

}  // namespace
}  // namespace poecal::render
