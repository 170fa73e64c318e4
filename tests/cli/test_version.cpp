// `poecal --version`: the version and commit, one line per library with the
// version this test was compiled against where it can know it, and the
// folder the meshes are read from.
#include "cli_support.hpp"

#include <Eigen/Core>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

namespace poecal::test {
namespace {

using ::testing::MatchesRegex;

/// "name   value" lines after the first, by name.
std::map<std::string, std::string> version_lines(const std::string& out) {
  std::map<std::string, std::string> lines;
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    lines[line.substr(0, space)] = line.substr(line.find_first_not_of(' ', space));
  }
  return lines;
}

class Version : public CliFolder {};

TEST_F(Version, NamesTheVersionTheCommitAndEveryLibrary) {
  const ProcessResult r = run_poecal(dir_, {"--version"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out.substr(0, r.out.find('\n')), MatchesRegex(R"(poecal [0-9]+\.[0-9]+\.[0-9]+ \(commit .+\))"));
  const std::map<std::string, std::string> lines = version_lines(r.out);
  for (const char* name : {"Eigen", "fmt", "urdfdom", "nlohmann_json", "assimp", "OSMesa", "cairo", "pango", "assets"})
    EXPECT_TRUE(lines.contains(name) && !lines.at(name).empty()) << name << " missing:\n" << r.out;
  EXPECT_EQ(lines.at("Eigen"), fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION));
  EXPECT_THAT(lines.at("OSMesa"), ::testing::HasSubstr("Mesa"));
  EXPECT_TRUE(std::filesystem::is_directory(std::filesystem::path(lines.at("assets")) / "meshes")) << r.out;
}

TEST_F(Version, AssetsFolderFollowsTheEnvironment) {
  const ProcessResult r = run_poecal(dir_, {"--version"}, {"POECAL_ASSETS_DIR=" + dir_.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(version_lines(r.out).at("assets"), dir_.string());
}

TEST_F(Version, IsATopLevelOption) {
  const ProcessResult r = run_poecal(dir_, {"demo", "--version"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
}

}  // namespace
}  // namespace poecal::test
