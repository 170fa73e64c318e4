// Single-file outputs (export, plan, compensate, render, simulate) refuse to
// replace a file the same run reads, however it is spelled, and replace any
// other existing file whole.
#include "cli_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CliInputs : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    ASSERT_EQ(run({"simulate", "--robot", "ur5", "--poses", "6", "--out", "cal.csv", "--write-actual", "actual.json"}),
              0);
    ASSERT_EQ(run({"export", "--robot", "ur5", "--format", "poe", "--out", "ur5.json"}), 0);
  }

  int run(const std::vector<std::string>& args) const { return run_poecal(dir_, args).exit_code; }

  /// The command exits 2 naming both options, and the input is as it was.
  void expect_refused(const std::vector<std::string>& args, const std::string& input,
                      const std::string& message) const {
    const std::string before = read_text(path(input));
    const ProcessResult r = run_poecal(dir_, args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr(message)) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("poecal does not overwrite what it reads or writes in the same run"));
    EXPECT_EQ(read_text(path(input)), before);
  }
};

TEST_F(CliInputs, EachSingleFileCommandRefusesToOverwriteItsInput) {
  expect_refused({"export", "--robot", "ur5.json", "--format", "dh", "--out", "ur5.json"}, "ur5.json",
                 "--out 'ur5.json' is the file of --robot 'ur5.json'");
  expect_refused({"simulate", "--robot", "ur5.json", "--poses", "3", "--out", "./ur5.json"}, "ur5.json",
                 "--out './ur5.json' is the file of --robot 'ur5.json'");
  expect_refused({"simulate", "--robot", "ur5", "--poses", "3", "--out", "x.csv", "--write-actual", "sub/../x.csv"},
                 "cal.csv", "--out 'x.csv' is the file of --write-actual 'sub/../x.csv'");
  fs::create_symlink("cal.csv", path("alias.csv"));
  expect_refused({"compensate", "--robot", "ur5", "--model", "actual.json", "--targets", "cal.csv", "--out",
                  "alias.csv"},
                 "cal.csv", "--out 'alias.csv' is the file of --targets 'cal.csv'");
  expect_refused({"plan", "--robot", "ur5", "--limits", "cal.csv", "--out", "cal.csv"}, "cal.csv",
                 "--out 'cal.csv' is the file of --limits 'cal.csv'");
  expect_refused({"render", "--robot", "ur5", "--actual", "actual.json", "--out", "actual.json"}, "actual.json",
                 "--out 'actual.json' is the file of --actual 'actual.json'");
}

TEST_F(CliInputs, AnExistingOutputThatIsNoInputIsReplacedWhole) {
  const std::string first = read_text(path("cal.csv"));
  ASSERT_EQ(run({"simulate", "--robot", "ur5", "--poses", "3", "--seed", "9", "--out", "cal.csv"}), 0);
  const std::string second = read_text(path("cal.csv"));
  EXPECT_NE(second, first);
  EXPECT_EQ(std::count(second.begin(), second.end(), '\n'), 4);  // header + 3 rows, nothing of the 6 left
}

}  // namespace
}  // namespace poecal::test
