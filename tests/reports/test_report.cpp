// Whole reports: page count and printed numbers (pdftotext), figure files,
// byte-identical output, and the cases without verification set, without
// orientation, and with a thousand poses.
#include "pdf_text.hpp"
#include "png_support.hpp"
#include "result_fixture.hpp"

#include "poecal/reports/format.hpp"
#include "poecal/reports/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

namespace poecal::reports {
namespace {

namespace fs = std::filesystem;
using test::DecodedPng;
using test::FixtureOptions;
using test::page_count;
using test::pdf_text;

constexpr ReportOptions kPdfOnly{.dpi = 150, .png = false, .svg = false};

std::map<std::string, std::string> report_of(const FixtureOptions& o, const ReportOptions& options = {}) {
  std::map<std::string, std::string> files;
  for (ReportFile& f : make_report(test::fixture(o), {}, options)) files[f.name] = std::move(f.content);
  return files;
}

TEST(Report, PdfHasEveryPageAndTheNumbersOfResultJson) {
  const auto files = report_of({}, kPdfOnly);
  const std::string text = pdf_text(files.at("report.pdf"));
  EXPECT_EQ(page_count(text), kReportPageCount);
  const record::ResultRecord r = test::fixture();
  for (const record::SetResult* s : {&r.calibration, &*r.verification})
    for (const record::SetStatistics* st : {&s->before, &s->after}) {
      for (double v : {st->position_m.mean, st->position_m.max, st->position_m.rms})
        EXPECT_TRUE(test::contains(text, format_mm(v))) << format_mm(v);
      for (double v : {st->orientation_rad->mean, st->orientation_rad->max, st->orientation_rad->rms})
        EXPECT_TRUE(test::contains(text, format_mrad(v))) << format_mrad(v);
    }
  // The printed format itself: 4.4 mm (1.1 x 4 mm) and 4.0e-5 m x 1.25 = 0.0500 mm.
  EXPECT_TRUE(test::contains(text, "4.4000"));
  EXPECT_TRUE(test::contains(text, "0.0500"));
  EXPECT_TRUE(test::contains(text, "cal.csv (pose, 12 poses)"));
  EXPECT_TRUE(test::contains(text, "condition number 275.6"));
}

TEST(Report, EachFigureIsAPngOfTheFigureSizeWithInk) {
  for (int dpi : {150}) {  // 300 dpi scales the same way (Plots.PngSizeFollowsTheResolution)
    const auto files = report_of({}, {.dpi = dpi});
    int pngs = 0;
    for (const auto& [name, content] : files) {
      if (!name.ends_with(".png")) continue;
      ++pngs;
      const DecodedPng image(content);
      EXPECT_EQ(image.width(), std::lround(481.89 * dpi / 72.0)) << name;  // A4 less 20 mm margins
      EXPECT_GT(image.height(), image.width() / 2) << name;
      EXPECT_GT(image.ink(), 0.02) << name << " looks blank";
    }
    EXPECT_EQ(pngs, 7);
  }
}

TEST(Report, SvgOnRequest) {
  const auto files = report_of({}, {.dpi = 150, .png = false, .svg = true});
  EXPECT_EQ(files.count("figures/summary.png"), 0u);
  ASSERT_EQ(files.count("figures/convergence.svg"), 1u);
  EXPECT_TRUE(test::contains(files.at("figures/convergence.svg"), "<svg"));
}

TEST(Report, IdenticalInputsGiveIdenticalBytes) {
  const auto first = report_of({}), second = report_of({});
  ASSERT_EQ(first.size(), second.size());
  for (const auto& [name, content] : first) EXPECT_TRUE(content == second.at(name)) << name << " differs";
}

TEST(Report, WithoutVerificationSetThePageShowsANote) {
  const auto files = report_of({.verification_poses = 0});
  const std::string text = pdf_text(files.at("report.pdf"));
  EXPECT_EQ(page_count(text), kReportPageCount);
  EXPECT_TRUE(test::contains(text, "No verification set was given"));
  EXPECT_EQ(files.count("figures/per_pose_verification.png"), 0u);
  EXPECT_EQ(files.count("figures/per_pose_calibration.png"), 1u);
}

TEST(Report, PointDataHasNoOrientation) {
  const auto files = report_of({.orientation = false}, kPdfOnly);
  const std::string text = pdf_text(files.at("report.pdf"));
  EXPECT_EQ(page_count(text), kReportPageCount);
  EXPECT_TRUE(test::contains(text, "Point data: the measurements carry no orientation."));
  EXPECT_TRUE(test::contains(text, "cal.csv (point, 12 poses)"));
  EXPECT_FALSE(test::contains(text, "nan"));
}

/// The fixture with a floor of 0.04 mm and 0.038 mrad: the verification set's
/// after RMS (0.0625 mm, 0.095 mrad) is 1.56 and 2.50 times that.
std::string summary_with_floor(const char* configurations, int verification_poses) {
  record::ResultRecord r = test::fixture({.verification_poses = verification_poses});
  r.floor = record::FloorInfo{configurations, 6, 4e-5, 3.8e-5, std::nullopt, std::nullopt};
  r.method = "robust";
  r.robust = record::RobustInfo{1.345, {{7, 8, 0.0213}}};
  auto files = make_report(r, {}, kPdfOnly);
  const auto pdf = std::find_if(files.begin(), files.end(), [](const ReportFile& f) { return f.name == "report.pdf"; });
  const std::string text = pdf_text(pdf->content);
  std::string page = text.substr(0, text.find('\f'));  // the summary page, its lines joined
  std::replace(page.begin(), page.end(), '\n', ' ');
  return page;
}

TEST(Report, SummaryShowsTheFloorAndTheRatioToIt) {
  const std::string page = summary_with_floor("verification", 6);
  EXPECT_TRUE(test::contains(page, "floor"));
  EXPECT_TRUE(test::contains(page, "0.0400"));
  EXPECT_TRUE(test::contains(page, "0.0380"));
  EXPECT_TRUE(test::contains(page, "1.56"));
  EXPECT_TRUE(test::contains(page, "2.50"));
  EXPECT_TRUE(test::contains(page, "at the verification configurations"));
  EXPECT_TRUE(test::contains(page, "pose 7 (line 8) weight 0.021"));
  EXPECT_TRUE(test::contains(page, "Huber threshold 1.345"));
  // Without a verification set the floor sits under the calibration set (after RMS 0.05 mm: 1.25).
  const std::string calibration_only = summary_with_floor("calibration", 0);
  EXPECT_TRUE(test::contains(calibration_only, "1.25"));
  EXPECT_TRUE(test::contains(calibration_only, "at the calibration configurations"));
}

TEST(Report, AThousandPosesStillDraw) {
  const auto files = report_of({.calibration_poses = 1000, .verification_poses = 1000});
  const DecodedPng image(files.at("figures/per_pose_calibration.png"));
  EXPECT_GT(image.ink(), 0.05);
  const std::string text = pdf_text(files.at("report.pdf"));
  EXPECT_TRUE(test::contains(text, "1000"));
  EXPECT_FALSE(test::contains(text, "999"));  // thinned labels: 100, 200, ..., 1000
}

TEST(Report, RendersAppearOnTheirPage) {
  // A render is any PNG: use one of the report's own figures.
  const auto files = report_of({}, {.dpi = 72, .png = true, .svg = false});
  const std::string& png = files.at("figures/convergence.png");
  const std::vector<unsigned char> bytes(png.begin(), png.end());
  ReportImage overlay;
  overlay.title = "Overlay";
  overlay.caption = "Deviations magnified 50x.";
  overlay.png = bytes;
  overlay.legend = {{"calibrated", "#0072b2"}};
  const auto with = make_report(test::fixture(), {overlay}, kPdfOnly);
  const std::string text = pdf_text(with.front().content);
  EXPECT_TRUE(test::contains(text, "Deviations magnified 50x."));
  EXPECT_FALSE(test::contains(text, "No render"));
}

}  // namespace
}  // namespace poecal::reports
