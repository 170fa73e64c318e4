// Reading result.json: the values as written, optional parts absent, and
// clear messages for documents the report cannot use.
#include "result_fixture.hpp"

#include "poecal/reports/format.hpp"
#include "poecal/reports/result_data.hpp"

#include <gtest/gtest.h>

namespace poecal::reports {
namespace {

std::string message_of(const std::string& json) {
  try {
    parse_result(json, "out/result.json");
  } catch (const ResultFormatError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ResultData, ReadsTheValuesAsWritten) {
  const ResultData r = parse_result(test::fixture().dump());
  EXPECT_EQ(r.robot.name, "test-rp");
  EXPECT_EQ(r.calibration.poses, 12);
  EXPECT_EQ(r.calibration.per_pose_before.position_m.size(), 12u);
  EXPECT_DOUBLE_EQ(r.calibration.before.position_m.rms, 1.25 * 4e-3);
  ASSERT_TRUE(r.verification);
  EXPECT_EQ(r.iterations.size(), 4u);
  EXPECT_EQ(r.parameters.names[6], "tool phi_x");
  EXPECT_FALSE(r.parameters.identified[11]);
  ASSERT_EQ(r.axes.size(), 2u);
  EXPECT_FALSE(r.axes[1].nominal_point);
  EXPECT_FALSE(r.axes[1].distance_m);
}

TEST(ResultData, PointDataHasNoOrientation) {
  const ResultData r = parse_result(test::fixture({.verification_poses = 0, .orientation = false}).dump());
  EXPECT_FALSE(r.verification);
  EXPECT_FALSE(r.calibration.has_orientation());
  EXPECT_TRUE(r.calibration.per_pose_after.orientation_rad.empty());
  EXPECT_FALSE(r.iterations[0].orientation_rms_rad);
}

TEST(ResultData, SingularJacobianHasNoConditionNumber) {
  nlohmann::json j = test::fixture();
  j["identifiability"]["condition_number"] = nullptr;
  EXPECT_FALSE(parse_result(j.dump()).identifiability.condition_number);
}

TEST(ResultData, ReadsObservabilityCorrelationsAndHints) {
  nlohmann::json j = test::fixture();
  EXPECT_FALSE(parse_result(j.dump()).identifiability.column_scaled);  // older files have none
  j["identifiability"]["column_scaled"] = {{"singular_values", {1.2, 0.8}}, {"rank", 2}, {"condition_number", 1.5},
                                           {"o1", 0.25}, {"o5", 0.5}, {"log_det", -0.08}};
  j["identifiability"]["correlations"] = {{{"first", "joint 1 a"}, {"second", "tool t_x"}, {"rho", -0.97}}};
  j["identifiability"]["unidentifiable"] = {
      {{"singular_value", 1e-12}, {"terms", {{{"parameter", "joint 1 c"}, {"weight", 1.0}}}}, {"hint", "move joint 1"}}};
  const Identifiability id = parse_result(j.dump()).identifiability;
  ASSERT_TRUE(id.column_scaled);
  EXPECT_EQ(id.column_scaled->o1, 0.25);
  EXPECT_EQ(*id.column_scaled->condition_number, 1.5);
  ASSERT_EQ(id.correlations.size(), 1u);
  EXPECT_EQ(id.correlations[0].second, "tool t_x");
  EXPECT_EQ(id.correlations[0].rho, -0.97);
  EXPECT_EQ(id.unidentifiable[0].hint, "move joint 1");
}

TEST(ResultData, MessagesNameTheFileAndTheProblem) {
  EXPECT_EQ(message_of("{\"schema\": \"other/2\"}"),
            "out/result.json: expected schema \"poecal.result/1\", found \"other/2\"");
  EXPECT_TRUE(message_of("{").starts_with("out/result.json: not valid JSON"));
  nlohmann::json j = test::fixture();
  j["calibration"].erase("per_pose");
  EXPECT_NE(message_of(j.dump()).find("per_pose"), std::string::npos) << message_of(j.dump());
}

TEST(ResultData, ReadsTheFloorAndTheRobustWeights) {
  nlohmann::json j = test::fixture();
  EXPECT_FALSE(parse_result(j.dump()).floor);  // files older than the key stay readable
  EXPECT_FALSE(parse_result(j.dump()).robust);
  j["floor"] = {{"configurations", "verification"}, {"poses", 6}, {"position_rms_m", 4e-5}, {"orientation_rms_rad", 3.8e-5}};
  j["robust"] = {{"threshold", 1.345},
                 {"downweighted", {{{"pose", 7}, {"line", 8}, {"weight", 0.02}}, {{"pose", 2}, {"line", 3}, {"weight", 0.9}}}}};
  const ResultData r = parse_result(j.dump());
  ASSERT_TRUE(r.floor);
  EXPECT_EQ(r.floor->configurations, "verification");
  EXPECT_EQ(r.floor->poses, 6);
  EXPECT_EQ(r.floor->position_rms_m, 4e-5);
  EXPECT_EQ(*r.floor->orientation_rms_rad, 3.8e-5);
  ASSERT_TRUE(r.robust);
  EXPECT_EQ(r.robust->threshold, 1.345);
  ASSERT_EQ(r.robust->downweighted.size(), 2u);
  EXPECT_EQ(r.robust->downweighted[0].pose, 7);
  EXPECT_EQ(r.robust->downweighted[0].line, 8);
  EXPECT_EQ(r.robust->downweighted[1].weight, 0.9);

  j["floor"].erase("orientation_rms_rad");  // point data
  EXPECT_FALSE(parse_result(j.dump()).floor->orientation_rms_rad);
  j["floor"].erase("position_rms_m");
  EXPECT_NE(message_of(j.dump()).find("position_rms_m"), std::string::npos) << message_of(j.dump());
}

TEST(Format, MillimetresAndMilliradiansWithFourDecimals) {
  EXPECT_EQ(format_mm(0.0044611), "4.4611");
  EXPECT_EQ(format_mrad(5.678e-4), "0.5678");
  EXPECT_EQ(format_mm(-1e-9), "0.0000");
  EXPECT_EQ(format_deg(3.14159265358979 / 2), "90.0000");
}

}  // namespace
}  // namespace poecal::reports
