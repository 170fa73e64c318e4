// `--allow-any-path`: a URDF's meshes outside the package path and the URDF's
// folder ("../", absolute, a symbolic link, file://) are refused with a warning
// on every command that takes --robot, and read with the flag.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kSecret = "solid secret\nendsolid secret\n";

/// Two revolute joints; l1's meshes: one in the package path, four escapes.
std::string urdf(const fs::path& outside) {
  std::string visuals;
  for (const std::string& m :
       {std::string("package://alpha/a.stl"), std::string("../../outside/s.stl"), (outside / "s.stl").string(),
        std::string("escape/s.stl"), "file://" + (outside / "s.stl").string()})
    visuals += "<visual><geometry><mesh filename=\"" + m + "\"/></geometry></visual>";
  return fmt::format(R"(<robot name="two"><link name="base"/><link name="l1">{}</link><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint></robot>)",
                     visuals);
}

class CliUrdfPaths : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    for (const char* dir : {"pkgs/alpha", "outside", "robot/urdf"}) fs::create_directories(path(dir));
    write_text(path("pkgs/alpha/a.stl"), kSecret);
    write_text(path("outside/s.stl"), kSecret);
    fs::create_directory_symlink(path("outside"), path("robot/urdf/escape"));
    write_text(path("robot/urdf/r.urdf"), urdf(path("outside")));
  }

  ProcessResult simulate(std::vector<std::string> extra) const {
    std::vector<std::string> args = {
        "simulate", "--robot", "robot/urdf/r.urdf", "--package-path", "pkgs", "--poses", "5", "--out", "s.csv"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_poecal(dir_, args);
  }
};

TEST_F(CliUrdfPaths, EscapingMeshesAreRefusedWithAWarning) {
  const ProcessResult r = simulate({});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string refused = (fs::canonical(path("outside")) / "s.stl").string() +
                              " is outside the package path and the URDF's folder (--allow-any-path reads it); "
                              "the link is drawn without it";
  for (const std::string& mesh : {std::string("../../outside/s.stl"), path("outside/s.stl").string(),
                                  std::string("escape/s.stl"), "file://" + path("outside/s.stl").string()})
    EXPECT_THAT(r.err,
                HasSubstr("poecal: warning: robot/urdf/r.urdf: link 'l1': mesh '" + mesh + "' is refused: " + refused));
  EXPECT_THAT(r.err, Not(HasSubstr("package://alpha")));  // inside the package path
}

TEST_F(CliUrdfPaths, AllowAnyPathReadsThem) {
  const ProcessResult r = simulate({"--allow-any-path"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, Not(HasSubstr("warning")));
  // the model keeps all five: export writes them into the URDF it makes
  const ProcessResult e = run_poecal(dir_, {"export", "--robot", "robot/urdf/r.urdf", "--package-path", "pkgs",
                                            "--allow-any-path", "--format", "urdf", "--out", "two.urdf"});
  ASSERT_EQ(e.exit_code, 0) << describe(e);
  const std::string text = read_text(path("two.urdf"));
  std::size_t meshes = 0;
  for (std::size_t at = text.find("<mesh "); at != std::string::npos; at = text.find("<mesh ", at + 1)) ++meshes;
  EXPECT_EQ(meshes, 5u);
}

TEST_F(CliUrdfPaths, EveryRobotCommandTakesIt) {
  for (const char* command : {"calibrate", "simulate", "render", "demo", "export", "plan", "compensate", "compare"}) {
    const ProcessResult r = run_poecal(dir_, {command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_THAT(r.out, HasSubstr("--allow-any-path")) << command;
  }
  const ProcessResult p =
      run_poecal(dir_, {"plan", "--robot", "robot/urdf/r.urdf", "--package-path", "pkgs", "--allow-any-path",
                        "--candidates", "40", "--select", "4", "--kind", "point", "--out", "plan.csv"});
  EXPECT_EQ(p.exit_code, 0) << describe(p);
  EXPECT_THAT(p.err, Not(HasSubstr("warning")));
  const ProcessResult refused = run_poecal(dir_, {"plan", "--robot", "ur5", "--allow-any-path", "--out", "plan.csv"});
  EXPECT_EQ(refused.exit_code, 3) << describe(refused);
  EXPECT_THAT(refused.err, HasSubstr("--allow-any-path, --joint and --geometry apply to URDF robots, not to 'ur5'"));
}

}  // namespace
}  // namespace poecal::test
