// URDF visuals beyond meshes: box, cylinder and sphere with their materials,
// <collision> instead of <visual>, every link of the tree placed, and joints
// off the chain at the values --joint gives (mimic joints following).
#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_export.hpp"
#include "poecal/io/urdf_model.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace poecal {
namespace {

using test::input_error_message;
using test::pose_distance;
using ::testing::HasSubstr;

constexpr double kVisualTolerance = 1e-12;

/// base -j1 (revolute z, the chain)-> l1 -> tool; off the chain: `plate` fixed
/// to l1, `head` on the revolute `neck` from the base, `finger` on a prismatic
/// joint of the head, `finger2` mimicking it (x2 + 0.01), `wheel` continuous.
constexpr const char* kTree = R"(<?xml version="1.0"?>
<robot name="tree">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <material name="skin"><texture filename="skin.png"/></material>
  <link name="base">
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.3 0.1"/></geometry><material name="red"/></visual>
    <collision><geometry><sphere radius="0.25"/></geometry></collision>
  </link>
  <link name="l1">
    <visual><origin xyz="0 0 0.2" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
      <material name="inline"><color rgba="0 0.5 1 0.8"/></material></visual>
  </link>
  <link name="tool"/>
  <link name="plate"><visual><geometry><sphere radius="0.02"/></geometry><material name="skin"/></visual></link>
  <link name="head"><visual><origin xyz="0.1 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="finger"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <link name="finger2"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <link name="wheel"><visual><origin xyz="0 0.1 0"/><geometry><sphere radius="0.03"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l1"/><child link="tool"/><origin xyz="0.4 0 0.2"/></joint>
  <joint name="plate_joint" type="fixed"><parent link="l1"/><child link="plate"/><origin xyz="0.2 0 0.3"/></joint>
  <joint name="neck" type="revolute"><parent link="base"/><child link="head"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="head"/><child link="finger"/>
    <origin xyz="0.1 0 0.1"/><axis xyz="0 1 0"/><limit lower="0" upper="0.05" effort="1" velocity="1"/></joint>
  <joint name="slide2" type="prismatic"><parent link="head"/><child link="finger2"/>
    <origin xyz="0.1 0 0.1"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/>
    <mimic joint="slide" multiplier="2" offset="0.01"/></joint>
  <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/>
    <origin xyz="0 0.5 0"/><axis xyz="1 0 0"/></joint>
</robot>
)";

UrdfModel load_tree(std::map<std::string, double> joints = {}, UrdfGeometry geometry = UrdfGeometry::visual,
                    const std::string& xml = kTree) {
  UrdfOptions o{"base", "tool", {}};
  o.joint_values = std::move(joints);
  o.geometry = geometry;
  return parse_urdf(xml, "tree.urdf", o);
}

/// The visual whose size is `size` (each shape here has a size of its own).
const LinkVisual& visual_of_size(const UrdfModel& m, const Vec3& size) {
  for (const LinkVisual& v : m.model.visuals)
    if (v.size == size) return v;
  ADD_FAILURE() << "no visual of size " << size.transpose();
  return m.model.visuals.front();
}

TEST(UrdfPrimitives, ShapesSizesOriginsAndColours) {
  const UrdfModel m = load_tree();
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  ASSERT_EQ(m.model.visuals.size(), 7u);
  const LinkVisual& box = visual_of_size(m, Vec3(0.4, 0.3, 0.1));
  EXPECT_EQ(box.shape, VisualShape::box);
  EXPECT_EQ(box.link, 0);
  EXPECT_TRUE(box.mesh.empty());
  EXPECT_LT(pose_distance(box.origin, SE3{Mat3::Identity(), Vec3(0, 0, 0.05)}), kVisualTolerance);
  ASSERT_TRUE(box.color.has_value());  // by name from the robot's <material>
  EXPECT_EQ(*box.color, Vec4(1, 0, 0, 1));

  const LinkVisual& cylinder = visual_of_size(m, Vec3(0.05, 0.4, 0));
  EXPECT_EQ(cylinder.shape, VisualShape::cylinder);
  EXPECT_EQ(cylinder.link, 1);
  const Mat3 pitch = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();
  EXPECT_LT(pose_distance(cylinder.origin, SE3{pitch, Vec3(0, 0, 0.3)}), 1e-9);
  ASSERT_TRUE(cylinder.color.has_value());  // inline
  EXPECT_EQ(*cylinder.color, Vec4(0, 0.5, 1, 0.8));

  const LinkVisual& plate = visual_of_size(m, Vec3(0.02, 0, 0));
  EXPECT_EQ(plate.shape, VisualShape::sphere);
  EXPECT_FALSE(plate.color.has_value());  // a texture only: the renderer's grey
}

TEST(UrdfPrimitives, OffChainLinksStandAtTheirJointsZero) {
  const UrdfModel m = load_tree();
  // fixed to l1: moves with j1, at l1's origin + (0.2, 0, 0.3)
  const LinkVisual& plate = visual_of_size(m, Vec3(0.02, 0, 0));
  EXPECT_EQ(plate.link, 1);
  EXPECT_LT((plate.origin.p - Vec3(0.2, 0, 0.4)).norm(), kVisualTolerance);
  // the head hangs from the base through `neck`: it stays with the base
  const LinkVisual& head = visual_of_size(m, Vec3(0.1, 0.1, 0.1));
  EXPECT_EQ(head.link, 0);
  EXPECT_LT((head.origin.p - Vec3(0.1, 0, 1)).norm(), kVisualTolerance);
}

TEST(UrdfPrimitives, JointValuesMoveTheLinksBelowThem) {
  const UrdfModel m = load_tree({{"neck", M_PI / 2}, {"slide", 0.03}, {"spin", M_PI / 2}});
  ASSERT_TRUE(m.warnings.empty()) << m.warnings.front();
  // neck turns the head's box (0.1 along x of the joint) onto +y
  EXPECT_LT((visual_of_size(m, Vec3(0.1, 0.1, 0.1)).origin.p - Vec3(0, 0.1, 1)).norm(), 1e-12);
  // the spheres of radius 0.01: slide at 0.03 along y of the head, slide2 at
  // 2 * 0.03 + 0.01 along -y; both from (0.1, 0, 0.1) in the turned head
  std::vector<Vec3> fingers;
  for (const LinkVisual& v : m.model.visuals)
    if (v.size == Vec3(0.01, 0, 0)) fingers.push_back(v.origin.p);
  ASSERT_EQ(fingers.size(), 2u);
  const Vec3 finger(-0.03, 0.1, 1.1), finger2(0.07, 0.1, 1.1);  // head x -> world y, head y -> world -x
  EXPECT_LT(std::min((fingers[0] - finger).norm(), (fingers[1] - finger).norm()), 1e-12);
  EXPECT_LT(std::min((fingers[0] - finger2).norm(), (fingers[1] - finger2).norm()), 1e-12);
  // spin turns the wheel's (0, 0.1, 0) about x onto +z
  EXPECT_LT((visual_of_size(m, Vec3(0.03, 0, 0)).origin.p - Vec3(0, 0.5, 0.1)).norm(), 1e-12);
  // the URDF's own link frames stay at zero: export --into writes them
  EXPECT_LT((m.links.at("head").frame.p - Vec3(0, 0, 1)).norm(), kVisualTolerance);
  EXPECT_LT(pose_distance(m.links.at("head").frame, SE3{Mat3::Identity(), Vec3(0, 0, 1)}), kVisualTolerance);
}

TEST(UrdfPrimitives, BadJointValuesAreNamed) {
  EXPECT_EQ(input_error_message([] { load_tree({{"nose", 1}}); }), "tree.urdf: --joint nose: no such joint");
  EXPECT_EQ(input_error_message([] {
              load_tree({{"j1", 1}});
            }),
            "tree.urdf: --joint j1: a joint of the chain; its values come from --joints or the data");
  EXPECT_EQ(input_error_message([] {
              load_tree({{"plate_joint", 1}});
            }),
            "tree.urdf: --joint plate_joint: a fixed joint cannot move");
  EXPECT_EQ(input_error_message([] {
              load_tree({{"slide2", 1}});
            }),
            "tree.urdf: --joint slide2: mimics joint 'slide'; give that joint's value");
  EXPECT_EQ(input_error_message([] {
              load_tree({{"neck", std::numeric_limits<double>::infinity()}});
            }),
            "tree.urdf: --joint neck: the value inf is not finite");
}

TEST(UrdfPrimitives, CollisionShapesInsteadOfVisuals) {
  const UrdfModel m = load_tree({}, UrdfGeometry::collision);
  ASSERT_EQ(m.model.visuals.size(), 1u);
  EXPECT_EQ(m.model.visuals[0].shape, VisualShape::sphere);
  EXPECT_EQ(m.model.visuals[0].size, Vec3(0.25, 0, 0));
  EXPECT_FALSE(m.model.visuals[0].color.has_value());
}

std::string with_base_visual(const std::string& geometry) {
  std::string xml = kTree;
  const std::string from = "<box size=\"0.4 0.3 0.1\"/>";
  xml.replace(xml.find(from), from.size(), geometry);
  return xml;
}

TEST(UrdfPrimitives, SizesThatAreNotPositiveAreWarnedAndSkipped) {
  const auto warning_of = [](const std::string& geometry) {
    const UrdfModel m = load_tree({}, UrdfGeometry::visual, with_base_visual(geometry));
    EXPECT_EQ(m.model.visuals.size(), 6u) << geometry;
    return m.warnings.size() == 1 ? m.warnings[0] : std::string("warnings: ") + std::to_string(m.warnings.size());
  };
  EXPECT_EQ(warning_of("<box size=\"0.4 -0.3 0.1\"/>"),
            "tree.urdf: link 'base': box size (0.4, -0.3, 0.1) is not three positive lengths; the link is drawn "
            "without it");
  EXPECT_EQ(warning_of("<cylinder radius=\"0\" length=\"0.2\"/>"),
            "tree.urdf: link 'base': cylinder radius 0 and length 0.2: both must be positive; the link is drawn "
            "without it");
  EXPECT_EQ(warning_of("<sphere radius=\"-1\"/>"),
            "tree.urdf: link 'base': sphere radius -1 is not positive; the link is drawn without it");
  // urdfdom refuses a size that is no finite number and drops the element: its message is the warning
  const std::string nan = warning_of("<sphere radius=\"inf\"/>");
  EXPECT_THAT(nan, HasSubstr("tree.urdf: "));
  EXPECT_THAT(nan, HasSubstr("radius [inf] is not a valid float"));
  EXPECT_THAT(nan, HasSubstr("Link [base]"));
}

TEST(UrdfPrimitives, ExportedUrdfKeepsThePrimitives) {
  Model model = load_tree().model;
  const std::string urdf = model_to_urdf(model);
  EXPECT_THAT(urdf, HasSubstr("<box size=\"0.40000000000000002 0.29999999999999999 0.10000000000000001\"/>"));
  EXPECT_THAT(urdf, HasSubstr("<cylinder radius=\"0.050000000000000003\" length=\"0.40000000000000002\"/>"));
  const UrdfModel back = parse_urdf(urdf, "exported.urdf", exported_urdf_chain(model));
  ASSERT_EQ(back.model.visuals.size(), model.visuals.size());
  for (std::size_t i = 0; i < model.visuals.size(); ++i) {
    const LinkVisual& a = model.visuals[i];
    const auto same = [&](const LinkVisual& b) {
      return b.shape == a.shape && (b.size - a.size).norm() < 1e-15 && b.link == a.link &&
             pose_distance(b.origin, a.origin) < 1e-9 && b.color == a.color;
    };
    EXPECT_TRUE(std::any_of(back.model.visuals.begin(), back.model.visuals.end(), same)) << "visual " << i;
  }
}

TEST(UrdfPrimitives, TiagoTorsoColumnStandsOnTheBase) {
  const std::string tiago = std::string(POECAL_TEST_DATA_DIR) + "/tiago";
  const UrdfModel m = load_urdf(tiago + "/urdf/tiago_48_schunk.urdf", {"", "wrist_ft_tool_link", {tiago}});
  const auto box = std::find_if(m.model.visuals.begin(), m.model.visuals.end(),
                                [](const LinkVisual& v) { return v.shape == VisualShape::box; });
  ASSERT_NE(box, m.model.visuals.end());
  EXPECT_EQ(box->size, Vec3(0.18, 0.2, 0.55));
  EXPECT_EQ(box->link, 0);  // fixed to base_link, below the torso's prismatic joint
  // base_footprint -> base_link 0.0985 up, -> torso_fixed_column_link (-0.062, 0, 0.195), the box 0.275 above
  EXPECT_LT((box->origin.p - Vec3(-0.062, 0, 0.0985 + 0.195 + 0.275)).norm(), 1e-12);
  ASSERT_TRUE(box->color.has_value());  // "DarkGrey", named from the robot's <material>
  EXPECT_EQ(*box->color, Vec4(0.1, 0.1, 0.1, 1));
}

}  // namespace
}  // namespace poecal
