// Every file poecal wrote (data/: make_data.sh's runs, and golden/ from
// `poecal demo` and `poecal compare --trials 10`) is read and written again
// with the same bytes: the record's writer is the writer those files came from.
#include "sample_records.hpp"

#include "poecal/record/compare_json.hpp"
#include "poecal/record/result_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace poecal::record {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// The files under tests/data named `name`, relative to it.
std::vector<std::string> files_named(std::string_view name) {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(RECORD_TEST_DATA))
    if (e.is_regular_file() && e.path().filename() == name)
      files.push_back(fs::relative(e.path(), RECORD_TEST_DATA).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

/// The first line where two texts differ, to show instead of two whole files.
std::string first_difference(const std::string& written, const std::string& file) {
  std::istringstream a(written), b(file);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "the texts differ only in their final newline";
    if (la != lb || more_a != more_b)
      return "line " + std::to_string(line) + ": wrote '" + la + "', file has '" + lb + "'";
  }
}

template <class Parse>
void expect_same_bytes(std::string_view name, std::size_t at_least, Parse parse_and_write) {
  const std::vector<std::string> files = files_named(name);
  EXPECT_GE(files.size(), at_least) << "test data missing";
  for (const std::string& f : files) {
    const std::string text = test::data_file(f);
    const std::string written = parse_and_write(text, f);
    EXPECT_TRUE(written == text) << f << ": " << first_difference(written, text);
  }
}

TEST(GoldenFiles, ResultJsonReadAndWrittenKeepsItsBytes) {
  expect_same_bytes("result.json", 13,
                    [](const std::string& text, const std::string& f) { return to_json(parse_result(text, f)); });
}

TEST(GoldenFiles, CompareJsonReadAndWrittenKeepsItsBytes) {
  expect_same_bytes("compare.json", 6,
                    [](const std::string& text, const std::string& f) { return to_json(parse_compare(text, f)); });
}

TEST(GoldenFiles, RunLogReadAndWrittenKeepsItsBytes) {
  expect_same_bytes("run_log.json", 6,
                    [](const std::string& text, const std::string& f) { return to_json(parse_run_log(text, f)); });
}

/// A singular Jacobian: the writer puts null for its infinite condition
/// number and log det (no run here gave one; the text is made as it dumps).
TEST(GoldenFiles, NullConditionNumberAndLogDetKeepTheirBytes) {
  Json j = Json::parse(test::data_file("scara_unidentifiable/result.json"));
  j["identifiability"]["condition_number"] = nullptr;
  j["identifiability"]["column_scaled"]["condition_number"] = nullptr;
  j["identifiability"]["column_scaled"]["log_det"] = nullptr;
  const std::string text = j.dump(2) + "\n";
  const ResultRecord r = parse_result(text);
  EXPECT_FALSE(r.identifiability.condition_number);
  EXPECT_FALSE(r.identifiability.column_scaled->log_det);
  EXPECT_EQ(to_json(r), text);
}

TEST(GoldenFiles, ReadsTheValuesOfTheFiles) {
  const ResultRecord demo = parse_result(test::data_file("golden/demo/result.json"));
  EXPECT_EQ(demo.calibration.kind, "smr3");
  EXPECT_EQ(demo.renders.size(), 2u);
  EXPECT_EQ(demo.renders[0].legend[1].color, "#d55e00");
  EXPECT_EQ(demo.floor->configurations, "verification");
  EXPECT_EQ(demo.identifiability.standard_deviations.size(), 30u);

  const ResultRecord bad = parse_result(test::data_file("points5_bad/result.json"));
  ASSERT_EQ(bad.calibration.bad_poses().size(), 1u);
  EXPECT_EQ(bad.calibration.bad_poses()[0].line, 8);
  EXPECT_EQ(bad.calibration.rigidity->rule.sigmas, 5.0);

  const ResultRecord point = parse_result(test::data_file("point_register/result.json"));
  EXPECT_FALSE(point.registration->tool_quaternion);
  EXPECT_TRUE(point.verification->before_unregistered);

  const CompareRecord failures = parse_compare(test::data_file("compare_failures/compare.json"));
  EXPECT_EQ(failures.trial_results.size(), 2u);
  EXPECT_TRUE(failures.trial_results[0].runs[1].failure);
  const RunLog log = parse_run_log(test::data_file("golden/compare/run_log.json"));
  EXPECT_TRUE(log.seconds_of("ml"));
  EXPECT_FALSE(log.seconds_of("nonesuch"));
}

}  // namespace
}  // namespace poecal::record
