// UR's kinematics file: the origins of a description built from UR's published
// DH table come out as that table's, and a calibrated arm reads back through
// urdfdom to the model.
#include "poecal/io/ur_kinematics.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_export.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace poecal {
namespace {

constexpr double kUrRoundTrip = 1e-9;

/// UR5's DH table as Universal Robots publishes it (d, a, alpha per joint).
struct DhRow {
  double d, a, alpha;
};
constexpr std::array<DhRow, 6> kUr5Dh{{{0.089159, 0, M_PI / 2},
                                       {0, -0.425, 0},
                                       {0, -0.39225, 0},
                                       {0.10915, 0, M_PI / 2},
                                       {0.09465, 0, -M_PI / 2},
                                       {0.0823, 0, 0}}};

/// Joint i's origin in UR's description: Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i).
SE3 dh_origin(std::size_t i) {
  const double a = i == 0 ? 0 : kUr5Dh[i - 1].a, alpha = i == 0 ? 0 : kUr5Dh[i - 1].alpha, d = kUr5Dh[i].d;
  return {Eigen::AngleAxisd(alpha, Vec3::UnitX()).toRotationMatrix(),
          Vec3(a, -std::sin(alpha) * d, std::cos(alpha) * d)};
}

/// A URDF laid out as UR's description (base_link, base_link_inertia turned
/// by pi, axes z, flange and tool0), written here from the DH table.
std::string ur5_description() {
  constexpr std::array<const char*, 7> links{"base_link_inertia", "shoulder_link", "upper_arm_link", "forearm_link",
                                             "wrist_1_link",      "wrist_2_link",  "wrist_3_link"};
  std::string s = R"(<robot name="ur5"><link name="base_link"/><link name="base_link_inertia"/><link name="base"/>
<joint name="base_link-base_link_inertia" type="fixed"><parent link="base_link"/><child link="base_link_inertia"/>
<origin xyz="0 0 0" rpy="0 0 3.141592653589793"/></joint>
<joint name="base_link-base_fixed_joint" type="fixed"><parent link="base_link"/><child link="base"/>
<origin xyz="0 0 0" rpy="0 0 3.141592653589793"/></joint>
)";
  for (std::size_t i = 0; i < 6; ++i) {
    const SE3 o = dh_origin(i);
    s += fmt::format(R"(<link name="{}"/><joint name="{}" type="revolute"><parent link="{}"/><child link="{}"/>
<origin xyz="{} {} {}" rpy="{} 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
)",
                     links[i + 1], kUrJoints[i], links[i], links[i + 1], o.p.x(), o.p.y(), o.p.z(),
                     i == 0 ? 0 : kUr5Dh[i - 1].alpha);
  }
  return s + R"(<link name="flange"/><link name="tool0"/>
<joint name="wrist_3-flange" type="fixed"><parent link="wrist_3_link"/><child link="flange"/>
<origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/></joint>
<joint name="flange-tool0" type="fixed"><parent link="flange"/><child link="tool0"/>
<origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/></joint></robot>
)";
}

Model read_ur(const std::string& text, const std::string& tip = "tool0") {
  return parse_urdf(text, "ur5.urdf", {"base_link", tip, {}, true}).model;
}

TEST(UrKinematics, NominalDescriptionGivesUrsTable) {
  const std::string urdf = ur5_description();
  const UrKinematics k = ur_kinematics(read_ur(urdf), urdf, "ur5.urdf");
  EXPECT_TRUE(k.warnings.empty());
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_LT((k.origins[i].p - dh_origin(i).p).norm(), 1e-12) << kUrKinematicsEntries[i];
    EXPECT_LT((k.origins[i].R - dh_origin(i).R).norm(), 1e-12) << kUrKinematicsEntries[i];
  }
  EXPECT_LT(k.tcp.p.norm(), 1e-12);  // tool0 is wrist_3_link's frame
  EXPECT_LT((k.tcp.R - Mat3::Identity()).norm(), 1e-12);
  const std::string yaml = ur_kinematics_yaml(k, "ur5");
  EXPECT_THAT(yaml, testing::HasSubstr("  shoulder:\n    x: 0\n    y: 0\n    z: 0.089159\n"));
  EXPECT_THAT(yaml, testing::ContainsRegex("\n  hash: poecal_[0-9a-f]{16}\n$"));
}

TEST(UrKinematics, CalibratedArmReadsBackThroughUrdfdom) {
  const std::string urdf = ur5_description();
  const Model nominal = read_ur(urdf);
  Model m = perturbed_robot(nominal, 5, {2e-3, 2e-3});
  m.urdf = nominal.urdf;
  m.home = m.home * SE3{Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix(), Vec3(0.01, 0.02, 0.15)};
  const UrKinematics k = ur_kinematics(m, urdf, "ur5.urdf");
  const std::string yaml = ur_kinematics_yaml(k, "ur5");
  const std::array<SE3, 6> origins = parse_ur_kinematics(yaml, "kinematics.yaml");
  const ExportResidual e = compare_models(m, ur_kinematics_model(origins, k.base, k.tcp), 1000, 3);
  EXPECT_LT(e.position, kUrRoundTrip);
  EXPECT_LT(e.orientation, kUrRoundTrip);
  // The calibration moves the origins by millimetres, and the hash follows the values.
  EXPECT_LT((origins[1].p - dh_origin(1).p).norm(), 0.02);
  const std::string nominal_yaml = ur_kinematics_yaml(ur_kinematics(nominal, urdf, "u"), "ur5");
  EXPECT_NE(yaml.substr(yaml.find("hash")), nominal_yaml.substr(nominal_yaml.find("hash")));
}

TEST(UrKinematics, OlderUrdfIsRightButWarnedAbout) {
  const std::string path = std::filesystem::path(POECAL_TEST_DATA_DIR) / "ur/ur_description/urdf/ur5_robot.urdf";
  const std::string urdf = read_urdf_text(path);
  const Model nominal = parse_urdf(urdf, path, {"", "tool0", {}, true}).model;
  Model m = perturbed_robot(nominal, 2, {2e-3, 2e-3});
  m.urdf = nominal.urdf;
  const UrKinematics k = ur_kinematics(m, urdf, path);
  ASSERT_EQ(k.warnings.size(), 1u);
  EXPECT_THAT(k.warnings[0], testing::HasSubstr("not a URDF of UR's current description"));
  const ExportResidual e =
      compare_models(m, ur_kinematics_model(parse_ur_kinematics(ur_kinematics_yaml(k, "ur5"), "k"), k.base, k.tcp),
                     1000, 3);
  EXPECT_LT(e.position, kUrRoundTrip);
}

TEST(UrKinematics, OtherRobotsAreRefused) {
  const std::string urdf = ur5_description();
  Model m = read_ur(urdf);
  m.urdf->joints[0].joint = "joint_1";
  EXPECT_THAT([&] { ur_kinematics(m, urdf, "ur5.urdf"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("six revolute joints shoulder_pan_joint")));
  const Model ur = read_ur(urdf);
  std::string no_base = urdf;
  for (const auto& [from, to] :
       {std::pair{"\"base_link_inertia\"", "\"inertia\""}, std::pair{"\"base\"", "\"ros_base\""}})
    for (std::size_t at; (at = no_base.find(from)) != std::string::npos;)
      no_base.replace(at, std::string(from).size(), to);
  EXPECT_THAT([&] { ur_kinematics(ur, no_base, "ur5.urdf"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("no link 'base_link_inertia' or 'base'")));
}

TEST(UrKinematics, FileErrorsNameTheLine) {
  const std::string urdf = ur5_description();
  const std::string yaml = ur_kinematics_yaml(ur_kinematics(read_ur(urdf), urdf, "u"), "ur5");
  const auto without = [&](const std::string& from, const std::string& to) {
    std::string s = yaml;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_THAT([&] { parse_ur_kinematics(without("    z: 0.089159\n", "    z: 0,089159\n"), "k.yaml"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("k.yaml:9: 'shoulder.z': expected a number")));
  EXPECT_THAT([&] { parse_ur_kinematics(without("    z: 0.089159\n", ""), "k.yaml"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("'shoulder.z' is missing")));
  EXPECT_THAT([&] { parse_ur_kinematics(without("  forearm:", "  elbow:"), "k.yaml"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("'elbow': not one of shoulder")));
  EXPECT_THAT([&] { parse_ur_kinematics("shoulder:\n", "k.yaml"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("expected 'kinematics:' first")));
}

}  // namespace
}  // namespace poecal
