// URDF export: every model read back by the URDF reader gives the same poses,
// limits and visuals.
#include "poecal/io/urdf_export.hpp"

#include "poecal/core/kinematics.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/registration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_model.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace poecal {
namespace {

/// The brief's bar for a round trip of the kinematics.
constexpr double kUrdfRoundTrip = 1e-9;

/// `packages`: where the package:// meshes of a model from a URDF are. The
/// export names other meshes by absolute path, outside the URDF's folder:
/// read with allow_any_path (test_urdf_paths.cpp tests the refusal).
Model read_back(const Model& m, const std::vector<std::string>& packages = {}) {
  UrdfOptions chain = exported_urdf_chain(m);
  chain.package_path = packages;
  chain.allow_any_path = true;
  return parse_urdf(model_to_urdf(m), "exported.urdf", chain).model;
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
    EXPECT_LT(test::pose_distance(forward_kinematics(a, q), forward_kinematics(b, q)), kUrdfRoundTrip);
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
    EXPECT_LT(test::pose_distance(b.visuals[k].origin, m.visuals[k].origin), kUrdfRoundTrip);
    EXPECT_EQ(b.visuals[k].scale, m.visuals[k].scale);
  }
  ASSERT_TRUE(b.visuals[0].color);
  // urdfdom keeps colours as float
  EXPECT_LT((*b.visuals[0].color - *m.visuals[0].color).norm(), 1e-7);
  EXPECT_FALSE(b.visuals[1].color);
  std::filesystem::remove(mesh);
}

TEST(UrdfExport, TiagoReadsBackWithItsPoses) {
  const std::filesystem::path tiago_dir = std::filesystem::path(POECAL_TEST_DATA_DIR) / "tiago";
  const Model tiago =
      load_urdf((tiago_dir / "urdf/tiago_48_schunk.urdf").string(), {"", "wrist_ft_tool_link", {tiago_dir.string()}})
          .model;
  // The export names the meshes as the URDF did, package://tiago_description/...,
  // found again in that folder. The four primitives (the torso column's box, the
  // wrist's cylinders) come back as primitives; the export lists them by link,
  // the reader by link name. The gripper's three meshes are not in the folder.
  ASSERT_EQ(tiago.visuals.size(), 32u);
  const Model b = read_back(tiago, {tiago_dir.string()});
  expect_same_robot(tiago, b);
  ASSERT_EQ(b.visuals.size(), 32u);
  for (const LinkVisual& v : tiago.visuals) {
    const auto same = [&](const LinkVisual& w) {
      return w.shape == v.shape && w.size == v.size && w.uri == v.uri && w.mesh == v.mesh && w.link == v.link &&
             test::pose_distance(w.origin, v.origin) < kUrdfRoundTrip;
    };
    EXPECT_EQ(std::count_if(b.visuals.begin(), b.visuals.end(), same), 1) << v.mesh << " " << v.size.transpose();
  }
}

/// A two-joint arm with fixed joints folded in, named links and a package mesh.
constexpr std::string_view kNamedArm = R"(<?xml version="1.0"?>
<robot name="named_arm">
  <link name="world"/>
  <link name="base_plate">
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><mesh filename="package://named_pkg/meshes/plate.stl"/></geometry></visual>
  </link>
  <link name="shoulder"/>
  <link name="elbow">
    <visual><origin xyz="0.1 0 0" rpy="0 0.3 0"/><geometry><mesh filename="package://named_pkg/meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry></visual>
  </link>
  <link name="flange"/>
  <link name="tcp"/>
  <joint name="plate_fix" type="fixed"><parent link="world"/><child link="base_plate"/><origin xyz="0.2 0.1 0.3" rpy="0 0 0.4"/></joint>
  <joint name="shoulder_pan" type="revolute"><parent link="base_plate"/><child link="shoulder"/>
    <origin xyz="0 0 0.4" rpy="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow_lift" type="prismatic"><parent link="shoulder"/><child link="elbow"/>
    <origin xyz="0.3 0 0" rpy="0 1.2 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="wrist_roll" type="continuous"><parent link="elbow"/><child link="flange"/>
    <origin xyz="0.25 0.02 0" rpy="0 0 0.7"/><axis xyz="1 0 0"/></joint>
  <joint name="tcp_fix" type="fixed"><parent link="flange"/><child link="tcp"/><origin xyz="0 0 0.12" rpy="0.5 0 0"/></joint>
</robot>
)";

/// The named arm's package folder with its two meshes, in a temporary folder.
std::string named_arm_package() {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "poecal_named_arm";
  std::filesystem::create_directories(root / "named_pkg/meshes");
  for (const char* mesh : {"plate.stl", "arm.stl"})
    std::ofstream(root / "named_pkg/meshes" / mesh) << "solid x\nendsolid x\n";
  return root.string();
}

TEST(UrdfExport, CalibratedModelKeepsTheUrdfsNamesFramesAndMeshes) {
  const Model nominal = parse_urdf(std::string(kNamedArm), "named_arm.urdf", {"", "", {named_arm_package()}}).model;
  ASSERT_TRUE(nominal.urdf);
  ASSERT_EQ(nominal.visuals.size(), 2u);
  // A calibrated model: every minimal parameter moved, and the frames registered.
  const MinimalModel minimal(nominal);
  Random rng(6);
  Eigen::VectorXd eta(minimal.parameter_count());
  for (Eigen::Index k = 0; k < eta.size(); ++k) eta[k] = rng.uniform(-0.02, 0.02);
  const Registration frames{test::random_pose(rng), test::random_pose(rng), 1, true};
  const Model calibrated = registered_model(minimal.actual_model(eta, "named_arm-calibrated"), frames);
  // Through calibrated.json, as `poecal export --model calibrated.json` reads it.
  const Model from_file = parse_model_json(model_to_json(calibrated), "calibrated.json");
  const std::string text = model_to_urdf(from_file);
  for (const char* name :
       {"\"world\"", "\"shoulder\"", "\"elbow\"", "\"flange\"", "\"tcp\"", "\"shoulder_pan\"", "\"elbow_lift\"",
        "\"wrist_roll\"", "package://named_pkg/meshes/plate.stl", "package://named_pkg/meshes/arm.stl"})
    EXPECT_THAT(text, ::testing::HasSubstr(name));
  EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("link_0")));
  const Model back = parse_urdf(text, "exported.urdf", {"world", "tcp", {named_arm_package()}}).model;
  expect_same_robot(calibrated, back);
  ASSERT_EQ(back.visuals.size(), 2u);
  for (const LinkVisual& v : calibrated.visuals) {
    // urdfdom lists links by name, so the visuals come back in another order
    const auto b =
        std::find_if(back.visuals.begin(), back.visuals.end(), [&](const LinkVisual& x) { return x.uri == v.uri; });
    ASSERT_NE(b, back.visuals.end()) << v.uri;
    EXPECT_EQ(b->link, v.link);
    EXPECT_EQ(b->scale, v.scale);
    EXPECT_LT(test::pose_distance(b->origin, v.origin), kUrdfRoundTrip);
  }
  // The link frames stay the URDF's, moved only onto the calibrated axes:
  // within the calibration's few centimetres of the nominal ones.
  ASSERT_TRUE(back.urdf);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.urdf->joints[i].joint, nominal.urdf->joints[i].joint);
    EXPECT_EQ(back.urdf->joints[i].link, nominal.urdf->joints[i].link);
    EXPECT_LT((back.urdf->joints[i].frame.p - calibrated.urdf->joints[i].frame.p).norm(), 0.1) << i;
  }
}

TEST(UrdfExport, TipOnTheLastJointsLinkGetsAToolLinkOfItsOwn) {
  const Model nominal =
      parse_urdf(std::string(kNamedArm), "named_arm.urdf", {"base_plate", "flange", {named_arm_package()}}).model;
  Model moved = nominal;
  Random rng(2);
  moved.home = moved.home * test::random_pose(rng);
  EXPECT_EQ(exported_urdf_chain(moved).tip_link, "flange_tool");
  expect_same_robot(moved, read_back(moved));
}

}  // namespace
}  // namespace poecal
