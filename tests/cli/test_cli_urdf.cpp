// End-to-end runs of `poecal` with URDF robots and registration: a small
// hand-written URDF simulated and calibrated, the URDF options' defects by exit
// code and message, and the real TIAGo and UR10e data of tests/data.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Three revolute joints and a prismatic one, a fixed tool; no meshes.
constexpr const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm4">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0.1 0.2" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.1 0 0" rpy="0 1.5707963 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l4"/><child link="tool"/><origin xyz="0.05 0.02 0.1"/></joint>
</robot>
)";

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

class CliUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / fmt::format("poecal-cli-urdf-{}-{}", ::getpid(), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "arm.urdf") << kArm;
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult poecal(const std::vector<std::string>& args) const {
    std::string command = fmt::format("cd '{}' && '{}'", dir_.string(), POECAL_EXE);
    for (const std::string& a : args) command += " '" + a + "'";
    command += " 2>&1";
    RunResult r;
    FILE* pipe = ::popen(command.c_str(), "r");
    std::array<char, 4096> buffer;
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) r.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return r;
  }

  nlohmann::json result(const std::string& out) const {
    std::ifstream in(dir_ / out / "result.json");
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

TEST_F(CliUrdf, SimulatedUrdfRobotCalibratesToItsActualRobot) {
  for (const auto& [file, seed] : {std::pair{"cal.csv", "1"}, std::pair{"ver.csv", "2"}}) {
    const RunResult s = poecal({"simulate", "--robot", "arm.urdf", "--tip-link", "tool", "--kind", "pose", "--poses",
                                "30", "--seed", seed, "--actual-seed", "5", "--out", file});
    ASSERT_EQ(s.exit_code, 0) << s.output;
  }
  const RunResult c = poecal({"calibrate", "--robot", "arm.urdf", "--calibration", "cal.csv", "--verification",
                              "ver.csv", "--no-render", "--no-report", "--out", "out"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const nlohmann::json j = result("out");
  EXPECT_EQ(j["robot"]["name"], "arm4");
  EXPECT_EQ(j["robot"]["prismatic"], 1);
  EXPECT_FALSE(j.contains("registration"));  // millimetres from the data: no registration
  EXPECT_LT(j["verification"]["after"]["position_m"]["rms"].get<double>(), 1e-9);

  // the calibrated model as a URDF: before calibration it already fits the data
  const RunResult e =
      poecal({"export", "--robot", "out/calibrated.json", "--format", "urdf", "--out", "calibrated.urdf"});
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const RunResult again = poecal({"calibrate", "--robot", "calibrated.urdf", "--calibration", "ver.csv", "--no-render",
                                  "--no-report", "--out", "again"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_LT(result("again")["calibration"]["before"]["position_m"]["rms"].get<double>(), 1e-9);
}

// The URDF's mesh is found relative to the working folder; calibrated.json,
// written two folders down, names it relative to itself, so that it is
// found again from there (a model file's meshes are read relative to it).
TEST_F(CliUrdf, CalibratedModelFindsTheUrdfsMeshesFromItsOwnFolder) {
  std::string urdf = kArm;
  const std::string bare = R"(<link name="l1"/>)";
  urdf.replace(urdf.find(bare), bare.size(),
               R"(<link name="l1"><visual><geometry><mesh filename="meshes/cube.stl"/></geometry></visual></link>)");
  std::ofstream(dir_ / "mesh_arm.urdf") << urdf;
  fs::create_directories(dir_ / "meshes");
  fs::create_directories(dir_ / "models");
  fs::copy_file(fs::path(POECAL_TEST_DATA_DIR) / "../render/data/cube_binary.stl", dir_ / "meshes/cube.stl");
  ASSERT_EQ(poecal({"simulate", "--robot", "mesh_arm.urdf", "--tip-link", "tool", "--kind", "pose", "--poses", "30",
                    "--actual-seed", "5", "--out", "cal.csv", "--write-actual", "models/actual.json"})
                .exit_code,
            0);
  const RunResult c = poecal({"calibrate", "--robot", "mesh_arm.urdf", "--calibration", "cal.csv", "--no-render",
                              "--no-report", "--out", "runs/first"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  std::ifstream in(dir_ / "runs/first/calibrated.json");
  const nlohmann::json model = nlohmann::json::parse(in);
  EXPECT_EQ(model["visuals"][0]["mesh"], "../../meshes/cube.stl");
  for (const char* file : {"runs/first/calibrated.json", "models/actual.json"}) {
    const RunResult r = poecal({"render", "--robot", file, "--out", "robot.png"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, ::testing::Not(HasSubstr("warning"))) << file;
  }
}

TEST_F(CliUrdf, RegisterReportsBothTransformsAndTheErrorsWithout) {
  ASSERT_EQ(
      poecal({"simulate", "--robot", "arm.urdf", "--kind", "point", "--poses", "40", "--out", "cal.csv"}).exit_code, 0);
  const RunResult c = poecal({"calibrate", "--robot", "arm.urdf", "--calibration", "cal.csv", "--register",
                              "--no-render", "--no-report", "--out", "out"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("registration (--register,"));
  const nlohmann::json j = result("out");
  ASSERT_TRUE(j.contains("registration"));
  EXPECT_TRUE(j["registration"]["requested"].get<bool>());
  EXPECT_TRUE(j["registration"]["base"].contains("quaternion_wxyz"));
  EXPECT_FALSE(j["registration"]["tool"].contains("quaternion_wxyz"));  // point data: a point
  EXPECT_TRUE(j["calibration"].contains("before_unregistered"));
  EXPECT_TRUE(fs::exists(dir_ / "out/calibrated_base_frame.json"));
}

TEST_F(CliUrdf, DemoTakesAUrdfRobot) {
  const RunResult d = poecal({"demo", "--robot", "arm.urdf", "--no-render", "--no-report", "--out", "demo"});
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_THAT(d.output, HasSubstr("poecal demo: arm4 (4 joints)"));
  EXPECT_TRUE(fs::exists(dir_ / "demo/calibrated.json"));
}

TEST_F(CliUrdf, Defects) {
  const auto expect = [&](const std::vector<std::string>& args, int code, const std::string& message) {
    const RunResult r = poecal(args);
    EXPECT_EQ(r.exit_code, code) << r.output;
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  };
  expect({"calibrate", "--robot", "none.urdf", "--calibration", "x.csv", "--out", "out"}, 3,
         "none.urdf: cannot open the URDF file");
  expect({"simulate", "--robot", "arm.urdf", "--tip-link", "hand", "--out", "out"}, 3,
         "arm.urdf: --tip-link 'hand': no such link; the links are base, l1, l2, l3, l4, tool");
  expect({"simulate", "--robot", "ur5", "--base-link", "base", "--out", "out"}, 3,
         "--base-link, --tip-link, --package-path, --allow-any-path, --joint and --geometry apply to URDF robots, not "
         "to 'ur5'");
  expect({"render", "--robot", "ur5", "--geometry", "collision", "--out", "out"}, 3,
         "apply to URDF robots, not to 'ur5'");
  expect({"render", "--robot", "arm.urdf", "--package-path", "nowhere", "--out", "out"}, 3,
         "--package-path: 'nowhere' is not a folder");
  // --joint: the syntax is a usage error (2), a joint the URDF cannot move an input error (3)
  expect({"render", "--robot", "arm.urdf", "--joint", "j1", "--out", "out"}, 2,
         "--joint: expected NAME=VALUE (a joint name and its value), got 'j1'");
  expect({"render", "--robot", "arm.urdf", "--joint", "j1=x", "--out", "out"}, 2,
         "--joint: joint 'j1': expected a number");
  expect({"render", "--robot", "arm.urdf", "--joint", "a=1", "--joint", "a=2", "--out", "out"}, 2,
         "--joint: joint 'a' is given twice");
  expect({"render", "--robot", "arm.urdf", "--joint", "nose=1", "--out", "out"}, 3,
         "arm.urdf: --joint nose: no such joint");
  expect({"render", "--robot", "arm.urdf", "--joint", "j2=1", "--out", "out"}, 3,
         "arm.urdf: --joint j2: a joint of the chain; its values come from --joints or the data");
  expect({"render", "--robot", "arm.urdf", "--joint", "tool_joint=1", "--out", "out"}, 3,
         "arm.urdf: --joint tool_joint: a fixed joint cannot move");
  expect({"render", "--robot", "arm.urdf", "--geometry", "both", "--out", "out"}, 2, "--geometry");
  std::ofstream(dir_ / "bad.urdf") << "<robot name='x'><link name='a'/><joint name='j' type='revolute'>";
  expect({"render", "--robot", "bad.urdf", "--out", "out"}, 3, "bad.urdf: cannot read the URDF");
  // a SCARA's joints all turn about z: the rotation about z between the frames is not determined
  ASSERT_EQ(poecal({"simulate", "--robot", "scara", "--poses", "30", "--out", "scara.csv"}).exit_code, 0);
  expect({"calibrate", "--robot", "scara", "--calibration", "scara.csv", "--register", "--out", "out"}, 4,
         "registration: the 30 poses do not determine the frame");
}

/// FIGAROH's joint-offset calibration on the same files (issue 6): 4.23 mm
/// held-out position RMSE on the 11-26 session.
constexpr double kFigarohHeldOut = 4.23e-3;

TEST_F(CliUrdf, TiagoTrainingSessionVerifiedOnTheNextOne) {
  const fs::path tiago = fs::path(POECAL_TEST_DATA_DIR) / "tiago";
  const fs::path data = tiago / "poecal";
  const RunResult c =
      poecal({"calibrate", "--robot", (tiago / "urdf/tiago_48_schunk.urdf").string(), "--tip-link",
              "wrist_ft_tool_link", "--calibration", (data / "qualisys_2021-11-30_static_postures_pose.csv").string(),
              "--verification", (data / "qualisys_2021-11-26_static_postures_pose.csv").string(), "--no-render",
              "--no-report", "--out", "out"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const nlohmann::json j = result("out");
  ASSERT_TRUE(j.contains("registration"));  // the mocap frame is 0.4 m from base_footprint
  EXPECT_GT(j["calibration"]["before_unregistered"]["position_m"]["rms"].get<double>(), 0.1);
  const double registered = j["verification"]["before"]["position_m"]["rms"].get<double>();
  const double calibrated = j["verification"]["after"]["position_m"]["rms"].get<double>();
  // tests/data/tiago/SOURCE.md: registration alone leaves 4.88 mm on this session (point T1)
  EXPECT_GT(registered, 4e-3);
  EXPECT_LT(registered, 6e-3);
  EXPECT_LT(calibrated, kFigarohHeldOut);
}

/// The angle of a rotation given as a unit quaternion [w, x, y, z].
double quaternion_angle(const nlohmann::json& q) { return 2 * std::acos(std::min(1.0, std::abs(q[0].get<double>()))); }

double norm3(const nlohmann::json& p) { return std::hypot(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()); }

TEST_F(CliUrdf, Ur10eWristCameraPosesRegisterAndCalibrate) {
  const fs::path ur10e = fs::path(POECAL_TEST_DATA_DIR) / "ur10e-camera";
  const fs::path poses = ur10e / "poecal/calibration_pose.csv";
  // The poses are of the wrist camera's colour optical frame, in a world frame
  // a few centimetres from the URDF's: registered first.
  const RunResult c =
      poecal({"calibrate", "--robot", (ur10e / "robot.urdf").string(), "--tip-link", "camera_color_optical_frame",
              "--calibration", poses.string(), "--register", "--no-render", "--no-report", "--out", "out"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const nlohmann::json j = result("out");
  EXPECT_EQ(j["robot"]["name"], "ur10e");
  EXPECT_TRUE(j["converged"].get<bool>());
  // every data row of the file, 23 as published (tests/data/ur10e-camera/SOURCE.md)
  std::ifstream in(poses);
  int rows = -1;  // the header
  for (std::string line; std::getline(in, line);) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 23);
  EXPECT_EQ(j["calibration"]["poses"].get<int>(), rows);
  // 6 revolute joints: 4 per joint and 6 for the tool, all identifiable from these poses
  EXPECT_EQ(j["parameter_count"].get<int>(), 30);
  EXPECT_EQ(j["identifiability"]["rank"].get<int>(), 30);

  // SOURCE.md's own fit of the two frames alone: the measurement base 7.0 cm and
  // 1.9 deg from the URDF's world, the measured frame 1.2 mm and 2.9 deg from the
  // camera's; 3.46 mm and 0.60 deg RMS left.
  constexpr double kDegree = std::numbers::pi / 180;
  const nlohmann::json& registration = j["registration"];
  EXPECT_NEAR(norm3(registration["base"]["position_m"]), 0.070, 0.005);
  EXPECT_NEAR(quaternion_angle(registration["base"]["quaternion_wxyz"]), 1.9 * kDegree, 0.5 * kDegree);
  EXPECT_LT(norm3(registration["tool"]["position_m"]), 2e-3);
  EXPECT_NEAR(quaternion_angle(registration["tool"]["quaternion_wxyz"]), 2.9 * kDegree, 0.5 * kDegree);
  EXPECT_GT(j["calibration"]["before_unregistered"]["position_m"]["rms"].get<double>(), 0.05);
  const nlohmann::json& before = j["calibration"]["before"];
  const nlohmann::json& after = j["calibration"]["after"];
  EXPECT_NEAR(before["position_m"]["rms"].get<double>(), 3.46e-3, 0.2e-3);
  EXPECT_NEAR(before["orientation_rad"]["rms"].get<double>(), 0.60 * kDegree, 0.1 * kDegree);
  // calibrated on the same poses: lower, though 138 equations for 30 parameters leave most of the noise
  EXPECT_LT(after["position_m"]["rms"].get<double>(), before["position_m"]["rms"].get<double>());
  EXPECT_LT(after["orientation_rad"]["rms"].get<double>(), before["orientation_rad"]["rms"].get<double>());
  EXPECT_GT(after["position_m"]["rms"].get<double>(), 1e-3);
}

}  // namespace
