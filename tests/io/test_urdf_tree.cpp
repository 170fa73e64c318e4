// URDFs that urdfdom accepts but that are no tree of joints, or that a hostile
// file makes large: loops, a link under two joints, more movable joints than
// the bound, numbers that overflow the chain, and a long chain read in linear
// time. Each was an endless walk, a leak (fuzz_urdf's findings, seen by the ASan
// build) or NaN in the model before; each is now an InputError naming the joint or link.
#include "poecal/io/urdf_model.hpp"

#include "poecal/core/error.hpp"
#include "test_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace poecal {
namespace {

using ::testing::HasSubstr;

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& origin = "") {
  return fmt::format(R"(<joint name="{}" type="{}"><parent link="{}"/><child link="{}"/>{}<axis xyz="0 0 1"/>)"
                     R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)",
                     name, type, parent, child, origin);
}

std::string robot(const std::string& links, const std::string& joints) {
  return "<robot name=\"t\">" + links + joints + "</robot>";
}

std::string links(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += fmt::format("<link name=\"{}\"/>", n);
  return s;
}

/// base -> l1 -> ... -> l{n} through n joints of `type`.
std::string chain(int n, const std::string& type) {
  std::string l = "<link name=\"base\"/>", j;
  for (int i = 1; i <= n; ++i) {
    l += fmt::format("<link name=\"l{}\"/>", i);
    j += joint(fmt::format("j{}", i), type, i == 1 ? "base" : fmt::format("l{}", i - 1), fmt::format("l{}", i),
               "<origin xyz=\"0 0 0.1\"/>");
  }
  return robot(l, j);
}

UrdfModel parse_tree(const std::string& xml, const std::string& base = "", const std::string& tip = "") {
  return parse_urdf(xml, "t.urdf", {base, tip, {}});
}

TEST(UrdfTree, LoopApartFromTheRootIsAnError) {
  // urdfdom finds one root (r) and keeps b <-> c, whose parents are each other
  const std::string xml = robot(links({"r", "a", "b", "c", "d"}),
                                joint("ja", "revolute", "r", "a") + joint("jb", "revolute", "c", "b") +
                                    joint("jc", "revolute", "b", "c") + joint("jd", "revolute", "c", "d"));
  const std::string expected = "t.urdf: the joints form a loop through link 'c'";
  EXPECT_THAT(test::input_error_message([&] { parse_tree(xml); }), HasSubstr(expected));
  EXPECT_THAT(test::input_error_message([&] { parse_tree(xml, "", "c"); }),
              HasSubstr(expected));  // was an endless walk up from c
}

TEST(UrdfTree, LoopWithoutARootIsAnError) {
  // a link its own parent and two roots (r, x): urdfdom fails and leaked what it had linked (ASan build)
  const std::string xml =
      robot(links({"r", "a", "b", "x"}), joint("ja", "revolute", "r", "a") + joint("jb", "fixed", "b", "b"));
  EXPECT_THAT(test::input_error_message([&] { parse_tree(xml); }),
              HasSubstr("t.urdf: the joints form a loop through link 'b'"));
}

TEST(UrdfTree, LinkUnderTwoJointsIsAnError) {
  // no loop: r -> a, r -> b -> a; urdfdom keeps one of a's parents
  const std::string xml =
      robot(links({"r", "a", "b"}),
            joint("ja", "revolute", "r", "a") + joint("jb", "revolute", "r", "b") + joint("jc", "revolute", "b", "a"));
  EXPECT_THAT(test::input_error_message([&] { parse_tree(xml); }),
              HasSubstr("t.urdf: link 'a' is the child of more than one joint"));
}

TEST(UrdfTree, MovableJointsAreBounded) {
  EXPECT_EQ(parse_tree(chain(kMaxUrdfChainJoints, "revolute")).model.dof(), kMaxUrdfChainJoints);
  EXPECT_THAT(test::input_error_message([] { parse_tree(chain(kMaxUrdfChainJoints + 1, "revolute")); }),
              HasSubstr(fmt::format("t.urdf: more than {} movable joints between links 'base' and 'l{}'",
                                    kMaxUrdfChainJoints, kMaxUrdfChainJoints + 1)));
}

TEST(UrdfTree, LongFixedChainsAreReadWhole) {
  // 5000 links in one line: the default tip and the link placements walk it
  // once (they walked up from every link before: 1.25e7 steps).
  constexpr int kLinks = 5000;
  std::string xml = chain(kLinks, "fixed");
  xml.replace(xml.find("type=\"fixed\""), 12, "type=\"revolute\"");
  const UrdfModel m = parse_tree(xml);
  EXPECT_EQ(m.model.dof(), 1);
  // 5000 roundings of a sum below 500 (ulp 5.7e-14): 3e-10 at most
  EXPECT_NEAR(m.model.home.p.z(), kLinks * 0.1, 1e-9);
}

TEST(UrdfTree, NonFiniteChainsAreErrors) {
  const std::string big_origin =
      robot(links({"a", "b", "c"}), joint("j1", "revolute", "a", "b", R"(<origin xyz="1e308 0 0"/>)") +
                                        joint("j2", "fixed", "b", "c", R"(<origin xyz="1e308 0 0"/>)"));
  EXPECT_THAT(test::input_error_message([&] { parse_tree(big_origin); }),
              HasSubstr("t.urdf: joint 'j2': origin too large: the chain's frame is not finite"));
  // an axis (1, -1, 0) / sqrt(2) through a point 1.5e308 (1, 1, 1) away: -w x p overflows
  const std::string far_axis =
      robot(links({"a", "b", "c"}), joint("j0", "fixed", "a", "b", R"(<origin xyz="1.5e308 1.5e308 1.5e308"/>)") +
                                        R"(<joint name="j1" type="continuous"><parent link="b"/><child link="c"/>)"
                                        R"(<axis xyz="1 -1 0"/></joint>)");
  EXPECT_THAT(test::input_error_message([&] { parse_tree(far_axis); }),
              HasSubstr("joint 'j1': origin too large: its screw axis is not finite"));
}

TEST(UrdfTree, HugeAxesAreNormalizedWithoutOverflow) {
  const std::string xml = robot(links({"a", "b"}), R"(<joint name="j1" type="continuous"><parent link="a"/>)"
                                                   R"(<child link="b"/><axis xyz="1e200 -1e200 0"/></joint>)");
  const Model m = parse_tree(xml).model;
  EXPECT_LT((m.joints[0].twist.head<3>() - Vec3(1, -1, 0) / std::sqrt(2.0)).norm(), 1e-15);
}

TEST(UrdfTree, NonFiniteVisualIsAWarning) {
  // a link off the chain 1e308 + 1e308 away: its mesh's pose is not finite
  const std::string mesh = (std::filesystem::temp_directory_path() / "poecal_urdf_tree_mesh.stl").string();
  std::ofstream(mesh) << "solid x\nendsolid x\n";
  const std::string visual = "<visual><geometry><mesh filename=\"" + mesh + "\"/></geometry></visual>";
  const std::string xml =
      robot("<link name=\"a\"/><link name=\"b\"/><link name=\"far\"/><link name=\"farther\">" + visual + "</link>",
            joint("j1", "revolute", "a", "b") + joint("f1", "fixed", "a", "far", R"(<origin xyz="1e308 0 0"/>)") +
                joint("f2", "fixed", "far", "farther", R"(<origin xyz="1e308 0 0"/>)"));
  const UrdfModel m = parse_urdf(xml, "t.urdf", {"", "b", {}, true});
  std::filesystem::remove(mesh);
  EXPECT_TRUE(m.model.visuals.empty());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], "t.urdf: link 'farther': mesh '" + mesh +
                               "' has a non-finite pose, scale or colour; the link is drawn without it");
}

TEST(UrdfTree, NoSuchLinkListsTwentyNames) {
  EXPECT_THAT(
      test::input_error_message([] { parse_tree(chain(30, "revolute"), "", "hand"); }),
      HasSubstr("--tip-link 'hand': no such link; the links are base, l1, l10, l11, l12, l13, l14, l15, l16, l17, "
                "l18, l19, l2, l20, l21, l22, l23, l24, l25, l26, ... (31 links)"));
}

}  // namespace
}  // namespace poecal
