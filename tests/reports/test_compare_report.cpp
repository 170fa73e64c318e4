// The comparison report from a hand-made compare.json: its pages, the
// numbers and ranking it prints (pdftotext), its figure files, identical
// bytes for identical input, point data, and files it cannot read.
#include "pdf_text.hpp"
#include "png_support.hpp"

#include "poecal/reports/compare_report.hpp"
#include "poecal/reports/result_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace poecal::reports {
namespace {

using Json = nlohmann::ordered_json;
using test::page_count;
using test::pdf_text;

constexpr int kComparePages = 5;

/// A spread around `median` (quartiles at +-10%, extremes at +-30%).
Json spread(double median, int count = 4) {
  return {{"count", count},          {"min", 0.7 * median}, {"q1", 0.9 * median}, {"median", median},
          {"q3", 1.1 * median},      {"max", 1.3 * median}, {"mean", median}};
}

Json method(const std::string& name, double position, double orientation, bool has_orientation) {
  Json convergence = Json::array();
  for (int k = 0; k < 3; ++k) {
    Json it{{"index", k}, {"position_rms_m", spread(k == 0 ? 6e-3 : position)}};
    if (has_orientation) it["orientation_rms_rad"] = spread(k == 0 ? 9e-3 : 8e-3);
    convergence.push_back(it);
  }
  const Json null = nullptr;
  return {{"method", name},
          {"failed", 0},
          {"converged", 4},
          {"verification",
           {{"position_rms_m", spread(position)}, {"orientation_rms_rad", has_orientation ? spread(orientation) : null}}},
          {"floor_ratio", {{"position", spread(position / 4e-4)}, {"orientation", has_orientation ? spread(1.5) : null}}},
          {"iterations", spread(4)},
          {"convergence", convergence}};
}

/// tim and cm2 tie (the baselines reach TIM's minimum), ml is best.
std::string compare_json(bool has_orientation = true) {
  const Json null = nullptr;
  const Json j{
      {"schema", "poecal.compare/1"},
      {"robot", "kr500"},
      {"settings",
       {{"kind", has_orientation ? "pose" : "point"},
        {"noise", {{"type", "gauss"}, {"position", 5e-4}, {"orientation", 5e-3}}},
        {"calibration_poses", 50},
        {"verification_poses", 20},
        {"trials", 4},
        {"seed", 1}}},
      {"methods", {"tim", "ml", "cm2"}},
      {"skipped", Json::array({{{"method", "mim"}, {"reason", "point data has none"}}})},
      {"before", {{"position_rms_m", spread(5.5e-3)}, {"orientation_rms_rad", has_orientation ? spread(4e-3) : null}}},
      {"floor", {{"position_rms_m", spread(3.8e-4)}, {"orientation_rms_rad", has_orientation ? spread(1.7e-3) : null}}},
      {"summary",
       {method("tim", 4.5e-3, 3.3e-3, has_orientation), method("ml", 3.6e-4, 1.5e-3, has_orientation),
        method("cm2", 4.5e-3, 3.3e-3, has_orientation)}},
      {"trials", Json::array()}};
  return j.dump();
}

std::string run_log() {
  Json methods = Json::array();
  for (const char* m : {"tim", "ml", "cm2"}) methods.push_back({{"method", m}, {"seconds", spread(0.012)}});
  return Json{{"schema", "poecal.compare-run/1"}, {"threads", 2}, {"wall_seconds", 1.5}, {"methods", methods}}.dump();
}

std::map<std::string, std::string> report(const std::string& compare, const ReportOptions& options = {}) {
  std::map<std::string, std::string> files;
  for (ReportFile& f : make_compare_report(compare, run_log(), options)) files[f.name] = std::move(f.content);
  return files;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CompareReport, PrintsTheTableAndTheMeasuredRanking) {
  const auto files = report(compare_json(), {.dpi = 150, .png = false, .svg = false});
  const std::string text = pdf_text(files.at("compare.pdf"));
  EXPECT_EQ(page_count(text), kComparePages);
  EXPECT_TRUE(contains(text, "ml 0.3600 mm, tim = cm2 4.5000 mm")) << text;
  EXPECT_TRUE(contains(text, "0.3240\u20130.3960"));  // ml's quartiles, mm
  EXPECT_TRUE(contains(text, "0.90"));                // ml's median ratio to the floor
  EXPECT_TRUE(contains(text, "12.00"));               // median run time, ms
  EXPECT_TRUE(contains(text, "Skipped mim"));
  EXPECT_FALSE(contains(text, "nan"));
}

TEST(CompareReport, WritesEachFigureAsAPngWithInk) {
  const auto files = report(compare_json());
  for (const char* name : {"convergence", "verification", "floor_ratio", "cost"}) {
    const std::string file = fmt::format("figures/{}.png", name);
    ASSERT_EQ(files.count(file), 1u) << file;
    EXPECT_GT(test::DecodedPng(files.at(file)).ink(), 0.02) << file << " looks blank";
  }
  EXPECT_EQ(files.size(), 5u);  // and the PDF; the summary is a page only
}

TEST(CompareReport, IdenticalInputsGiveIdenticalBytes) {
  EXPECT_EQ(report(compare_json()), report(compare_json()));
}

TEST(CompareReport, PointDataShowsNotesForOrientation) {
  const std::string text = pdf_text(report(compare_json(false), {.dpi = 150, .png = false}).at("compare.pdf"));
  EXPECT_EQ(page_count(text), kComparePages);
  EXPECT_TRUE(contains(text, "Point data: the measurements carry no orientation."));
}

TEST(CompareReport, NamesTheFileItCannotRead) {
  try {
    make_compare_report(R"({"schema": "poecal.result/1"})", run_log());
    FAIL() << "a result.json was read as compare.json";
  } catch (const ResultFormatError& e) {
    EXPECT_STREQ(e.what(), "compare.json: expected schema \"poecal.compare/1\", found \"poecal.result/1\"");
  }
  EXPECT_THROW(make_compare_report(compare_json(), "{"), ResultFormatError);
  Json broken = Json::parse(compare_json());
  broken["settings"].erase("trials");
  EXPECT_THROW(make_compare_report(broken.dump(), run_log()), ResultFormatError);
}

}  // namespace
}  // namespace poecal::reports
