// A calibration written into the robot's own URDF: the chain reads back as the
// calibrated model, every byte off the changed attributes is the original's.
#include "poecal/io/urdf_update.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_export.hpp"
#include "poecal/io/urdf_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

namespace poecal {
namespace {

namespace fs = std::filesystem;

constexpr double kUpdateRoundTrip = 1e-9;

fs::path test_data() { return fs::path(POECAL_TEST_DATA_DIR); }

struct Robot {
  std::string path, text;
  UrdfOptions chain;
};

Robot ur5(std::string tip = "tool0") {
  const std::string path = (test_data() / "ur/ur_description/urdf/ur5_robot.urdf").string();
  return {path, read_urdf_text(path), {"", std::move(tip), {}, true}};
}

Robot tiago() {
  const std::string path = (test_data() / "tiago/urdf/tiago_48_schunk.urdf").string();
  return {path, read_urdf_text(path), {"", "wrist_ft_tool_link", {}, true}};
}

/// The robot read from its URDF, every axis moved and turned by a few mm and mrad.
Model perturbed_from_urdf(const Robot& r, std::uint64_t seed = 3) {
  const Model nominal = parse_urdf(r.text, r.path, r.chain).model;
  Model actual = perturbed_robot(nominal, seed, {3e-3, 3e-3});
  actual.urdf = nominal.urdf;
  return actual;
}

std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Each <joint name="NAME" ...>...</joint> of the text, as written.
std::map<std::string, std::string> joint_blocks(const std::string& text) {
  std::map<std::string, std::string> blocks;
  const std::regex joint(R"re(<joint name="([^"]+)" type=[^>]*>[\s\S]*?</joint>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), joint); it != std::sregex_iterator(); ++it)
    blocks[(*it)[1]] = (*it)[0];
  return blocks;
}

TEST(UrdfUpdate, Ur5ChainReadsBackAsTheCalibratedModel) {
  const Robot r = ur5();
  const Model m = perturbed_from_urdf(r);
  const UrdfUpdate u = update_urdf(m, r.text, r.path);
  const Model back = parse_urdf(u.text, "written.urdf", {u.base_link, u.tip_link, {}, true}).model;
  const ExportResidual e = compare_models(m, back, 1000, 7);
  EXPECT_LT(e.position, kUpdateRoundTrip);
  EXPECT_LT(e.orientation, kUpdateRoundTrip);
  EXPECT_THAT(u.changed_joints,
              testing::ElementsAre("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                                   "wrist_2_joint", "wrist_3_joint", "wrist_3_link-tool0_fixed_joint"));
  EXPECT_TRUE(u.tool_link.empty());
  // Only the lines of the changed origins and axes differ, one each.
  const std::vector<std::string> before = text_lines(r.text), after = text_lines(u.text);
  ASSERT_EQ(before.size(), after.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (before[i] == after[i]) continue;
    ++changed;
    EXPECT_THAT(after[i], testing::AnyOf(testing::HasSubstr("<origin"), testing::HasSubstr("<axis"))) << i + 1;
  }
  EXPECT_EQ(changed, 13u);  // six origins and axes, and tool0's origin
  const UrdfUpdateCheck check = check_urdf_update(m, r.text, u, "written.urdf", 1000);
  EXPECT_LT(check.chain.position, kUpdateRoundTrip);
  EXPECT_LT(check.off_chain, 1e-15);
  EXPECT_EQ(check.kept_joints, 3u);  // world_joint, base_link-base_fixed_joint, ee_fixed_joint
}

TEST(UrdfUpdate, NominalModelChangesNoTransform) {
  const Robot r = tiago();
  const Model nominal = parse_urdf(r.text, r.path, r.chain).model;
  const UrdfUpdate u = update_urdf(nominal, r.text, r.path);
  const UrdfModel a = parse_urdf(r.text, r.path, r.chain), b = parse_urdf(u.text, r.path, r.chain);
  for (const UrdfChainJoint& j : a.chain) {
    const auto k =
        std::find_if(b.chain.begin(), b.chain.end(), [&](const UrdfChainJoint& c) { return c.name == j.name; });
    ASSERT_NE(k, b.chain.end());
    EXPECT_LT((j.origin.p - k->origin.p).norm(), 1e-12) << j.name;
    EXPECT_LT((j.origin.R - k->origin.R).norm(), 1e-12) << j.name;
  }
  EXPECT_LT(u.largest_change, 1e-12);
}

TEST(UrdfUpdate, TiagoKeepsEveryOtherJointToTheByte) {
  const Robot r = tiago();
  const Model m = perturbed_from_urdf(r);
  const UrdfUpdate u = update_urdf(m, r.text, r.path);
  const auto before = joint_blocks(r.text), after = joint_blocks(u.text);
  ASSERT_EQ(before.size(), 55u);
  ASSERT_EQ(after.size(), before.size());
  const std::set<std::string> changed(u.changed_joints.begin(), u.changed_joints.end());
  EXPECT_EQ(changed.size(), 9u);  // torso, arm_1..7 and the fixed joint into the tip
  for (const auto& [name, block] : before) {
    if (changed.count(name)) EXPECT_NE(after.at(name), block) << name;
    else EXPECT_EQ(after.at(name), block) << name;
  }
  // Everything outside the joints (links, materials, Gazebo and transmission tags, comments) is kept.
  const std::regex joint(R"re(<joint name="[^"]+" type=[^>]*>[\s\S]*?</joint>)re");
  EXPECT_EQ(std::regex_replace(u.text, joint, ""), std::regex_replace(r.text, joint, ""));
  const UrdfUpdateCheck check = check_urdf_update(m, r.text, u, "written.urdf", 1000);
  EXPECT_LT(check.chain.position, kUpdateRoundTrip);
  EXPECT_LT(check.chain.orientation, kUpdateRoundTrip);
  EXPECT_EQ(check.kept_joints, 46u);
}

TEST(UrdfUpdate, ToolFrameOnTheLastJointsLinkGetsALinkOfItsOwn) {
  const Robot r = ur5("wrist_3_link");
  Model m = perturbed_from_urdf(r);
  m.home = m.home * SE3{Mat3::Identity(), Vec3(0.01, 0, 0.05)};
  const UrdfUpdate u = update_urdf(m, r.text, r.path);
  EXPECT_EQ(u.tool_link, "wrist_3_link_tool");
  EXPECT_EQ(u.tip_link, "wrist_3_link_tool");
  EXPECT_THAT(u.text, testing::HasSubstr("<joint name=\"wrist_3_link_tool_joint\" type=\"fixed\">"));
  const ExportResidual e =
      compare_models(m, parse_urdf(u.text, "w.urdf", {u.base_link, u.tip_link, {}, true}).model, 1000, 7);
  EXPECT_LT(e.position, kUpdateRoundTrip);
  const UrdfUpdateCheck check = check_urdf_update(m, r.text, u, "written.urdf", 100);
  EXPECT_EQ(check.kept_joints, 4u);  // tool0's fixed joint is off this chain now
}

TEST(UrdfUpdate, MissingOriginAndAxisAreInserted) {
  const std::string text = R"(<robot name="r">
  <link name="a"/> <link name="b"/> <link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0 0 1"/></joint>
</robot>
)";
  const Robot r{"r.urdf", text, {"a", "c", {}, true}};
  const Model m = perturbed_from_urdf(r);
  const UrdfUpdate u = update_urdf(m, text, "r.urdf");
  EXPECT_LT(compare_models(m, parse_urdf(u.text, "w", {u.base_link, u.tip_link, {}, true}).model, 200, 1).position,
            kUpdateRoundTrip);
  EXPECT_THAT(u.text, testing::HasSubstr("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"));
}

TEST(UrdfUpdate, XmlAsPeopleWriteItIsEditedInPlace) {
  // single quotes, attributes in any order, end tags, a character reference,
  // and a joint name inside a transmission, a comment and CDATA
  const std::string text = R"(<?xml version="1.0"?>
<robot name="arm">
  <!-- <joint name="j1"> in a comment -->
  <link name='base'/><link name="l1"/><link name="l2"/>
  <joint type='revolute' name='j1'><parent link='base'/><child link='l1'/><origin rpy='0 0 0' xyz='0 0 0.3'></origin>
    <axis xyz='0 0 1'></axis><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j&#50;" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/></joint>
  <transmission name="tr1"><joint name="j1"><hardwareInterface>x</hardwareInterface></joint></transmission>
  <gazebo reference="l1"><![CDATA[ <joint name="j2"> ]]></gazebo>
</robot>
)";
  const Robot r{"r.urdf", text, {"base", "l2", {}, true}};
  const Model m = perturbed_from_urdf(r);
  const UrdfUpdate u = update_urdf(m, text, "r.urdf");
  EXPECT_THAT(u.changed_joints, testing::ElementsAre("j1", "j2"));
  EXPECT_EQ(u.tool_link, "l2_tool");  // {T} moved off l2's frame
  EXPECT_LT(check_urdf_update(m, text, u, "w.urdf", 200).chain.position, kUpdateRoundTrip);
  EXPECT_THAT(u.text, testing::HasSubstr("<origin rpy='"));
  EXPECT_THAT(u.text, testing::HasSubstr("<transmission name=\"tr1\"><joint name=\"j1\"><hardwareInterface>x<"));
  EXPECT_THAT(u.text, testing::HasSubstr("<![CDATA[ <joint name=\"j2\"> ]]>"));
}

TEST(UrdfUpdate, ChainThatIsNotTheModelsIsRefusedNamingTheJoints) {
  const Robot r = ur5();
  const Model other = perturbed_from_urdf(tiago());
  EXPECT_THAT([&] { update_urdf(other, r.text, r.path); },
              testing::ThrowsMessage<InputError>(
                  testing::HasSubstr("no link 'base_footprint', which the calibrated model's chain")));
  Model renamed = perturbed_from_urdf(r);
  renamed.urdf->joints[2].joint = "forearm_joint";
  EXPECT_THAT([&] { update_urdf(renamed, r.text, r.path); },
              testing::ThrowsMessage<InputError>(
                  testing::HasSubstr("has the movable joints shoulder_pan_joint, shoulder_lift_joint, elbow_joint")));
  Model unnamed = perturbed_from_urdf(r);
  unnamed.urdf.reset();
  EXPECT_THAT([&] { update_urdf(unnamed, r.text, r.path); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("was not read from a URDF")));
  EXPECT_THAT([&] { update_urdf(perturbed_from_urdf(r), "<robot><link name='a'>", "bad.urdf"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("bad.urdf:1: not well-formed XML")));
  // tinyxml would read the stray lead byte with the '<' after it: refused, not edited
  std::string stray = r.text;
  stray.insert(stray.find("<origin"), "\xC4");
  EXPECT_THAT([&] { update_urdf(perturbed_from_urdf(r), stray, "stray.urdf"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("is not UTF-8")));
}

}  // namespace
}  // namespace poecal
