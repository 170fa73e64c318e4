// Masses and compliance in model files and URDFs (docs/compliance.md): read
// where the file puts them, written back unchanged, bad values named.
#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_model.hpp"

#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace poecal {
namespace model_masses_test {

using ::testing::HasSubstr;

TEST(ModelFileMasses, RoundTripWithTheCompliance) {
  Model m = *builtin_robot("ur5");
  m.compliance = Compliance{{0, 1e-4, 2e-4, 3e-4, 4e-4, 0}, Loading{}};
  m.compliance->loading.gravity = Vec3(0.1, 0.2, -9.8);
  m.compliance->loading.payload = Payload{1.5, Vec3(0, 0.01, 0.1)};
  const Model back = parse_model_json(model_to_json(m), "written.json");
  ASSERT_EQ(back.masses.size(), m.masses.size());
  for (std::size_t i = 0; i < m.masses.size(); ++i) {
    EXPECT_EQ(back.masses[i].link, m.masses[i].link);
    EXPECT_EQ(back.masses[i].mass, m.masses[i].mass);
    EXPECT_EQ(back.masses[i].centre, m.masses[i].centre);
  }
  ASSERT_TRUE(back.compliance);
  EXPECT_EQ(back.compliance->k, m.compliance->k);
  EXPECT_EQ(back.compliance->loading.gravity, m.compliance->loading.gravity);
  ASSERT_TRUE(back.compliance->loading.payload);
  EXPECT_EQ(back.compliance->loading.payload->centre, m.compliance->loading.payload->centre);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.4);
  EXPECT_LT(test::pose_distance(forward_kinematics(back, q), forward_kinematics(m, q)), 1e-15);
  EXPECT_GT(test::pose_distance(forward_kinematics(back, q), forward_kinematics(*builtin_robot("ur5"), q)), 1e-4);
}

std::string error_of(const std::string& text) {
  return test::input_error_message([&] { parse_model_json(text, "r.json"); });
}

constexpr const char* kJoint = R"({"type": "revolute", "axis": [0, 0, 1], "point": [0, 0, 0]})";

std::string poe_with(const std::string& extra) {
  return std::string(R"({"convention": "poe", "joints": [)") + kJoint + R"(], "home": {"position": [1, 0, 0], )" +
         R"("quaternion": [1, 0, 0, 0]}, )" + extra + "}";
}

TEST(ModelFileMasses, BadValuesAreNamed) {
  EXPECT_THAT(error_of(poe_with(R"("masses": [{"link": 2, "mass": 1, "centre": [0, 0, 0]}])")),
              HasSubstr("masses[0].link"));
  EXPECT_THAT(error_of(poe_with(R"("masses": [{"link": 1, "mass": -1, "centre": [0, 0, 0]}])")),
              HasSubstr("masses[0].mass"));
  EXPECT_THAT(error_of(poe_with(R"("compliance": {"k": [1, 2]})")), HasSubstr("compliance.k"));
  EXPECT_THAT(error_of(poe_with(R"("compliance": {"k": [1], "spring": 2})")), HasSubstr("spring"));
}

/// A base, a link turning about z at x = 1, with a fixed sensor hanging off it.
constexpr const char* kLoaded = R"(<?xml version="1.0"?>
<robot name="loaded">
  <link name="base"><inertial><origin xyz="0 0 0.1"/><mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="tool"/>
  <link name="sensor"><inertial><origin xyz="0 0.1 0"/><mass value="0.5"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="to_tool" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="1 0 0"/></joint>
  <joint name="to_sensor" type="fixed"><parent link="arm"/><child link="sensor"/><origin xyz="0.2 0 0.3"/></joint>
</robot>
)";

TEST(UrdfMasses, AreCarriedByTheLinkTheyHangFrom) {
  const UrdfModel u = parse_urdf(kLoaded, "loaded.urdf", {"base", "tool", {}});
  ASSERT_EQ(u.model.masses.size(), 3u);
  double total = 0;
  for (const PointMass& m : u.model.masses) {
    total += m.mass;
    if (m.mass == 10) {
      EXPECT_EQ(m.link, 0);
    }
    if (m.mass == 2) {
      EXPECT_EQ(m.link, 1);
      EXPECT_LT((m.centre - Vec3(1.5, 0, 0)).norm(), 1e-15);
    }
    if (m.mass == 0.5) {  // off the chain, fixed to the arm
      EXPECT_EQ(m.link, 1);
      EXPECT_LT((m.centre - Vec3(1.2, 0.1, 0.3)).norm(), 1e-15);
    }
  }
  EXPECT_EQ(total, 12.5);
  // About y at x = 1: the arm (2 kg at 0.5 m) and the sensor (0.5 kg at 0.2 m out, 0.3 m up).
  const double tau = gravity_torques(u.model, Eigen::VectorXd::Zero(1), Loading{})[0];
  EXPECT_NEAR(tau, 9.81 * (2 * 0.5 + 0.5 * 0.2), 1e-12);
}

}  // namespace model_masses_test
}  // namespace poecal
