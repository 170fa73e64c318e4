// Records made in process, written and read back, are equal: with every
// member and optional part set, and with every optional part absent; and the
// kinds of key write what the files have (absent, null).
#include "sample_records.hpp"

#include "poecal/record/compare_json.hpp"
#include "poecal/record/result_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <limits>

namespace poecal::record {
namespace {

using Json = nlohmann::ordered_json;

TEST(RoundTrip, ResultWithEveryPart) {
  const ResultRecord r = test::full_result();
  EXPECT_EQ(parse_result(to_json(r)), r);
}

TEST(RoundTrip, ResultWithNoOptionalPart) {
  const ResultRecord r = test::minimal_result();
  const std::string text = to_json(r);
  EXPECT_EQ(parse_result(text), r);
  const Json j = Json::parse(text);
  for (const char* key : {"verification", "robust", "floor", "registration", "references", "renders"})
    EXPECT_FALSE(j.contains(key)) << key;
  for (const char* key : {"rigidity", "before_unregistered"}) EXPECT_FALSE(j["calibration"].contains(key)) << key;
  EXPECT_FALSE(j["calibration"]["per_pose"]["before"].contains("orientation_rad"));
  EXPECT_FALSE(j["iterations"][0].contains("orientation_rms_rad"));
  EXPECT_TRUE(j["identifiability"]["condition_number"].is_null());  // nullable: written as null
  EXPECT_EQ(j["noise"], Json::parse(R"({"estimated": false})"));
  EXPECT_EQ(j["axes"], Json::array());  // written even when empty
}

TEST(RoundTrip, CrossValidationWithAFailedFoldWritesNullForIt) {
  ResultRecord r = test::full_result();
  r.cross_validation = CrossValidationInfo{
      3, 18446744073709551615ULL, 30, {{"ml", 2e-3, 3e-3, {1e-3, std::nullopt, 3e-3}, 1}, {"b", 1e-3, {}, {1e-3}, 0}}};
  const std::string text = to_json(r);
  EXPECT_EQ(parse_result(text), r);
  const Json j = Json::parse(text);
  EXPECT_EQ(j.at("cross_validation").at("variants")[0].at("fold_position_rms_m"), Json::parse("[0.001, null, 0.003]"));
  EXPECT_FALSE(j.at("cross_validation").at("variants")[1].contains("orientation_rms_rad"));
  EXPECT_FALSE(Json::parse(to_json(test::minimal_result())).contains("cross_validation"));
}

TEST(RoundTrip, NonFiniteNumbersOfNullableKeysAreWrittenAsNull) {
  ResultRecord r = test::full_result();
  r.identifiability.condition_number = std::numeric_limits<double>::infinity();
  r.identifiability.column_scaled->log_det = -std::numeric_limits<double>::infinity();
  const ResultRecord back = parse_result(to_json(r));
  EXPECT_FALSE(back.identifiability.condition_number);
  EXPECT_FALSE(back.identifiability.column_scaled->log_det);
}

TEST(RoundTrip, IntegersStayIntegersAndDoublesDoubles) {
  ResultRecord r = test::minimal_result();
  r.renders = {{"f.png", "t", "c", 5, {}}};
  r.floor = FloorInfo{"calibration", 30, 1, std::nullopt, std::nullopt, std::nullopt};
  const std::string text = to_json(r);
  EXPECT_NE(text.find("\"magnification\": 5.0"), std::string::npos);
  EXPECT_NE(text.find("\"poses\": 30,"), std::string::npos);
  EXPECT_NE(text.find("\"position_rms_m\": 1.0"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(RoundTrip, CompareWithEveryPart) {
  const CompareRecord c = test::full_compare();
  EXPECT_EQ(parse_compare(to_json(c)), c);
}

TEST(RoundTrip, CompareWithNullsAndNoTrials) {
  const CompareRecord c = test::minimal_compare();
  const std::string text = to_json(c);
  EXPECT_EQ(parse_compare(text), c);
  const Json j = Json::parse(text);
  EXPECT_TRUE(j["settings"]["floor_sigma"].is_null());
  EXPECT_TRUE(j["before"]["position_rms_m"].is_null());
  EXPECT_TRUE(j["summary"][0]["floor_ratio"]["orientation"].is_null());
  EXPECT_EQ(j["trials"], Json::array());
}

TEST(RoundTrip, FailedRunHasOnlyTheMethodAndTheFailure) {
  const Json j = Json::parse(to_json(test::full_compare()));
  EXPECT_EQ(j["trials"][0]["runs"][1], Json::parse(R"({"method": "cm3", "failure": "calibration: diverged"})"));
}

TEST(RoundTrip, RunLog) {
  const RunLog log = test::full_run_log();
  EXPECT_EQ(parse_run_log(to_json(log)), log);
  const Json j = Json::parse(to_json(log));
  EXPECT_TRUE(j["methods"][0]["seconds"].contains("total"));
}

}  // namespace
}  // namespace poecal::record
