// `poecal export --into` and `--format ur-kinematics` as a user runs them: a
// simulated UR5 calibrated from its real URDF, written into that URDF, which
// then is the actual robot; and the refusals.
#include "cli_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CliExport : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    fs::copy_file(fs::path(POECAL_TEST_DATA_DIR) / "ur/ur_description/urdf/ur5_robot.urdf", path("ur5.urdf"));
    for (const auto& [file, seed] : {std::pair{"cal.csv", "1"}, std::pair{"ver.csv", "2"}}) {
      const ProcessResult s = run("simulate", {"--poses", "40", "--seed", seed, "--actual-seed", "4", "--out", file});
      ASSERT_EQ(s.exit_code, 0) << describe(s);
    }
    const ProcessResult c =
        run("calibrate", {"--calibration", "cal.csv", "--no-render", "--no-report", "--out", "out"});
    ASSERT_EQ(c.exit_code, 0) << describe(c);
  }

  /// `poecal COMMAND --robot ur5.urdf --tip-link tool0 ARGS...`.
  ProcessResult run(const std::string& command, std::vector<std::string> args, const std::string& robot = "ur5.urdf") {
    args.insert(args.begin(), {command, "--robot", robot, "--tip-link", "tool0"});
    return run_poecal(dir_, args);
  }
};

TEST_F(CliExport, CalibrationWrittenIntoTheUrdfIsTheActualRobot) {
  const ProcessResult e = run_poecal(dir_, {"export", "--model", "out/calibrated.json", "--format", "urdf", "--into",
                                            "ur5.urdf", "--out", "cal.urdf"});
  ASSERT_EQ(e.exit_code, 0) << describe(e);
  EXPECT_THAT(e.out, HasSubstr("changed the joints shoulder_pan_joint, shoulder_lift_joint"));
  EXPECT_THAT(e.out, HasSubstr("kept 3 joints, each with its transform"));
  // Noise-free data of the actual robot: the written URDF explains them before any calibration.
  const ProcessResult again =
      run("calibrate", {"--calibration", "ver.csv", "--no-render", "--no-report", "--out", "again"}, "cal.urdf");
  ASSERT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_LT(read_json(path("again/result.json"))["calibration"]["before"]["position_m"]["rms"].get<double>(), 1e-9);
}

TEST_F(CliExport, UrKinematicsFileWithItsTcp) {
  const ProcessResult e = run_poecal(dir_, {"export", "--model", "out/calibrated.json", "--format", "ur-kinematics",
                                            "--into", "ur5.urdf", "--out", "kinematics.yaml"});
  ASSERT_EQ(e.exit_code, 0) << describe(e);
  EXPECT_THAT(e.err, HasSubstr("not a URDF of UR's current description"));  // the test data's URDF is the older one
  EXPECT_THAT(e.out, HasSubstr("the TCP to set in the controller"));
  const std::string yaml = read_text(path("kinematics.yaml"));
  EXPECT_THAT(yaml, HasSubstr("kinematics:\n  shoulder:\n    x: "));
  EXPECT_THAT(yaml, testing::ContainsRegex("  hash: poecal_[0-9a-f]{16}\n$"));
}

TEST_F(CliExport, Refusals) {
  const Snapshot before = snapshot(dir_);
  const auto expect = [&](const std::vector<std::string>& args, int code, const std::string& message) {
    std::vector<std::string> all{"export"};
    all.insert(all.end(), args.begin(), args.end());
    const ProcessResult r = run_poecal(dir_, all);
    EXPECT_EQ(r.exit_code, code) << describe(r);
    EXPECT_THAT(r.err, HasSubstr(message));
  };
  expect({"--model", "out/calibrated.json", "--format", "urdf", "--into", "ur5.urdf", "--out", "ur5.urdf"}, 2, "--out");
  expect({"--model", "out/calibrated.json", "--format", "ur-kinematics", "--out", "k.yaml"}, 2,
         "--format ur-kinematics needs --into ROBOT.urdf");
  expect({"--model", "out/calibrated.json", "--format", "dh", "--into", "ur5.urdf", "--out", "k.json"}, 2,
         "--into is for --format urdf and ur-kinematics");
  expect({"--robot", "ur5", "--format", "urdf", "--into", "ur5.urdf", "--out", "k.urdf"}, 3,
         "the model was not read from a URDF");
  expect({"--robot", "scara", "--format", "ur-kinematics", "--into", "ur5.urdf", "--out", "k.yaml"}, 3,
         "ur-kinematics is for a UR arm read from its URDF");
  EXPECT_UNCHANGED(dir_, before, "a refused export writes nothing");
}

TEST_F(CliExport, BuiltinRobotsUrdfNamesItsMeshFiles) {
  ASSERT_EQ(run_poecal(dir_, {"export", "--robot", "ur5", "--format", "urdf", "--out", "builtin.urdf"}).exit_code, 0);
  EXPECT_THAT(read_text(path("builtin.urdf")), testing::Not(HasSubstr("assets://")));
  const ProcessResult r =
      run_poecal(dir_, {"render", "--robot", "builtin.urdf", "--allow-any-path", "--out", "builtin.png"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, testing::Not(HasSubstr("drawn without it")));
}

}  // namespace
}  // namespace poecal::test
