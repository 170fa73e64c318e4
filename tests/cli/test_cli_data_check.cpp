// `poecal calibrate` on files with the classic mistakes: exit 3 with the
// mistake and its fix named, and no output; with the fix, exit 0.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <numbers>
#include <sstream>
#include <string>

namespace poecal::test {
namespace {

using ::testing::HasSubstr;

/// The file with every value of the columns up to `joints` times `factor`.
std::string scaled_joints(const std::string& csv, int joints, double factor) {
  std::istringstream in(csv);
  std::string line, out;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row > 0) {
      std::string written;
      std::size_t start = 0;
      for (int column = 0;; ++column) {
        const std::size_t comma = line.find(',', start);
        std::string field = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (column < joints) {
          double v = 0;
          std::from_chars(field.data(), field.data() + field.size(), v);
          field = fmt::format("{}", v * factor);
        }
        written += (column ? "," : "") + field;
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      line = written;
    }
    out += line + "\n";
  }
  return out;
}

class CliDataCheck : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    const ProcessResult r = run_poecal(dir_, {"simulate", "--robot", "ur5", "--poses", "30", "--noise",
                                              "gauss:0.0001,0.0005", "--out", "cal.csv"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }

  ProcessResult calibrate(const std::string& file, const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> args{"calibrate", "--robot", "ur5", "--calibration", file, "--no-render", "--out", out};
    args.insert(args.end(), more.begin(), more.end());
    return run_poecal(dir_, args);
  }
};

// The values written scalar first under a header that says scalar last, as
// when a tracker's export is relabelled by hand.
TEST_F(CliDataCheck, AQuaternionInTheOtherOrderIsNamed) {
  std::string text = read_text(path("cal.csv"));
  const std::string canonical = "x,y,z,qw,qx,qy,qz";
  ASSERT_NE(text.find(canonical), std::string::npos);
  text.replace(text.find(canonical), canonical.size(), "x,y,z,qx,qy,qz,qw");
  write_text(path("relabelled.csv"), text);
  const ProcessResult r = calibrate("relabelled.csv", "out");
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("relabelled.csv: "));
  EXPECT_THAT(r.err, HasSubstr("read with the quaternion's scalar first (the columns named qx,qy,qz,qw holding "
                               "qw,qx,qy,qz) they would be"));
  EXPECT_THAT(r.err, HasSubstr("rename the header's quaternion columns"));
  EXPECT_FALSE(std::filesystem::exists(path("out")));
  EXPECT_EQ(calibrate("cal.csv", "fixed").exit_code, 0);
}

TEST_F(CliDataCheck, DegreesAreNamedAndTheOptionFixesThem) {
  write_text(path("deg.csv"), scaled_joints(read_text(path("cal.csv")), 6, 180 / std::numbers::pi));
  const ProcessResult r = calibrate("deg.csv", "out");
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("read with the revolute joints in degrees they would be"));
  EXPECT_THAT(r.err, HasSubstr("give --angle-unit deg"));
  EXPECT_FALSE(std::filesystem::exists(path("out")));
  const ProcessResult fixed = calibrate("deg.csv", "fixed", {"--angle-unit", "deg"});
  EXPECT_EQ(fixed.exit_code, 0) << describe(fixed);
}

TEST_F(CliDataCheck, ANegatedJointIsNamed) {
  // q3 negated: a sign convention that differs between controller and model.
  const std::string first_three = scaled_joints(read_text(path("cal.csv")), 3, -1);
  write_text(path("q3.csv"), scaled_joints(first_three, 2, -1));
  const ProcessResult r = calibrate("q3.csv", "out");
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("read with q3 negated they would be"));
  EXPECT_THAT(r.err, HasSubstr("negate column q3, or reverse joint 3's axis in the model"));
}

}  // namespace
}  // namespace poecal::test
