// figures/error_field.png end to end: demo writes it, result.json lists it
// and holds its data, the report's renders page shows it, and `render
// --result --error-field` redraws the same bytes from the folder alone; a
// result.json from before the figure is an input error (exit 3) naming the key.
// With --error-arrows the same, and result.json holds the error vectors.
#include "cli_support.hpp"
#include "pdf_text.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CliErrorField : public CliFolder {};

TEST_F(CliErrorField, DemoWritesListsAndReportsTheFigureAndRenderRedrawsIt) {
  const ProcessResult demo = run_poecal(dir_, {"demo", "--out", "D"});
  ASSERT_EQ(demo.exit_code, 0) << describe(demo);
  ASSERT_TRUE(fs::is_regular_file(path("D/figures/error_field.png")));
  const std::string written = read_text(path("D/figures/error_field.png"));
  EXPECT_NE(written.find("tEXtDescription"), std::string::npos);

  const nlohmann::json j = read_json(path("D/result.json"));
  bool listed = false;
  for (const auto& r : j["renders"])
    if (r["file"] == "figures/error_field.png") listed = r["title"] == "Error field";
  EXPECT_TRUE(listed) << j["renders"].dump();
  for (const auto& [set, poses] : {std::pair{"calibration", 30u}, std::pair{"verification", 20u}}) {
    const auto& positions = j[set]["per_pose"]["measured_position_m"];
    ASSERT_EQ(positions.size(), poses) << set;
    EXPECT_EQ(positions[0].size(), 3u);
    EXPECT_EQ(j[set]["representative_pose"]["joints"].size(), 6u);
  }
  // the renders page (the last) shows the figure's title
  const std::string text = pdf_text(path("D/report.pdf"));
  EXPECT_THAT(text.substr(text.rfind("Renders")), HasSubstr("Error field"));

  const ProcessResult r =
      run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--out", "again.png"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(read_text(path("again.png")) == written) << "render --result draws other bytes than calibrate";
}

TEST_F(CliErrorField, AnOlderResultNamesTheMissingKey) {
  const ProcessResult demo = run_poecal(dir_, {"demo", "--out", "D", "--no-report", "--no-render"});
  ASSERT_EQ(demo.exit_code, 0) << describe(demo);
  nlohmann::json j = read_json(path("D/result.json"));
  j["calibration"]["per_pose"].erase("measured_position_m");
  j["verification"]["per_pose"].erase("measured_position_m");
  write_text(path("D/result.json"), j.dump(2));
  const ProcessResult r = run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--out", "E.png"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("measured_position_m"));
  EXPECT_FALSE(fs::exists(path("E.png")));
}

TEST_F(CliErrorField, ArrowsAreRedrawnByRenderAndRecordTheVectors) {
  const ProcessResult demo = run_poecal(dir_, {"demo", "--out", "D", "--no-report", "--error-arrows", "auto"});
  ASSERT_EQ(demo.exit_code, 0) << describe(demo);
  const std::string written = read_text(path("D/figures/error_field.png"));
  EXPECT_NE(written.find("tEXtMagnification"), std::string::npos);
  const nlohmann::json j = read_json(path("D/result.json"));
  for (const char* set : {"calibration", "verification"})
    for (const char* when : {"before", "after"}) {
      const auto& errors = j[set]["per_pose"][when];
      ASSERT_EQ(errors["position_vector_m"].size(), errors["position_m"].size()) << set << " " << when;
      const auto& v = errors["position_vector_m"][0];
      const double norm = std::sqrt(v[0].get<double>() * v[0].get<double>() + v[1].get<double>() * v[1].get<double>() +
                                    v[2].get<double>() * v[2].get<double>());
      EXPECT_NEAR(norm, errors["position_m"][0].get<double>(), 1e-12) << set << " " << when;
    }
  for (const auto& r : j["renders"])
    if (r["file"] == "figures/error_field.png") {
      EXPECT_GT(r["magnification"].get<double>(), 1);
    }

  const ProcessResult r = run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--error-arrows",
                                            "auto", "--out", "again.png"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(read_text(path("again.png")) == written) << "render --result draws other bytes than calibrate";
  const ProcessResult plain =
      run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--out", "plain.png"});
  ASSERT_EQ(plain.exit_code, 0) << describe(plain);
  EXPECT_FALSE(read_text(path("plain.png")) == written);  // without the option: no arrows
}

TEST_F(CliErrorField, ArrowsFromAnOlderResultNameTheMissingKey) {
  const ProcessResult demo = run_poecal(dir_, {"demo", "--out", "D", "--no-report", "--no-render"});
  ASSERT_EQ(demo.exit_code, 0) << describe(demo);
  nlohmann::json j = read_json(path("D/result.json"));
  for (const char* set : {"calibration", "verification"})
    for (const char* when : {"before", "after"}) j[set]["per_pose"][when].erase("position_vector_m");
  write_text(path("D/result.json"), j.dump(2));
  const ProcessResult r = run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--error-arrows",
                                            "50", "--out", "E.png"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("calibration.per_pose.before.position_vector_m"));
  EXPECT_THAT(r.err, HasSubstr("calibrate again"));
  EXPECT_FALSE(fs::exists(path("E.png")));
  // without arrows the older file still draws
  const ProcessResult plain =
      run_poecal(dir_, {"render", "--result", "D/result.json", "--error-field", "--out", "F.png"});
  EXPECT_EQ(plain.exit_code, 0) << describe(plain);
}

TEST_F(CliErrorField, ABadArrowFactorIsAUsageError) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"demo", "--out", "D", "--error-arrows", "big"},
        std::vector<std::string>{"calibrate", "--robot", "ur5", "--calibration", "none.csv", "--error-arrows", "0"},
        std::vector<std::string>{"render", "--result", "r.json", "--error-field", "--error-arrows", "-5", "--out",
                                 "E.png"}}) {
    const ProcessResult r = run_poecal(dir_, args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("--error-arrows")) << args.front();
  }
  EXPECT_FALSE(fs::exists(path("D")));
  // and only with --error-field on render
  const ProcessResult robot =
      run_poecal(dir_, {"render", "--robot", "ur5", "--error-arrows", "auto", "--out", "R.png"});
  EXPECT_EQ(robot.exit_code, 2) << describe(robot);
  EXPECT_THAT(robot.err, HasSubstr("--error-arrows"));
}

// --no-render draws no error field to put arrows in: asking for both is a
// mistake to name, not a silence.
TEST_F(CliErrorField, ArrowsWithoutRendersAreAUsageError) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"demo", "--out", "D", "--no-render", "--error-arrows", "auto"},
        std::vector<std::string>{"calibrate", "--robot", "ur5", "--calibration", "none.csv", "--error-arrows", "5",
                                 "--no-render"}}) {
    const ProcessResult r = run_poecal(dir_, args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("--error-arrows")) << args.front();
    EXPECT_THAT(r.err, HasSubstr("--no-render")) << args.front();
  }
  EXPECT_FALSE(fs::exists(path("D")));
}

TEST_F(CliErrorField, ErrorFieldAndResultGoTogether) {
  const ProcessResult r = run_poecal(dir_, {"render", "--error-field", "--out", "E.png"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--result"));
}

}  // namespace
}  // namespace poecal::test
