// Compliance from the command line (docs/compliance.md): an elastic robot
// simulated with --compliance-values calibrates back to its k, the TIAGo's
// held-out sessions improve as the geometric model cannot, and bad values are
// usage or input errors naming the option.
#include "cli_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace poecal::test {
namespace cli_compliance_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kUsage = 2;
constexpr int kBadInput = 3;

class CliCompliance : public CliFolder {
 protected:
  ProcessResult run(const std::vector<std::string>& args) const { return run_poecal(dir_, args); }
  void run_ok(const std::vector<std::string>& args) const {
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
};

TEST_F(CliCompliance, AnElasticUr5CalibratesBackToItsCompliances) {
  run_ok({"simulate", "--robot", "ur5", "--poses", "60", "--seed", "2", "--noise", "none", "--compliance-values",
          "0,2e-4,3e-4,1e-3,1.5e-3,0", "--out", "cal.csv", "--write-actual", "actual.json"});
  const nlohmann::json actual = read_json(path("actual.json"));
  ASSERT_TRUE(actual.contains("compliance"));
  EXPECT_EQ(actual["masses"].size(), 6u);
  run_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--compliance", "--out", "out", "--no-report",
          "--no-render"});
  const nlohmann::json r = read_json(path("out/result.json"));
  EXPECT_LT(r["calibration"]["after"]["position_m"]["rms"].get<double>(), 1e-9);
  const nlohmann::json& c = r["compliance"];
  EXPECT_EQ(c["left_out"], nlohmann::json::array({1, 6}));  // a vertical axis; a centre on the last axis
  ASSERT_EQ(c["joints"].size(), 4u);
  const std::vector<double> truth{0, 2e-4, 3e-4, 1e-3, 1.5e-3, 0};
  for (const nlohmann::json& j : c["joints"]) {
    const double k = truth[j["joint"].get<std::size_t>() - 1];
    EXPECT_NEAR(j["k"].get<double>() / k, 1.0, 1e-9) << j.dump();
    EXPECT_EQ(j["unit"], "rad/Nm");
  }
  const nlohmann::json calibrated = read_json(path("out/calibrated.json"));
  EXPECT_NEAR(calibrated["compliance"]["k"][2].get<double>(), 3e-4, 1e-12);
  // The geometric model leaves the deflections.
  run_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "rigid", "--no-report", "--no-render"});
  EXPECT_GT(read_json(path("rigid/result.json"))["calibration"]["after"]["position_m"]["rms"].get<double>(), 1e-5);
}

/// The deflection depends on the pose reached: compensate iterates on the
/// elastic model, and fk of its joints reaches the targets.
TEST_F(CliCompliance, CompensateAndExportKeepTheDeflection) {
  run_ok({"simulate", "--robot", "ur5", "--poses", "20", "--seed", "2", "--noise", "none", "--compliance-values",
          "0,2e-3,3e-3,1e-3,1.5e-3,0", "--out", "targets.csv", "--write-actual", "actual.json"});
  // the poses alone, so that the nominal inverse solution seeds the search, not the joints that made them
  std::istringstream rows(read_text(path("targets.csv")));
  std::string poses;
  for (std::string line; std::getline(rows, line);) {
    std::size_t at = 0;
    for (int comma = 0; comma < 6; ++comma) at = line.find(',', at) + 1;
    poses += line.substr(at) + "\n";
  }
  write_text(path("poses.csv"), poses);
  run_ok({"compensate", "--robot", "ur5", "--model", "actual.json", "--targets", "poses.csv", "--out", "q.csv"});
  run_ok({"fk", "--robot", "actual.json", "--joints", "q.csv", "--out", "reached.csv"});
  const auto positions = [&](const std::string& file) {
    std::vector<std::array<double, 3>> p;
    std::istringstream in(read_text(path(file)));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::istringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
      p.push_back({v[6], v[7], v[8]});  // q1..q6 first
    }
    return p;
  };
  const auto wanted = positions("targets.csv"), reached = positions("reached.csv");
  ASSERT_EQ(wanted.size(), reached.size());
  for (std::size_t k = 0; k < wanted.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(reached[k][i], wanted[k][i], 1e-9) << "target " << k + 1;

  const ProcessResult r = run({"export", "--robot", "actual.json", "--format", "urdf", "--out", "actual.urdf"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("actual.elastic.json"));
  EXPECT_TRUE(read_json(path("actual.elastic.json")).contains("compliance"));
}

TEST_F(CliCompliance, TheTiagosHeldOutSessionImproves) {
  const fs::path tiago = fs::path(POECAL_TEST_DATA_DIR) / "tiago";
  const fs::path data = tiago / "poecal";
  std::vector<std::string> args{"calibrate",
                                "--robot",
                                (tiago / "urdf/tiago_48_schunk.urdf").string(),
                                "--tip-link",
                                "wrist_ft_tool_link",
                                "--calibration",
                                (data / "qualisys_2021-11-30_static_postures_pose.csv").string(),
                                "--verification",
                                (data / "qualisys_2021-11-26_static_postures_pose.csv").string(),
                                "--no-render",
                                "--no-report"};
  std::vector<std::string> rigid = args, elastic = args;
  rigid.insert(rigid.end(), {"--out", "rigid"});
  elastic.insert(elastic.end(), {"--compliance", "--cross-validate", "5", "--out", "elastic"});
  run_ok(rigid);
  run_ok(elastic);
  const auto held_out = [&](const std::string& out) {
    return read_json(path(out + "/result.json"))["verification"]["after"]["position_m"]["rms"].get<double>();
  };
  // measured: 3.31 mm geometric, 2.80 mm with compliance (docs/compliance.md)
  EXPECT_LT(held_out("elastic"), 0.9 * held_out("rigid"));
  const nlohmann::json c = read_json(path("elastic/result.json"))["compliance"];
  EXPECT_EQ(c["left_out"], nlohmann::json::array({1, 2}));  // the torso lift carries a constant load, arm_1 none
  EXPECT_EQ(c["joints"][0]["name"], "arm_2_joint");
  // The training session alone says so too: 2.56 mm held out against 4.07 (docs/compliance.md).
  const nlohmann::json cv = read_json(path("elastic/result.json"))["cross_validation"]["variants"];
  ASSERT_EQ(cv.size(), 2u);
  EXPECT_EQ(cv[0]["label"], "ml + compliance");
  EXPECT_EQ(cv[1]["label"], "ml geometric");
  EXPECT_LT(cv[0]["position_rms_m"].get<double>(), 0.8 * cv[1]["position_rms_m"].get<double>());
}

TEST_F(CliCompliance, BadValuesAreNamed) {
  run_ok({"simulate", "--robot", "ur5", "--poses", "30", "--out", "cal.csv"});
  ProcessResult r = run({"simulate", "--robot", "ur5", "--compliance-values", "1,2", "--out", "x.csv"});
  EXPECT_EQ(r.exit_code, kUsage) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--compliance-values"));
  r = run({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--gravity", "0,0", "--compliance"});
  EXPECT_EQ(r.exit_code, kUsage) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--gravity"));
  r = run({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--payload", "-1", "--compliance"});
  EXPECT_EQ(r.exit_code, kUsage) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--payload"));
  r = run({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--compliance-joints", "elbow"});
  EXPECT_EQ(r.exit_code, kBadInput) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("no joint 'elbow'"));
  r = run({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--compliance", "--out", "k"});
  EXPECT_EQ(r.exit_code, kBadInput) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("no masses"));
  EXPECT_FALSE(fs::exists(path("k")));
  r = run({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--compliance", "--method", "dh"});
  EXPECT_EQ(r.exit_code, kUsage) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("geometry only"));
}

}  // namespace cli_compliance_test
}  // namespace poecal::test
