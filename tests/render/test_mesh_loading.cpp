// Mesh files through assimp: every format the renderer promises, their
// units, up axes and colours, and the errors for bad files.
#include "poecal/core/error.hpp"
#include "poecal/render/mesh.hpp"
#include "render_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

namespace poecal::render {
namespace {

using test::kDataDir;
using ::testing::HasSubstr;

// Positions are written with %g and read as float.
constexpr float kPositionTolerance = 1e-5f;
// 8-bit colours (PLY) and the glTF sRGB round trip through a 2.2 power.
constexpr float kColorTolerance = 0.01f;
const Eigen::Vector3f kCubeColor(0.20f, 0.55f, 0.35f);  // tests/render/data/generate.py

struct Extent {
  Eigen::Vector3f lo, hi;
};

Extent extent(const TriangleMesh& m) {
  Extent e{m.positions.front(), m.positions.front()};
  for (const auto& p : m.positions) {
    e.lo = e.lo.cwiseMin(p);
    e.hi = e.hi.cwiseMax(p);
  }
  return e;
}

class EveryFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFormat, UnitCubeHasTwelveTrianglesUnitNormalsAndItsExtent) {
  const TriangleMesh m = load_mesh(kDataDir / GetParam());
  EXPECT_EQ(m.triangle_count(), 12u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.colors.size(), m.positions.size());
  const Extent e = extent(m);
  EXPECT_TRUE(e.lo.isApprox(Eigen::Vector3f::Constant(-0.5f), kPositionTolerance)) << e.lo.transpose();
  EXPECT_TRUE(e.hi.isApprox(Eigen::Vector3f::Constant(0.5f), kPositionTolerance)) << e.hi.transpose();
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto& a = m.positions[m.indices[t]];
    const Eigen::Vector3f face =
        (m.positions[m.indices[t + 1]] - a).cross(m.positions[m.indices[t + 2]] - a).normalized();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& n = m.normals[m.indices[t + static_cast<std::size_t>(k)]];
      EXPECT_NEAR(n.norm(), 1.0f, 1e-4f);
      // a cube's faces meet at 90 degrees, above the smoothing angle: flat normals
      EXPECT_GT(n.dot(face), 0.999f) << GetParam() << " triangle " << t / 3;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(MeshLoading, EveryFormat, ::testing::ValuesIn(test::kCubeMeshes),
                         [](const auto& info) { return test::mesh_test_name(info.param); });

class ColoredFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(ColoredFormat, KeepsTheFilesColourInSrgb) {
  const TriangleMesh m = load_mesh(kDataDir / GetParam());
  EXPECT_TRUE(m.has_colors);
  for (const auto& c : m.colors) {
    EXPECT_TRUE(c.head<3>().isApprox(kCubeColor, kColorTolerance)) << GetParam() << ": " << c.transpose();
    EXPECT_FLOAT_EQ(c.w(), 1.0f);
  }
}

// OBJ: material Kd; COLLADA: effect diffuse; glTF: linear baseColorFactor; PLY: vertex colours.
INSTANTIATE_TEST_SUITE_P(MeshLoading, ColoredFormat, ::testing::Values("cube.obj", "cube.dae", "cube.gltf", "cube.ply"),
                         [](const auto& info) { return info.param.substr(info.param.find('.') + 1); });

TEST(MeshLoading, StlWithoutColoursSaysSo) {
  EXPECT_FALSE(load_mesh(kDataDir / "cube_binary.stl").has_colors);
  EXPECT_FALSE(load_mesh(kDataDir / "cube_ascii.stl").has_colors);
}

TEST(MeshLoading, ColladaUnitIsApplied) {
  // 100 x 50 x 200 units of 1 cm, z up
  const Extent e = extent(load_mesh(kDataDir / "box_cm_z_up.dae"));
  EXPECT_TRUE((e.hi - e.lo).isApprox(Eigen::Vector3f(1, 0.5f, 2), kPositionTolerance)) << (e.hi - e.lo).transpose();
}

TEST(MeshLoading, ColladaUpAxisIsIgnoredAsInRos) {
  // 1 x 2 x 0.5 m marked Y_UP: drawn as written, as RViz draws it
  const Extent e = extent(load_mesh(kDataDir / "box_y_up.dae"));
  EXPECT_TRUE((e.hi - e.lo).isApprox(Eigen::Vector3f(1, 2, 0.5f), kPositionTolerance)) << (e.hi - e.lo).transpose();
}

// PAL's collision meshes say Y_UP but are written in the link frames of their
// STL visuals: each encloses its visual to within 2 cm on every side.
TEST(MeshLoading, TiagosColladaCollisionsEncloseTheirVisuals) {
  const std::filesystem::path arm = std::filesystem::path(POECAL_TEST_DATA_DIR) / "tiago/tiago_description/meshes/arm";
  for (const auto& [visual, collision] : {std::pair{"arm_2.stl", "arm_2_collision.dae"},
                                          {"arm_3.stl", "arm_3_collision.dae"},
                                          {"arm_6-wrist-2010.stl", "arm_6_collision-wrist-2010.dae"}}) {
    const Extent v = extent(load_mesh(arm / visual)), c = extent(load_mesh(arm / collision));
    EXPECT_TRUE(((v.lo - c.lo).array().abs() < 0.02f).all() && ((v.hi - c.hi).array().abs() < 0.02f).all())
        << visual << ": " << v.lo.transpose() << " / " << v.hi.transpose() << " against " << c.lo.transpose() << " / "
        << c.hi.transpose();
  }
}

TEST(MeshLoading, MissingFileIsAnErrorNamingIt) {
  const auto path = kDataDir / "no_such_mesh.stl";
  try {
    load_mesh(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": no such mesh file"));
  }
}

TEST(MeshLoading, UnreadableFileIsAnErrorNamingIt) {
  const auto path = kDataDir / "not_a_mesh.stl";
  try {
    load_mesh(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": cannot read the mesh"));
  }
}

TEST(MeshLoading, FolderIsNotAMesh) {
  try {
    load_mesh(kDataDir);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is a directory, expected a mesh file"));
  }
}

}  // namespace
}  // namespace poecal::render
