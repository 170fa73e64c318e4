// Numerical guards end to end: errors that overflow stop the run with exit
// code 4 and a message (never NaN in result.json), and joint values far
// outside the limits are warned about by row.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;

class Guards : public CliFolder {
 protected:
  /// A noise-free ur5 pose file of 20 poses, as text.
  std::string simulated() const {
    const ProcessResult r = run_poecal(dir_, {"simulate", "--robot", "ur5", "--poses", "20", "--out", "cal.csv"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return read_text(path("cal.csv"));
  }
  /// `csv` with field `column` (0-based) of line `line` (1-based) replaced.
  static std::string with_field(const std::string& csv, std::size_t line, std::size_t column, const std::string& v) {
    std::size_t begin = 0;
    for (std::size_t n = 1; n < line; ++n) begin = csv.find('\n', begin) + 1;
    for (std::size_t c = 0; c < column; ++c) begin = csv.find(',', begin) + 1;
    const std::size_t end = csv.find_first_of(",\n", begin);
    return csv.substr(0, begin) + v + csv.substr(end);
  }
};

TEST_F(Guards, OverflowingErrorsStopWithExitCodeFour) {
  write_text(path("cal.csv"), with_field(simulated(), 7, 6, "1e200"));  // x of line 7: its square overflows
  const ProcessResult r =
      run_poecal(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--no-report", "--out", "out"});
  EXPECT_EQ(r.exit_code, 4) << describe(r);
  EXPECT_NE(r.err.find("cal.csv: the identification diverged: the errors at iteration 0 are not finite"),
            std::string::npos)
      << describe(r);
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Guards, JointValuesFarOutsideTheLimitsAreWarnedByRow) {
  write_text(path("cal.csv"), with_field(simulated(), 4, 2, "170"));  // q3 of line 4 in degrees
  const ProcessResult r = run_poecal(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--no-report",
                                            "--no-render", "--out", "out"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("poecal: warning: cal.csv:4: column 'q3': 170 is far outside the limits [-3.141592653589793, "
                       "3.141592653589793] of joint 3 of 'ur5'"),
            std::string::npos)
      << describe(r);
}

}  // namespace
}  // namespace poecal::test
