// `poecal calibrate` on a measurement file as an instrument writes it (columns
// reversed, a time column in front, millimetres and degrees) gives the
// result.json of the canonical file; --strict-columns refuses the time column.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// Unit conversions change the inputs by an ulp or so; the solution moves
/// by that times the problem's conditioning, far below this.
constexpr double kRelative = 1e-9;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(line.substr(start, comma - start));
  fields.push_back(line.substr(start));
  return fields;
}

/// The canonical file (q1..q6, then t1x..t3z, SI) with its columns reversed, a
/// time column in front, lengths in mm and angles in degrees; with
/// `suffixes` the header says so ("q1[deg]", "t1x [mm]").
std::string instrument_file(const std::string& canonical, bool suffixes) {
  std::istringstream in(canonical);
  std::string line, out;
  std::vector<std::string> header;
  for (int row = 0; std::getline(in, line); ++row) {
    std::vector<std::string> fields = split(line);
    if (row == 0) header = fields;
    std::vector<std::string> written{row == 0 ? "time" : fmt::format("{}.5", row)};
    for (std::size_t i = fields.size(); i-- > 0;) {
      const bool joint = header[i][0] == 'q';
      if (row == 0) {
        written.push_back(fields[i] + (suffixes ? (joint ? "[deg]" : " [mm]") : ""));
        continue;
      }
      double v = 0;
      std::from_chars(fields[i].data(), fields[i].data() + fields[i].size(), v);
      written.push_back(fmt::format("{}", v * (joint ? 180 / std::numbers::pi : 1000)));
    }
    for (std::size_t i = 0; i < written.size(); ++i) out += (i ? "," : "") + written[i];
    out += '\n';
  }
  return out;
}

/// Every number of `actual` within kRelative of `expected`, every other value
/// equal; the files' names and units differ by design.
void expect_same_numbers(const nlohmann::json& expected, const nlohmann::json& actual, const std::string& at) {
  ASSERT_EQ(actual.type(), expected.type()) << at;
  if (expected.is_object()) {
    for (const auto& [key, value] : expected.items()) {
      if (key == "file" || key == "units") continue;
      ASSERT_TRUE(actual.contains(key)) << at << "/" << key;
      expect_same_numbers(value, actual[key], at + "/" + key);
    }
    EXPECT_EQ(actual.size(), expected.size()) << at;
  } else if (expected.is_array()) {
    ASSERT_EQ(actual.size(), expected.size()) << at;
    for (std::size_t i = 0; i < expected.size(); ++i)
      expect_same_numbers(expected[i], actual[i], fmt::format("{}/{}", at, i));
  } else if (expected.is_number_float()) {
    const double e = expected.get<double>(), a = actual.get<double>();
    EXPECT_LE(std::abs(a - e), kRelative * std::max(std::abs(e), 1e-6)) << at << ": " << e << " vs " << a;
  } else {
    EXPECT_EQ(actual, expected) << at;
  }
}

class CliColumns : public CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    for (const auto& [file, seed] : {std::pair{"cal.csv", "3"}, std::pair{"ver.csv", "4"}}) {
      const ProcessResult r = run_poecal(dir_, {"simulate", "--robot", "ur5", "--kind", "smr3", "--poses", "30",
                                                "--noise", "smr:0.00005", "--seed", seed, "--out", file});
      ASSERT_EQ(r.exit_code, 0) << describe(r);
    }
    write_text(path("cal_mm_deg.csv"), instrument_file(read_text(path("cal.csv")), false));
    write_text(path("ver_suffixed.csv"), instrument_file(read_text(path("ver.csv")), true));
  }

  ProcessResult calibrate(const std::string& calibration, const std::string& verification, const std::string& out,
                          const std::vector<std::string>& more = {}) const {
    std::vector<std::string> args{"calibrate",   "--robot",        "ur5",        "--calibration",
                                  calibration,   "--verification", verification, "--no-report",
                                  "--no-render", "--out",          out};
    args.insert(args.end(), more.begin(), more.end());
    return run_poecal(dir_, args);
  }
};

TEST_F(CliColumns, ShuffledMillimetreFileGivesTheCanonicalResult) {
  const ProcessResult canonical = calibrate("cal.csv", "ver.csv", "canonical");
  ASSERT_EQ(canonical.exit_code, 0) << describe(canonical);
  EXPECT_THAT(canonical.err, Not(HasSubstr("ignored column")));
  const ProcessResult shuffled =
      calibrate("cal_mm_deg.csv", "ver_suffixed.csv", "shuffled", {"--length-unit", "mm", "--angle-unit", "deg"});
  ASSERT_EQ(shuffled.exit_code, 0) << describe(shuffled);
  EXPECT_THAT(shuffled.err, HasSubstr("poecal: warning: cal_mm_deg.csv:1: ignored column 'time' (not a joint or smr3 "
                                      "column)"));
  EXPECT_THAT(shuffled.err, HasSubstr("poecal: warning: ver_suffixed.csv:1: ignored column 'time'"));

  const nlohmann::json a = read_json(path("canonical/result.json"));
  const nlohmann::json b = read_json(path("shuffled/result.json"));
  expect_same_numbers(a, b, "");
  const nlohmann::json si = {{"length", "m"}, {"angle", "rad"}};
  const nlohmann::json mm_deg = {{"length", "mm"}, {"angle", "deg"}};
  EXPECT_EQ(a["calibration"]["units"], si);
  EXPECT_EQ(a["verification"]["units"], si);
  EXPECT_EQ(b["calibration"]["units"], mm_deg);
  EXPECT_EQ(b["verification"]["units"], mm_deg);  // from its header's suffixes
}

TEST_F(CliColumns, StrictColumnsRefusesTheTimeColumn) {
  const ProcessResult r = calibrate("cal_mm_deg.csv", "ver.csv", "strict",
                                    {"--length-unit", "mm", "--angle-unit", "deg", "--strict-columns"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);  // bad input (docs/getting-started.md, Exit codes)
  EXPECT_THAT(r.err, HasSubstr("cal_mm_deg.csv:1: column 'time': header: not a joint or smr3 column, and "
                               "--strict-columns makes other columns an error"));
  EXPECT_FALSE(std::filesystem::exists(path("strict")));
}

TEST_F(CliColumns, AnUnknownUnitOptionIsAUsageError) {
  const ProcessResult r = calibrate("cal.csv", "ver.csv", "out", {"--length-unit", "cm"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--length-unit"));
}

}  // namespace
}  // namespace poecal::test
