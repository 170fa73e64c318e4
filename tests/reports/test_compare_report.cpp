// The comparison report from a hand-made compare record: its pages, the
// numbers and ranking it prints (pdftotext), its figure files, identical
// bytes for identical input, and point data.
#include "pdf_text.hpp"
#include "png_support.hpp"

#include "poecal/reports/compare_report.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace poecal::reports {
namespace {

using test::page_count;
using test::pdf_text;

constexpr int kComparePages = 5;

/// A spread around `median` (quartiles at +-10%, extremes at +-30%).
record::SpreadData spread(double median, int count = 4) {
  return {0.7 * median, 0.9 * median, median, 1.1 * median, 1.3 * median, median, count};
}

std::optional<record::SpreadData> spread_if(bool present, double median) {
  return present ? std::optional<record::SpreadData>(spread(median)) : std::nullopt;
}

record::MethodData method(const std::string& name, double position, double orientation, bool has_orientation) {
  record::MethodData m;
  m.name = name;
  m.converged = 4;
  m.position_rms = spread(position);
  m.orientation_rms = spread_if(has_orientation, orientation);
  m.floor_ratio = spread(position / 4e-4);
  m.orientation_floor_ratio = spread_if(has_orientation, 1.5);
  m.iterations = spread(4);
  for (int k = 0; k < 3; ++k)
    m.convergence.push_back({k, spread(k == 0 ? 6e-3 : position), spread_if(has_orientation, k == 0 ? 9e-3 : 8e-3)});
  return m;
}

/// tim and cm2 tie (the baselines reach TIM's minimum), ml is best.
record::CompareRecord compare_record(bool has_orientation = true) {
  record::CompareRecord c;
  c.robot = "kr500";
  c.kind = has_orientation ? "pose" : "point";
  c.noise_type = "gauss";
  c.noise_position = 5e-4;
  c.noise_orientation = 5e-3;
  c.calibration_poses = 50;
  c.verification_poses = 20;
  c.trials = 4;
  c.seed = 1;
  c.method_names = {"tim", "ml", "cm2"};
  c.skipped = {{"mim", "point data has none"}};
  c.before_position = spread(5.5e-3);
  c.before_orientation = spread_if(has_orientation, 4e-3);
  c.floor_position = spread(3.8e-4);
  c.floor_orientation = spread_if(has_orientation, 1.7e-3);
  c.methods = {method("tim", 4.5e-3, 3.3e-3, has_orientation), method("ml", 3.6e-4, 1.5e-3, has_orientation),
               method("cm2", 4.5e-3, 3.3e-3, has_orientation)};
  return c;
}

record::RunLog run_log() {
  record::RunLog log{2, 1.5, {}};
  for (const char* m : {"tim", "ml", "cm2"}) log.methods.push_back({m, spread(0.012), 0.048});
  return log;
}

std::map<std::string, std::string> report(const record::CompareRecord& compare, const ReportOptions& options = {}) {
  std::map<std::string, std::string> files;
  for (ReportFile& f : make_compare_report(compare, run_log(), options)) files[f.name] = std::move(f.content);
  return files;
}

TEST(CompareReport, PrintsTheTableAndTheMeasuredRanking) {
  const auto files = report(compare_record(), {.dpi = 150, .png = false, .svg = false});
  const std::string text = pdf_text(files.at("compare.pdf"));
  EXPECT_EQ(page_count(text), kComparePages);
  EXPECT_TRUE(test::contains(text, "ml 0.3600 mm, tim = cm2 4.5000 mm")) << text;
  EXPECT_TRUE(test::contains(text, "0.3240\u20130.3960"));  // ml's quartiles, mm
  EXPECT_TRUE(test::contains(text, "0.90"));                // ml's median ratio to the floor
  EXPECT_TRUE(test::contains(text, "12.00"));               // median run time, ms
  EXPECT_TRUE(test::contains(text, "Skipped mim"));
  EXPECT_FALSE(test::contains(text, "nan"));
}

TEST(CompareReport, WritesEachFigureAsAPngWithInk) {
  const auto files = report(compare_record());
  for (const char* name : {"convergence", "verification", "floor_ratio", "cost"}) {
    const std::string file = fmt::format("figures/{}.png", name);
    ASSERT_EQ(files.count(file), 1u) << file;
    EXPECT_GT(test::DecodedPng(files.at(file)).ink(), 0.02) << file << " looks blank";
  }
  EXPECT_EQ(files.size(), 5u);  // and the PDF; the summary is a page only
}

TEST(CompareReport, IdenticalInputsGiveIdenticalBytes) {
  EXPECT_EQ(report(compare_record()), report(compare_record()));
}

TEST(CompareReport, PointDataShowsNotesForOrientation) {
  const std::string text = pdf_text(report(compare_record(false), {.dpi = 150, .png = false}).at("compare.pdf"));
  EXPECT_EQ(page_count(text), kComparePages);
  EXPECT_TRUE(test::contains(text, "Point data: the measurements carry no orientation."));
}

}  // namespace
}  // namespace poecal::reports
