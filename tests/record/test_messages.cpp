// The readers' messages: the file's name first, then what is wrong and, for
// a missing key or a wrong type, the key's path and what was expected.
#include "sample_records.hpp"

#include "poecal/record/compare_json.hpp"
#include "poecal/record/result_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace poecal::record {
namespace {

using Json = nlohmann::ordered_json;

template <class Parse>
std::string message_of(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const RecordFormatError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string result_message(const std::string& text) {
  return message_of([](const std::string& t) { parse_result(t, "out/result.json"); }, text);
}

std::string compare_message(const std::string& text) {
  return message_of([](const std::string& t) { parse_compare(t, "c/compare.json"); }, text);
}

std::string run_log_message(const std::string& text) {
  return message_of([](const std::string& t) { parse_run_log(t, "c/run_log.json"); }, text);
}

Json full_result_json() { return Json::parse(to_json(test::full_result())); }

TEST(Messages, NotValidJson) {
  const std::string m = result_message("{");
  EXPECT_TRUE(m.starts_with("out/result.json: not valid JSON (")) << m;
  EXPECT_TRUE(m.ends_with(")")) << m;
  EXPECT_TRUE(compare_message("[1,").starts_with("c/compare.json: not valid JSON (")) << compare_message("[1,");
  EXPECT_TRUE(run_log_message("").starts_with("c/run_log.json: not valid JSON (")) << run_log_message("");
}

TEST(Messages, WrongSchema) {
  EXPECT_EQ(result_message(R"({"schema": "other/2"})"),
            "out/result.json: expected schema \"poecal.result/1\", found \"other/2\"");
  EXPECT_EQ(compare_message(R"({"schema": "other/2"})"),
            "c/compare.json: expected schema \"poecal.compare/1\", found \"other/2\"");
  EXPECT_EQ(run_log_message(R"({"schema": "other/2"})"),
            "c/run_log.json: expected schema \"poecal.compare-run/1\", found \"other/2\"");
  // A result.json given as compare.json, and documents with no schema at all.
  EXPECT_EQ(compare_message(to_json(test::minimal_result())),
            "c/compare.json: expected schema \"poecal.compare/1\", found \"poecal.result/1\"");
  EXPECT_EQ(result_message("[1, 2]"), "out/result.json: expected schema \"poecal.result/1\", found \"\"");
  EXPECT_EQ(result_message("{}"), "out/result.json: expected schema \"poecal.result/1\", found \"\"");
  EXPECT_EQ(result_message(R"({"schema": 1})"), "out/result.json: expected schema \"poecal.result/1\", found \"1\"");
}

TEST(Messages, MissingKeyNamesItsPath) {
  Json j = full_result_json();
  j["calibration"].erase("per_pose");
  EXPECT_EQ(result_message(j.dump()), "out/result.json: calibration: missing key 'per_pose'");
  j = full_result_json();
  j.erase("calibration");
  EXPECT_EQ(result_message(j.dump()), "out/result.json: missing key 'calibration'");
  j = full_result_json();
  j["floor"].erase("position_rms_m");
  EXPECT_EQ(result_message(j.dump()), "out/result.json: floor: missing key 'position_rms_m'");
  j = full_result_json();
  j["verification"]["rigidity"]["bad_poses"][1].erase("line");
  EXPECT_EQ(result_message(j.dump()), "out/result.json: verification.rigidity.bad_poses[1]: missing key 'line'");
  j = full_result_json();
  j["axes"][0]["nominal"].erase("direction");
  EXPECT_EQ(result_message(j.dump()), "out/result.json: axes[0].nominal: missing key 'direction'");
}

TEST(Messages, WrongTypeSaysWhatWasExpected) {
  Json j = full_result_json();
  j["calibration"]["poses"] = "thirty";
  EXPECT_EQ(result_message(j.dump()), "out/result.json: calibration.poses: expected an integer, found string");
  j = full_result_json();
  j["calibration"]["per_pose"]["before"]["position_m"][2] = "x";
  EXPECT_EQ(result_message(j.dump()),
            "out/result.json: calibration.per_pose.before.position_m[2]: expected a number, found string");
  j = full_result_json();
  j["converged"] = 1;
  EXPECT_EQ(result_message(j.dump()), "out/result.json: converged: expected true or false, found number");
  j = full_result_json();
  j["robot"]["name"] = nullptr;
  EXPECT_EQ(result_message(j.dump()), "out/result.json: robot.name: expected a string, found null");
  j = full_result_json();
  j["iterations"] = Json::object();
  EXPECT_EQ(result_message(j.dump()), "out/result.json: iterations: expected an array, found object");
  j = full_result_json();
  j["noise"] = 3;
  EXPECT_EQ(result_message(j.dump()), "out/result.json: noise: expected an object, found number");
  j = full_result_json();
  j["identifiability"]["standard_deviations"] = Json::array();
  EXPECT_EQ(result_message(j.dump()),
            "out/result.json: identifiability.standard_deviations: expected an object, found array");
}

TEST(Messages, NumbersOutOfShape) {
  Json j = full_result_json();
  j["axes"][1]["nominal"]["direction"] = {1.0, 0.0};
  EXPECT_EQ(result_message(j.dump()), "out/result.json: axes[1].nominal.direction: expected 3 elements, found 2");
  j = full_result_json();
  j["calibration"]["poses"] = 2.5;
  EXPECT_EQ(result_message(j.dump()),
            "out/result.json: calibration.poses: expected an integer from -2147483648 to 2147483647, found 2.5");
  j["calibration"]["poses"] = 30.0;  // an integer written with a decimal point will do
  EXPECT_EQ(result_message(j.dump()), "(no error)");
  Json c = Json::parse(to_json(test::full_compare()));
  c["settings"]["seed"] = -1;
  EXPECT_EQ(compare_message(c.dump()),
            "c/compare.json: settings.seed: expected an integer from 0 to 18446744073709551615, found -1");
}

TEST(Messages, NullWhereAValueIsRequired) {
  Json j = full_result_json();
  j["floor"]["orientation_rms_rad"] = nullptr;  // optional, not nullable: absent or a number
  EXPECT_EQ(result_message(j.dump()), "out/result.json: floor.orientation_rms_rad: expected a number, found null");
}

TEST(Messages, CompareAndRunLogKeys) {
  Json c = Json::parse(to_json(test::full_compare()));
  c["summary"][1].erase("verification");
  EXPECT_EQ(compare_message(c.dump()), "c/compare.json: summary[1]: missing key 'verification'");
  c = Json::parse(to_json(test::full_compare()));
  c["settings"].erase("trials");
  EXPECT_EQ(compare_message(c.dump()), "c/compare.json: settings: missing key 'trials'");
  c = Json::parse(to_json(test::full_compare()));
  c["trials"][1]["runs"][0]["verification"]["position_m"]["rms"] = "?";
  EXPECT_EQ(compare_message(c.dump()),
            "c/compare.json: trials[1].runs[0].verification.position_m.rms: expected a number, found string");
  Json log = Json::parse(to_json(test::full_run_log()));
  log["methods"][0]["seconds"].erase("median");
  EXPECT_EQ(run_log_message(log.dump()), "c/run_log.json: methods[0].seconds: missing key 'median'");
  log.erase("threads");
  EXPECT_EQ(run_log_message(log.dump()), "c/run_log.json: missing key 'threads'");
}

}  // namespace
}  // namespace poecal::record
