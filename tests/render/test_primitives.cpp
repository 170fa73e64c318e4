// URDF primitives as drawn: their tessellation's normals, the pixel area each
// covers against its projection worked out here, links off the chain where
// their joints put them, and the TIAGo of docs/real-robots.md in one piece.
#include "poecal/image/png.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/render/camera.hpp"
#include "primitives.hpp"
#include "render_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace poecal::render {
namespace {

using image::Rgba8;
using test::hull_area;
using test::project;
using test::shared_renderer;
using test::test_options;

// ---------------------------------------------------------------------------
// Tessellation

TriangleMesh mesh_of(const LinkVisual& v) {
  const Eigen::Vector3f s = v.size.cast<float>();
  switch (v.shape) {
    case VisualShape::box: return box_mesh(s);
    case VisualShape::cylinder: return cylinder_mesh(s.x(), s.y());
    default: return sphere_mesh(s.x());
  }
}

const std::vector<LinkVisual>& shapes() {
  static const std::vector<LinkVisual> v{primitive_visual(0, VisualShape::box, Vec3(0.3, 0.2, 0.1), SE3::identity()),
                                         primitive_visual(0, VisualShape::cylinder, Vec3(0.05, 0.4, 0),
                                                          SE3::identity()),
                                         primitive_visual(0, VisualShape::sphere, Vec3(0.15, 0, 0), SE3::identity())};
  return v;
}

std::string shape_name(VisualShape s) {
  return s == VisualShape::box ? "box" : s == VisualShape::cylinder ? "cylinder" : "sphere";
}

class Primitive : public ::testing::TestWithParam<LinkVisual> {};

// Outward, unit normals whose triangles wind the same way: GL may cull back
// faces and the shading is that of the shape.
TEST_P(Primitive, NormalsPointOutAndAgreeWithTheWinding) {
  const LinkVisual& v = GetParam();
  const TriangleMesh m = mesh_of(v);
  ASSERT_GT(m.triangle_count(), 0u);
  const Eigen::Vector3f h = (v.size / 2).cast<float>();
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3f &p = m.positions[i], &n = m.normals[i];
    EXPECT_NEAR(n.norm(), 1, 1e-5);
    // the exact normal of the surface the vertex lies on
    Eigen::Vector3f want;
    if (v.shape == VisualShape::sphere) {
      EXPECT_NEAR(p.norm(), v.size.x(), 1e-6);
      want = p.normalized();
    } else if (v.shape == VisualShape::cylinder) {
      const bool cap = std::abs(n.z()) > 0.5f;
      // size: (radius, length, 0)
      const float radius = static_cast<float>(v.size.x()), half_length = h.y();
      if (cap) EXPECT_NEAR(std::abs(p.z()), half_length, 1e-6);
      else EXPECT_NEAR(Eigen::Vector2f(p.x(), p.y()).norm(), radius, 1e-6);
      want = cap ? Eigen::Vector3f(0, 0, p.z() > 0 ? 1.0f : -1.0f) : Eigen::Vector3f(p.x(), p.y(), 0).normalized();
    } else {
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      EXPECT_NEAR(std::abs(p[axis]), h[axis], 1e-6);
      want = Eigen::Vector3f::Zero();
      want[axis] = p[axis] > 0 ? 1.0f : -1.0f;
    }
    EXPECT_LT((n - want).norm(), 1e-5) << i;
  }
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const Eigen::Vector3f face = (m.positions[i1] - m.positions[i0]).cross(m.positions[i2] - m.positions[i0]);
    EXPECT_GT(face.dot(m.normals[i0] + m.normals[i1] + m.normals[i2]), 0) << "triangle " << t / 3;
  }
}

// ---------------------------------------------------------------------------
// Covered pixels against the projected silhouette

/// Points of the exact shape's outline as the eye sees it: the box's corners,
/// the cylinder's two rims, the circle where the sphere's tangent cone from
/// the eye touches it. Their projections' hull is the silhouette.
std::vector<Vec3> outline(const LinkVisual& v, const Vec3& eye) {
  constexpr int kSamples = 720;
  std::vector<Vec3> pts;
  const auto circle = [&](const Vec3& centre, const Vec3& a, const Vec3& b, double radius) {
    for (int k = 0; k < kSamples; ++k) {
      const double t = 2 * M_PI * k / kSamples;
      pts.push_back(centre + radius * (std::cos(t) * a + std::sin(t) * b));
    }
  };
  const Mat3& R = v.origin.R;
  if (v.shape == VisualShape::box) {
    for (int i = 0; i < 8; ++i)
      pts.push_back(v.origin * Vec3((i & 1 ? 0.5 : -0.5) * v.size.x(), (i & 2 ? 0.5 : -0.5) * v.size.y(),
                                    (i & 4 ? 0.5 : -0.5) * v.size.z()));
  } else if (v.shape == VisualShape::cylinder) {
    for (const double z : {-0.5 * v.size.y(), 0.5 * v.size.y()})
      circle(v.origin * Vec3(0, 0, z), R.col(0), R.col(1), v.size.x());
  } else {
    const double r = v.size.x(), d = (eye - v.origin.p).norm();
    const Vec3 n = (eye - v.origin.p) / d;
    const Vec3 a = n.unitOrthogonal(), b = n.cross(a);
    circle(v.origin.p + (r * r / d) * n, a, b, r * std::sqrt(1 - r * r / (d * d)));
  }
  return pts;
}

RobotInstance primitive_instance(const LinkVisual& v) {
  RobotInstance r;
  r.name = "primitive";
  r.links = {SE3::identity()};
  r.visuals = {v};
  return r;
}

class PrimitiveSilhouette : public ::testing::TestWithParam<std::tuple<LinkVisual, View>> {};

TEST_P(PrimitiveSilhouette, CoversItsProjectedArea) {
  LinkVisual v = std::get<0>(GetParam());
  v.origin = {(Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.7, Vec3::UnitX())).toRotationMatrix(),
              Vec3(0.1, -0.2, 0.3)};
  RenderOptions o = test_options(std::get<1>(GetParam()));
  o.background = Background::transparent;
  Scene scene;
  scene.robots = {primitive_instance(v)};
  const Image image = shared_renderer().render(scene, o);
  double covered = 0;
  for (const std::uint32_t p : image.pixels) covered += static_cast<double>(p >> 24) / 255.0;
  // the renderer frames the tessellation's vertices; the area is the exact shape's
  std::vector<Vec3> vertices;
  for (const Eigen::Vector3f& p : mesh_of(v).positions) vertices.push_back(v.origin * p.cast<double>());
  const Camera camera = frame_points(vertices, o.view, static_cast<double>(o.width) / o.height);
  std::vector<Eigen::Vector2d> projected;
  for (const Vec3& p : outline(v, camera.eye)) projected.push_back(project(camera, p, o.width, o.height));
  const double expected = hull_area(projected);
  // 64 facets around: the inscribed outline is 0.2% smaller than the circle's
  EXPECT_NEAR(covered / expected, 1.0, 0.015) << covered << " pixels covered, " << expected << " expected";
  EXPECT_GT(expected, 0.1 * o.width * o.height);  // the shape fills the frame
}

INSTANTIATE_TEST_SUITE_P(Images, Primitive, ::testing::ValuesIn(shapes()),
                         [](const auto& info) { return shape_name(info.param.shape); });

INSTANTIATE_TEST_SUITE_P(Images, PrimitiveSilhouette,
                         ::testing::Combine(::testing::ValuesIn(shapes()),
                                            ::testing::Values(View::iso, View::front, View::top)),
                         [](const auto& info) {
                           return shape_name(std::get<0>(info.param).shape) + "_" +
                                  std::string(view_name(std::get<1>(info.param)));
                         });

TEST(Images, PrimitivesGiveTheSameBytesEachTime) {
  Scene scene;
  for (const LinkVisual& v : shapes()) scene.robots.push_back(primitive_instance(v));
  scene.robots[1].visuals[0].origin.p = Vec3(0.4, 0, 0);
  scene.robots[2].visuals[0].origin.p = Vec3(0, 0.4, 0);
  scene.robots[2].visuals[0].color = Vec4(0.1, 0.5, 0.9, 1);
  const std::string first = image::encode_png(shared_renderer().render(scene, test_options()));
  Renderer another;  // a fresh context and primitive cache
  EXPECT_EQ(image::encode_png(another.render(scene, test_options())), first);
  EXPECT_EQ(image::encode_png(shared_renderer().render(scene, test_options())), first);
  if (const char* dir = std::getenv("POECAL_TEST_IMAGES_DIR"))  // to look at
    std::ofstream(std::string(dir) + "/primitives.png", std::ios::binary) << first;
}

// ---------------------------------------------------------------------------
// Links off the chain, placed by their joints

/// base (blue box) -j1 (revolute about z)-> l1 -> tool; off the chain: a red
/// box fixed to l1 at 0.4 along x, and a green box 0.4 along y of the head,
/// which turns about z on the revolute `neck` from the base.
constexpr const char* kOffChain = R"(<?xml version="1.0"?>
<robot name="offchain">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <material name="green"><color rgba="0 1 0 1"/></material>
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="blue"/></visual></link>
  <link name="l1"/>
  <link name="tool"/>
  <link name="plate"><visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="red"/></visual></link>
  <link name="head"><visual><origin xyz="0 0.4 0"/><geometry><box size="0.1 0.1 0.1"/></geometry>
    <material name="green"/></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l1"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
  <joint name="plate_joint" type="fixed"><parent link="l1"/><child link="plate"/><origin xyz="0.4 0 0"/></joint>
  <joint name="neck" type="revolute"><parent link="base"/><child link="head"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>
)";

double hue_of(const Rgba8& c) {
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi - lo < 0.3) return -1;
  double h = hi == r   ? std::fmod((g - b) / (hi - lo), 6.0)
             : hi == g ? (b - r) / (hi - lo) + 2
                       : (r - g) / (hi - lo) + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

/// The centroids (pixels) of the red, green and blue parts of the top view.
std::array<Eigen::Vector2d, 3> colour_centroids(double q1, double neck) {
  UrdfOptions options{"base", "tool", {}};
  if (neck != 0) options.joint_values = {{"neck", neck}};
  const Model model = parse_urdf(kOffChain, "offchain.urdf", options).model;
  Scene scene = pipeline::comparison_scene(model, {}, Eigen::VectorXd::Constant(1, q1), 1);
  scene.robots.front().tool.reset();  // its red, green and blue axes would count
  const Image image = shared_renderer().render(scene, test_options(View::top));
  std::array<Eigen::Vector2d, 3> sum{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<double, 3> n{0, 0, 0};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double h = hue_of(image.color(x, y));
      const int which = h < 0 ? -1 : (h < 30 || h > 330) ? 0 : (h > 90 && h < 150) ? 1 : (h > 210 && h < 270) ? 2 : -1;
      if (which < 0) continue;
      sum[static_cast<std::size_t>(which)] += Eigen::Vector2d(x + 0.5, y + 0.5);
      n[static_cast<std::size_t>(which)] += 1;
    }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GT(n[i], 100) << "colour " << i;
    sum[i] /= std::max(n[i], 1.0);
  }
  return sum;
}

/// The direction from the blue box to `p` in the top view, in degrees
/// counterclockwise from the image's +x (world +x; world +y is up).
double direction(const Eigen::Vector2d& from, const Eigen::Vector2d& p) {
  return std::atan2(-(p.y() - from.y()), p.x() - from.x()) * 180 / M_PI;
}

TEST(Images, LinksOffTheChainStandWhereTheirJointsPutThem) {
  {  // at zero: the plate (fixed to l1) along +x, the head's box along +y
    const auto [red, green, blue] = colour_centroids(0, 0);
    EXPECT_NEAR(direction(blue, red), 0, 1);
    EXPECT_NEAR(direction(blue, green), 90, 1);
    EXPECT_NEAR((red - blue).norm() / (green - blue).norm(), 1, 0.02);  // both 0.4 m away at the same height
  }
  {  // the chain's j1 at 2 rad carries the plate with it; the head's box stays
    const auto [red, green, blue] = colour_centroids(2.0, 0);
    EXPECT_NEAR(direction(blue, red), 2.0 * 180 / M_PI, 1);
    EXPECT_NEAR(direction(blue, green), 90, 1);
  }
  {  // --joint neck=1.2 turns the head's box from +y by 1.2 rad; the plate stays
    const auto [red, green, blue] = colour_centroids(0, 1.2);
    EXPECT_NEAR(direction(blue, red), 0, 1);
    EXPECT_NEAR(direction(blue, green), 90 + 1.2 * 180 / M_PI, 1);
    EXPECT_NEAR((red - blue).norm() / (green - blue).norm(), 1, 0.02);
  }
}

// ---------------------------------------------------------------------------
// The TIAGo of docs/real-robots.md: the torso column, a <box>, joins the robot

/// The largest 8-connected part of the robot's pixels over all of them: those
/// at least half opaque on a transparent background, so white parts count.
double largest_part_fraction(const Image& image) {
  const int w = image.width, h = image.height;
  std::vector<int> part(static_cast<std::size_t>(w) * h, -1);
  const auto robot = [&](int x, int y) { return image.color(x, y).a >= 128; };
  std::size_t all = 0, largest = 0;
  std::vector<std::pair<int, int>> todo;
  for (int y0 = 0; y0 < h; ++y0)
    for (int x0 = 0; x0 < w; ++x0) {
      if (part[static_cast<std::size_t>(y0) * w + x0] >= 0 || !robot(x0, y0)) continue;
      std::size_t size = 0;
      todo = {{x0, y0}};
      part[static_cast<std::size_t>(y0) * w + x0] = 1;
      while (!todo.empty()) {
        const auto [x, y] = todo.back();
        todo.pop_back();
        ++size;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= w || v >= h) continue;
            int& seen = part[static_cast<std::size_t>(v) * w + u];
            if (seen >= 0 || !robot(u, v)) continue;
            seen = 1;
            todo.emplace_back(u, v);
          }
      }
      all += size;
      largest = std::max(largest, size);
    }
  return all == 0 ? 0 : static_cast<double>(largest) / static_cast<double>(all);
}

/// docs/real-robots.md's render, with PAL's meshes from tests/data/tiago.
struct TiagoRender {
  Image image;
  std::size_t missing_meshes = 0;
};

const std::string kTiago = std::string(POECAL_TEST_DATA_DIR) + "/tiago";
const std::string kTiagoUrdf = kTiago + "/urdf/tiago_48_schunk.urdf";
constexpr std::string_view kTorsoColumn = R"(<box size="0.18 0.2 0.55"/>)";

std::string tiago_urdf_text() {
  std::ifstream in(kTiagoUrdf);
  return {std::istreambuf_iterator<char>(in), {}};
}

TiagoRender render_tiago(const std::string& urdf_text) {
  const UrdfModel loaded = parse_urdf(urdf_text, kTiagoUrdf, {"", "wrist_ft_tool_link", {kTiago}});
  Eigen::VectorXd q(8);
  q << 0.35, 1.2, 0.3, -1.5, 1.6, 0.5, 0.5, 0;  // the torso lift at its top
  Scene scene = pipeline::comparison_scene(loaded.model, {}, q, 1);
  scene.floor = false;  // the robot's own pixels are counted
  RenderOptions options;
  options.background = Background::transparent;
  TiagoRender r{shared_renderer().render(scene, options), 0};
  for (const std::string& w : loaded.warnings)
    if (w.find("tiago_description") != std::string::npos || w.find("pmb2_description") != std::string::npos)
      ++r.missing_meshes;
  return r;
}

// The torso column (a <box>) joins the base to the torso lift; without it the
// torso floated 20 cm above the base.
TEST(Images, TiagoIsOnePiece) {
  const TiagoRender r = render_tiago(tiago_urdf_text());
  EXPECT_EQ(r.missing_meshes, 0u);
  const double fraction = largest_part_fraction(r.image);
  RecordProperty("largest_part_fraction", std::to_string(fraction));
  EXPECT_GE(fraction, 0.97);
  if (const char* dir = std::getenv("POECAL_TEST_IMAGES_DIR"))  // to look at
    std::ofstream(std::string(dir) + "/tiago.png", std::ios::binary) << image::encode_png(r.image);
}

// The same measure sees a robot in pieces: the TIAGo without its torso column.
TEST(Images, TiagoWithoutItsColumnIsInPieces) {
  std::string text = tiago_urdf_text();
  const std::size_t column = text.find(kTorsoColumn);
  ASSERT_NE(column, std::string::npos);
  text.replace(column, kTorsoColumn.size(), R"(<sphere radius="0.001"/>)");
  const TiagoRender r = render_tiago(text);
  if (const char* dir = std::getenv("POECAL_TEST_IMAGES_DIR"))
    std::ofstream(std::string(dir) + "/tiago_nocol.png", std::ios::binary) << image::encode_png(r.image);
  EXPECT_LT(largest_part_fraction(r.image), 0.9);
}

}  // namespace
}  // namespace poecal::render
