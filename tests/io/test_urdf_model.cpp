// URDF models: the chain's kinematics against a link-by-link evaluation of the
// URDF transforms, the real UR5 and TIAGo descriptions of tests/data, mesh
// resolution, and every defect by its message.
#include "poecal/io/urdf_model.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/io/model_file.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace poecal {
namespace {

namespace fs = std::filesystem;
using test::pose_distance;
using ::testing::HasSubstr;

/// Products of a dozen exact transforms: a few ulps per factor.
constexpr double kChainTolerance = 1e-12;

SE3 rpy_pose(double x, double y, double z, double roll, double pitch, double yaw) {
  const Mat3 R = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                  Eigen::AngleAxisd(roll, Vec3::UnitX()))
                     .toRotationMatrix();
  return {R, Vec3(x, y, z)};
}

/// A chain with a fixed joint in front, a revolute joint on a tilted axis, a
/// fixed joint between, a prismatic joint, a continuous joint and a fixed tool;
/// a branch with a head (revolute) and a wheel that does not belong to it.
constexpr const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"/>
  <link name="l1b"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="tool"/>
  <link name="head"/>
  <link name="head_tip"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4" rpy="0 0.3 0"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-1.5" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="j1_fixed" type="fixed"><parent link="l1"/><child link="l1b"/>
    <origin xyz="0.05 0 0.02" rpy="1.5707963267948966 0 0"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1b"/><child link="l2"/>
    <origin xyz="0.2 0.1 0" rpy="0 0 -0.7"/><axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.25" rpy="-0.4 0.5 0.6"/><axis xyz="0 0 -1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l3"/><child link="tool"/>
    <origin xyz="0.01 0.02 0.1" rpy="0 0 3.14159"/></joint>
  <joint name="neck" type="revolute"><parent link="base"/><child link="head"/>
    <origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="head_fixed" type="fixed"><parent link="head"/><child link="head_tip"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
</robot>
)";

/// world -> tool of kArm evaluated the way the URDF reads: origin, then the
/// joint's motion, link by link.
SE3 arm_by_hand(const Eigen::Vector3d& q) {
  const auto rot = [](const Vec3& axis, double t) {
    return SE3{Eigen::AngleAxisd(t, axis.normalized()).toRotationMatrix(), Vec3::Zero()};
  };
  const SE3 slide{Mat3::Identity(), Vec3(q[1], 0, 0)};
  return rpy_pose(0.1, -0.2, 0.3, 0.1, 0.2, 0.3) * rpy_pose(0, 0, 0.4, 0, 0.3, 0) * rot(Vec3(0, 0.6, 0.8), q[0]) *
         rpy_pose(0.05, 0, 0.02, M_PI / 2, 0, 0) * rpy_pose(0.2, 0.1, 0, 0, 0, -0.7) * slide *
         rpy_pose(0, 0, 0.25, -0.4, 0.5, 0.6) * rot(Vec3(0, 0, -1), q[2]) * rpy_pose(0.01, 0.02, 0.1, 0, 0, 3.14159);
}

UrdfModel parse_xml(const std::string& xml, const UrdfOptions& options = {}) {
  return parse_urdf(xml, "arm.urdf", options);
}

std::string input_error(const std::function<void()>& f) { return test::input_error_message(f); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(UrdfModel, ChainEqualsTheUrdfTransformsLinkByLink) {
  const Model m = parse_xml(kArm, {"", "tool", {}}).model;
  ASSERT_EQ(m.dof(), 3);
  EXPECT_EQ(m.name, "arm");
  EXPECT_EQ(m.joints[0].type, JointType::revolute);
  EXPECT_EQ(m.joints[1].type, JointType::prismatic);
  EXPECT_EQ(m.joints[2].type, JointType::revolute);
  Random rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q(rng.uniform(-3, 3), rng.uniform(-1, 1), rng.uniform(-3, 3));
    EXPECT_LT(pose_distance(forward_kinematics(m, q), arm_by_hand(q)), kChainTolerance) << q.transpose();
  }
}

TEST(UrdfModel, KeepsJointLimits) {
  const Model m = parse_xml(kArm, {"", "tool", {}}).model;
  EXPECT_EQ(m.joints[0].limits.lower, -1.5);
  EXPECT_EQ(m.joints[0].limits.upper, 2.5);
  EXPECT_EQ(m.joints[1].limits.lower, 0.0);
  EXPECT_EQ(m.joints[1].limits.upper, 0.3);
  // continuous: no limits in the URDF, half a turn each way like other models without
  EXPECT_EQ(m.joints[2].limits.lower, default_limits(JointType::revolute).lower);
  EXPECT_EQ(m.joints[2].limits.upper, default_limits(JointType::revolute).upper);
}

TEST(UrdfModel, BaseLinkBelowTheTopThroughFixedJoints) {
  // {S} = base: the chain is mount^-1 * (world -> tool).
  const Model m = parse_xml(kArm, {"base", "tool", {}}).model;
  const SE3 mount = rpy_pose(0.1, -0.2, 0.3, 0.1, 0.2, 0.3);
  const Eigen::Vector3d q(0.7, 0.12, -2.0);
  EXPECT_LT(pose_distance(forward_kinematics(m, q), mount.inverse() * arm_by_hand(q)), kChainTolerance);
  // and a base below a fixed joint of the same branch: l1b under l1 is the same frame chain minus j1
  const Model from_l1b = parse_xml(kArm, {"l1b", "tool", {}}).model;
  EXPECT_EQ(from_l1b.dof(), 2);
}

TEST(UrdfModel, DefaultTipIsTheEndOfTheLongestChain) {
  const Model m = parse_xml(kArm).model;  // tool: 3 movable joints; head_tip: 1
  EXPECT_EQ(m.dof(), 3);
  EXPECT_LT(pose_distance(m.home, arm_by_hand(Eigen::Vector3d::Zero())), kChainTolerance);
}

TEST(UrdfModel, Defects) {
  EXPECT_THAT(input_error([] { parse_xml("<robot name='x'><link name='a'/>"); }),
              HasSubstr("arm.urdf: cannot read the URDF"));
  EXPECT_THAT(input_error([] { parse_xml(replaced(kArm, "<parent link=\"l1\"/>", "<parent link=\"nowhere\"/>")); }),
              HasSubstr("arm.urdf: cannot read the URDF"));
  EXPECT_THAT(input_error([] {
                parse_xml(kArm, {"", "nolink", {}});
              }),
              HasSubstr("arm.urdf: --tip-link 'nolink': no such link; the links are base, head, head_tip, l1"));
  EXPECT_THAT(input_error([] { parse_xml(kArm, {"bad", "tool", {}}); }), HasSubstr("--base-link 'bad': no such link"));
  EXPECT_THAT(input_error([] {
                parse_xml(kArm, {"head", "tool", {}});
              }),
              HasSubstr("arm.urdf: links 'head' and 'tool' are on different branches: the way between them goes up "
                        "through the revolute joint 'neck'"));
  EXPECT_THAT(input_error([] {
                parse_xml(kArm, {"l3", "tool", {}});
              }),
              HasSubstr("no revolute, continuous or prismatic joint between links 'l3' and 'tool'"));
  EXPECT_THAT(
      input_error([] { parse_xml(replaced(kArm, "type=\"prismatic\"", "type=\"floating\"")); }),
      HasSubstr("arm.urdf: joint 'j2' is floating: the chain may hold revolute, continuous, prismatic and fixed "
                "joints only"));
  EXPECT_THAT(input_error([] { parse_xml(replaced(kArm, "type=\"prismatic\"", "type=\"planar\"")); }),
              HasSubstr("joint 'j2' is planar"));
  EXPECT_THAT(input_error([] {
                parse_xml(replaced(kArm, "<axis xyz=\"0 0 -1\"/>", "<axis xyz=\"0 0 -1\"/><mimic joint=\"j1\"/>"));
              }),
              HasSubstr("arm.urdf: joint 'j3' mimics joint 'j1': mimic joints in the chain are not supported"));
  EXPECT_THAT(input_error([] { load_urdf("/nonexistent/robot.urdf", {}); }),
              HasSubstr("/nonexistent/robot.urdf: cannot open the URDF file"));
  EXPECT_THAT(input_error([] { split_package_path("/nonexistent/dir"); }),
              HasSubstr("--package-path: '/nonexistent/dir' is not a folder"));
}

// urdfdom passes a bad number's text to its log as a format string.
TEST(UrdfModel, PercentSignsAreTextNotConversions) {
  EXPECT_THAT(input_error([] { parse_xml(replaced(kArm, "xyz=\"0 0 0.4\"", "xyz=\"0 0 %n%s%s\"")); }),
              HasSubstr("arm.urdf: cannot read the URDF: Unable to parse component [%n%s%s] to a double"));
  const std::string odd = replaced(replaced(kArm, "\"head_tip\"", "\"tip_%n%s\""), "\"head_tip\"", "\"tip_%n%s\"");
  const std::string colour = "<visual><geometry><box size=\"1 1 1\"/></geometry>"
                             "<material name=\"m\"><color rgba=\"1 %n%s 0 1\"/></material></visual></link>";
  const UrdfModel m = parse_xml(replaced(odd, "<link name=\"l2\"/>", "<link name=\"l2\">" + colour), {"", "tool", {}});
  EXPECT_EQ(m.model.dof(), 3);
  ASSERT_EQ(m.warnings.size(), 1U);
  EXPECT_THAT(m.warnings[0], HasSubstr("[%n%s]"));
}

TEST(UrdfModel, MimicJointOffTheChainIsFine) {
  const std::string xml = replaced(kArm, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><mimic joint=\"j1\"/>");
  EXPECT_EQ(parse_xml(xml, {"", "tool", {}}).model.dof(), 3);
}

TEST(UrdfModel, SplitsThePackagePath) {
  const std::string tmp = fs::temp_directory_path().string();
  EXPECT_EQ(split_package_path(tmp + "::" + tmp + ":"), (std::vector<std::string>{tmp, tmp}));
  EXPECT_TRUE(split_package_path("").empty());
}

// ---------------------------------------------------------------------------
// Meshes: a package tree in a temporary folder

class UrdfMeshes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("poecal_urdf_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    touch(dir_ / "pkgs/alpha/meshes/a.stl");
    touch(dir_ / "pkgs/beta_src/package.xml", "<package><name> beta </name></package>");
    touch(dir_ / "pkgs/beta_src/b.dae");
    touch(dir_ / "robot/urdf/rel/c.obj");
    touch(dir_ / "pkgs/abs.ply");
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void touch(const fs::path& file, const std::string& text = "solid x\nendsolid x\n") {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }

  UrdfModel load(const std::string& visuals_of_l2, std::vector<std::string> package_path) {
    const std::string urdf = (dir_ / "robot/urdf/arm.urdf").string();
    std::ofstream(urdf) << replaced(kArm, "<link name=\"l2\"/>", "<link name=\"l2\">" + visuals_of_l2 + "</link>");
    return load_urdf(urdf, {"", "tool", std::move(package_path)});
  }

  static std::string visual(const std::string& file, const std::string& extra = "") {
    return "<visual><origin xyz=\"0.1 0.2 0.3\" rpy=\"0.3 0.2 0.1\"/><geometry><mesh filename=\"" + file + "\"" +
           extra + "/></geometry></visual>";
  }

  fs::path dir_;
};

TEST_F(UrdfMeshes, ResolvesPackageFileAndRelativePaths) {
  const UrdfModel m = load(visual("package://alpha/meshes/a.stl", " scale=\"0.001 0.002 0.003\"") +
                               visual("package://beta/b.dae") + visual("rel/c.obj") +
                               visual("file://" + (dir_ / "pkgs/abs.ply").string()),
                           {(dir_ / "pkgs").string(), (dir_ / "pkgs/beta_src").string()});
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  ASSERT_EQ(m.model.visuals.size(), 4u);
  EXPECT_EQ(m.model.visuals[0].mesh, (dir_ / "pkgs/alpha/meshes/a.stl").string());
  EXPECT_EQ(m.model.visuals[1].mesh, (dir_ / "pkgs/beta_src/b.dae").string());
  EXPECT_EQ(m.model.visuals[2].mesh, (dir_ / "robot/urdf/rel/c.obj").string());
  EXPECT_EQ(m.model.visuals[3].mesh, (dir_ / "pkgs/abs.ply").string());
  EXPECT_EQ(m.model.visuals[0].scale, Vec3(0.001, 0.002, 0.003));
  // l2 moves with j1 and j2: its mesh sits at (world -> l2 at q = 0) * visual origin
  EXPECT_EQ(m.model.visuals[0].link, 2);
  const SE3 l2 = arm_by_hand(Eigen::Vector3d::Zero()) *
                 (rpy_pose(0, 0, 0.25, -0.4, 0.5, 0.6) * rpy_pose(0.01, 0.02, 0.1, 0, 0, 3.14159)).inverse();
  EXPECT_LT(pose_distance(m.model.visuals[0].origin, l2 * rpy_pose(0.1, 0.2, 0.3, 0.3, 0.2, 0.1)), kChainTolerance);
}

TEST_F(UrdfMeshes, PackagesAboveTheUrdfNeedNoPackagePath) {
  touch(dir_ / "robot/gamma/m.stl");
  touch(dir_ / "robot/gamma/package.xml", "<package><name>gamma</name></package>");  // test_urdf_paths: or refused
  const UrdfModel m = load(visual("package://gamma/m.stl"), {});
  EXPECT_TRUE(m.warnings.empty());
  ASSERT_EQ(m.model.visuals.size(), 1u);
  EXPECT_EQ(m.model.visuals[0].mesh, (dir_ / "robot/gamma/m.stl").string());
}

TEST_F(UrdfMeshes, MissingMeshesAreWarningsAndTheLinkIsDrawnWithout) {
  const UrdfModel m = load(visual("package://nopkg/x.stl") + visual("package://alpha/meshes/none.stl") +
                               visual("rel/c.obj") + visual("http://example.com/m.stl"),
                           {(dir_ / "pkgs").string()});
  ASSERT_EQ(m.warnings.size(), 3u);
  EXPECT_THAT(m.warnings[0],
              HasSubstr("arm.urdf: link 'l2': mesh 'package://nopkg/x.stl' not found: no package 'nopkg' "
                        "in the package path (--package-path) or above the URDF; the link is drawn without it"));
  EXPECT_THAT(m.warnings[1], HasSubstr("mesh 'package://alpha/meshes/none.stl' not found: no file " +
                                       (dir_ / "pkgs/alpha/meshes/none.stl").string()));
  EXPECT_THAT(m.warnings[2], HasSubstr("mesh 'http://example.com/m.stl' has an unsupported scheme"));
  ASSERT_EQ(m.model.visuals.size(), 1u);
  EXPECT_EQ(m.model.dof(), 3);
}

// ---------------------------------------------------------------------------
// Real descriptions in tests/data, each with one of its visual meshes: that one
// resolves and sits on its link, the others are warnings naming what is missing.

fs::path real_data() { return fs::path(POECAL_TEST_DATA_DIR); }

std::size_t count_containing(const std::vector<std::string>& lines, const std::string& text) {
  return static_cast<std::size_t>(std::count_if(lines.begin(), lines.end(),
                                                [&](const std::string& l) { return l.find(text) != l.npos; }));
}

TEST(UrdfRealData, Ur5BaseToTool0IsTheBuiltinUr5) {
  const fs::path package = real_data() / "ur/ur_description";
  const UrdfModel m = load_urdf((package / "urdf/ur5_robot.urdf").string(), {"base", "tool0", {}});
  ASSERT_EQ(m.model.dof(), 6);
  // Seven visuals, of which only Wrist3.dae is copied. The package is found
  // above the URDF by its package.xml, so the six others are missing files.
  ASSERT_EQ(m.model.visuals.size(), 1u);
  EXPECT_TRUE(fs::equivalent(m.model.visuals[0].mesh, package / "meshes/ur5/visual/Wrist3.dae"));
  EXPECT_EQ(m.model.visuals[0].link, 6);
  // wrist_3_link's visual has no origin: it is the link frame, tool0 less its fixed joint
  const SE3 tool0_in_wrist_3 = rpy_pose(0, 0.0823, 0, -1.570796325, 0, 0);
  EXPECT_LT(pose_distance(m.model.visuals[0].origin, m.model.home * tool0_in_wrist_3.inverse()), kChainTolerance);
  EXPECT_EQ(m.warnings.size(), 6u);
  EXPECT_EQ(count_containing(m.warnings, "not found: no file " + (package / "meshes/ur5/visual/").string()), 6u);
  EXPECT_DOUBLE_EQ(m.model.joints[0].limits.upper, 6.2831853);
  const Model builtin = test::builtin("ur5");
  Random rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = test::random_joint_vector(builtin, rng);
    const SE3 a = forward_kinematics(m.model, q), b = forward_kinematics(builtin, q);
    // The URDF rounds pi/2 to 1.570796325 (3.2e-9 off): tests/data/ur/SOURCE.md, 3.4e-9 m and 3.7e-8 rad.
    EXPECT_LT((a.p - b.p).norm(), 1e-8);
    EXPECT_LT(rotation_angle_between(a.R, b.R), 1e-7);
  }
}

TEST(UrdfRealData, TiagoArmChainAndItsMeshes) {
  const fs::path tiago = real_data() / "tiago";
  UrdfModel m = load_urdf((tiago / "urdf/tiago_48_schunk.urdf").string(), {"", "wrist_ft_tool_link", {tiago.string()}});
  ASSERT_EQ(m.model.dof(), 8);
  EXPECT_EQ(m.model.joints[0].type, JointType::prismatic);
  EXPECT_EQ(m.model.joints[0].limits.lower, 0.0);
  EXPECT_DOUBLE_EQ(m.model.joints[0].limits.upper, 0.35);
  EXPECT_DOUBLE_EQ(m.model.joints[1].limits.upper, 2.74889357189);
  // 31 visual meshes: 18 of pmb2_description (the base), 10 of tiago_description,
  // 3 of the gripper's (a proprietary package, not copied); and 4 primitives:
  // the torso column's box, 3 small cylinders at the wrist.
  ASSERT_EQ(m.model.visuals.size(), 32u);
  EXPECT_EQ(std::count_if(m.model.visuals.begin(), m.model.visuals.end(),
                          [](const LinkVisual& v) { return v.shape == VisualShape::box; }),
            1);
  EXPECT_EQ(std::count_if(m.model.visuals.begin(), m.model.visuals.end(),
                          [](const LinkVisual& v) { return v.shape == VisualShape::cylinder; }),
            3);
  std::stable_partition(m.model.visuals.begin(), m.model.visuals.end(), [&](const LinkVisual& v) {
    return v.shape == VisualShape::mesh &&
           fs::equivalent(v.mesh, tiago / "tiago_description/meshes/arm/arm_6-wrist-2010.stl");
  });
  ASSERT_EQ(m.model.visuals[0].shape, VisualShape::mesh);
  EXPECT_THAT(m.model.visuals[0].mesh, HasSubstr("arm_6-wrist-2010.stl"));
  EXPECT_EQ(m.model.visuals[0].link, 7);  // arm_6_link moves with arm_6_joint, the chain's 7th
  // arm_6_link's visual has a zero origin: {T} less arm_7_joint at zero and the three fixed joints
  const double h = 1.57079632679;
  const SE3 tip_in_arm_6 = rpy_pose(0, 0, 0, h, 0, h) * rpy_pose(0, 0, 0.046, h, -h, 3.14159265359) *
                           rpy_pose(0.00785, 0, 0, h, 0, h) * rpy_pose(0, 0, 0.012725, -h, -h, 0);
  EXPECT_LT(pose_distance(m.model.visuals[0].origin, m.model.home * tip_in_arm_6.inverse()), kChainTolerance);
  EXPECT_EQ(m.warnings.size(), 3u);
  EXPECT_EQ(count_containing(m.warnings, "no package 'pal_wsg_gripper_description'"), 3u);
  // torso prismatic along z of {S} at 0.0985 + 0.193 + 0.597 m
  EXPECT_LT((Vec3(m.model.joints[0].twist.tail<3>()) - Vec3::UnitZ()).norm(), kChainTolerance);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd lifted = zero;
  lifted[0] = 0.2;
  EXPECT_LT((forward_kinematics(m.model, lifted).p - forward_kinematics(m.model, zero).p - Vec3(0, 0, 0.2)).norm(),
            kChainTolerance);
}

}  // namespace
}  // namespace poecal
