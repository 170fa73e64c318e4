// URDF export: every model read back by the URDF reader gives the same poses,
// limits and visuals.
#include "poecal/calib/urdf_export.hpp"

#include "poecal/calib/simulation.hpp"
#include "poecal/calib/urdf_model.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace poecal {
namespace {

/// The brief's bar for a round trip of the kinematics.
constexpr double kRoundTrip = 1e-9;

/// The export names meshes by absolute path, outside the URDF's folder: read
/// with allow_any_path (test_urdf_paths.cpp tests the refusal).
Model read_back(const Model& m) {
  return parse_urdf(model_to_urdf(m), "exported.urdf", {"link_0", "tool", {}, true}).model;
}

void expect_same_robot(const Model& a, const Model& b) {
  ASSERT_EQ(a.dof(), b.dof());
  for (int i = 0; i < a.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(a.joints[k].type, b.joints[k].type) << i;
    EXPECT_DOUBLE_EQ(a.joints[k].limits.lower, b.joints[k].limits.lower) << i;
    EXPECT_DOUBLE_EQ(a.joints[k].limits.upper, b.joints[k].limits.upper) << i;
  }
  Random rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = test::random_joint_vector(a, rng);
    EXPECT_LT(test::pose_distance(forward_kinematics(a, q), forward_kinematics(b, q)), kRoundTrip);
  }
}

TEST(UrdfExport, BuiltinRobotsReadBackWithTheirPoses) {
  for (const std::string& name : builtin_robot_names()) {
    SCOPED_TRACE(name);
    expect_same_robot(test::builtin(name), read_back(test::builtin(name)));
  }
}

TEST(UrdfExport, PerturbedRobotsReadBackWithTheirPoses) {
  // axes off the DH directions, so that no joint frame is aligned with {S}
  for (const std::string& name : builtin_robot_names())
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      const Model actual = perturbed_robot(test::builtin(name), seed, {0.05, 0.3});
      expect_same_robot(actual, read_back(actual));
    }
}

TEST(UrdfExport, VisualsStayOnTheirLinks) {
  Model m = test::builtin("ur5");
  const std::string mesh = (std::filesystem::temp_directory_path() / "poecal_export_mesh.stl").string();
  std::ofstream(mesh) << "solid x\nendsolid x\n";
  Random rng(4);
  m.visuals = {{0, mesh, test::random_pose(rng), Vec3(1, 2, 3), Vec4(0.1, 0.2, 0.3, 1.0)},
               {4, mesh, test::random_pose(rng), Vec3::Ones(), std::nullopt}};
  const Model b = read_back(m);
  ASSERT_EQ(b.visuals.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(b.visuals[k].link, m.visuals[k].link);
    EXPECT_EQ(b.visuals[k].mesh, mesh);
    EXPECT_LT(test::pose_distance(b.visuals[k].origin, m.visuals[k].origin), kRoundTrip);
    EXPECT_EQ(b.visuals[k].scale, m.visuals[k].scale);
  }
  ASSERT_TRUE(b.visuals[0].color);
  // urdfdom keeps colours as float
  EXPECT_LT((*b.visuals[0].color - *m.visuals[0].color).norm(), 1e-7);
  EXPECT_FALSE(b.visuals[1].color);
  std::filesystem::remove(mesh);
}

TEST(UrdfExport, TiagoReadsBackWithItsPoses) {
  const std::filesystem::path urdf = std::filesystem::path(POECAL_SHARED_DIR) / "data/real/tiago/urdf/tiago_48_schunk.urdf";
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  const Model tiago = load_urdf(urdf.string(), {"", "wrist_ft_tool_link", {}}).model;
  const Model b = read_back(tiago);
  expect_same_robot(tiago, b);
  EXPECT_EQ(b.visuals.size(), tiago.visuals.size());
}

}  // namespace
}  // namespace poecal
