// calibrate --cross-validate K [--cv-seed S] end to end: a fold count outside
// 2..poses is a usage error (exit 2) naming the option; a run writes the
// cross_validation key with its seed, prints a line and puts one on the
// report's summary; without the option the key is absent.
#include "cli_support.hpp"
#include "pdf_text.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace poecal::test {
namespace cli_cross_validation_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CliCrossValidation : public CliFolder {
 protected:
  /// 20 noisy ur5 poses in cal.csv.
  void SetUp() override {
    CliFolder::SetUp();
    const ProcessResult r = run_poecal(dir_, {"simulate", "--robot", "ur5", "--kind", "pose", "--poses", "20",
                                              "--noise", "gauss:0.0001,0.001", "--seed", "3", "--out", "cal.csv"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }

  ProcessResult calibrate(const std::vector<std::string>& extra, const std::string& out) const {
    std::vector<std::string> args{"calibrate", "--robot",     "ur5",   "--calibration",
                                  "cal.csv",   "--no-render", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_poecal(dir_, args);
  }
};

TEST_F(CliCrossValidation, AFoldCountOutsideTwoToThePosesIsAUsageError) {
  for (const char* folds : {"1", "21", "0"}) {
    const ProcessResult r = calibrate({"--cross-validate", folds, "--no-report"}, "out");
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("--cross-validate")) << folds;
    EXPECT_FALSE(fs::exists(path("out"))) << folds;
  }
  const ProcessResult seed_alone = calibrate({"--cv-seed", "4", "--no-report"}, "out");
  EXPECT_EQ(seed_alone.exit_code, 2) << describe(seed_alone);
  EXPECT_THAT(seed_alone.err, HasSubstr("--cross-validate"));
}

TEST_F(CliCrossValidation, ARunWritesTheKeyWithItsSeedAndShowsIt) {
  const ProcessResult r = calibrate({"--cross-validate", "4", "--cv-seed", "7"}, "cv");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.out, HasSubstr("cross-validation (4 folds, seed 7): held-out "));
  const nlohmann::json j = read_json(path("cv/result.json"));
  ASSERT_TRUE(j.contains("cross_validation")) << j.dump();
  const nlohmann::json& cv = j["cross_validation"];
  EXPECT_EQ(cv["folds"], 4);
  EXPECT_EQ(cv["seed"], 7);
  EXPECT_EQ(cv["poses"], 20);
  ASSERT_EQ(cv["variants"].size(), 1u);
  const nlohmann::json& v = cv["variants"][0];
  EXPECT_EQ(v["label"], "ml");
  EXPECT_EQ(v["failed_folds"], 0);
  ASSERT_EQ(v["fold_position_rms_m"].size(), 4u);
  // Held out, the noise is not fitted: above the calibration set's own residuals.
  EXPECT_GT(v["position_rms_m"].get<double>(), j["calibration"]["after"]["position_m"]["rms"].get<double>());
  EXPECT_GT(v["orientation_rms_rad"].get<double>(), 0.0);
  EXPECT_THAT(pdf_text(path("cv/report.pdf")), HasSubstr("Cross-validation (4 folds, seed 7): held-out"));

  // The default seed is recorded too, and the same seed gives the same numbers.
  const ProcessResult d = calibrate({"--cross-validate", "4", "--no-report"}, "default");
  ASSERT_EQ(d.exit_code, 0) << describe(d);
  const nlohmann::json dj = read_json(path("default/result.json"));
  EXPECT_EQ(dj["cross_validation"]["seed"], 1);
  const ProcessResult again = calibrate({"--cross-validate", "4", "--cv-seed", "1", "--no-report"}, "again");
  ASSERT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_EQ(read_json(path("again/result.json"))["cross_validation"], dj["cross_validation"]);
  EXPECT_NE(dj["cross_validation"]["variants"][0]["fold_position_rms_m"], v["fold_position_rms_m"]);
}

TEST_F(CliCrossValidation, WithoutTheOptionTheKeyIsAbsent) {
  const ProcessResult r = calibrate({"--no-report"}, "plain");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_FALSE(read_json(path("plain/result.json")).contains("cross_validation"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("cross-validation")));
}

}  // namespace cli_cross_validation_test
}  // namespace poecal::test
