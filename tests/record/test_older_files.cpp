// Older files, and files from other tools, lack keys that the readers
// have treated as optional or defaulted, or did not read: each such key
// removed from a full document still reads, with the value the report has
// always read for it (or, for keys it did not read, the default).
#include "older_documents.hpp"
#include "sample_records.hpp"

#include "poecal/record/compare_json.hpp"
#include "poecal/record/result_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>

namespace poecal::record {
namespace {

using Json = nlohmann::ordered_json;

/// `document` without the key at the JSON pointer `pointer`.
std::string without(const std::string& document, const std::string& pointer) {
  Json j = Json::parse(document);
  const Json::json_pointer p(pointer);
  const std::size_t erased = j.at(p.parent_pointer()).erase(p.back());
  EXPECT_EQ(erased, 1u) << pointer << " is not in the document";
  return j.dump();
}

template <class Record>
struct Absent {
  const char* pointer;
  std::function<bool(const Record&)> reads_default;
};

const std::vector<Absent<ResultRecord>> kResultKeys = {
    {"/robot/revolute", [](const ResultRecord& r) { return r.robot.revolute == 0; }},
    {"/robot/prismatic", [](const ResultRecord& r) { return r.robot.prismatic == 0; }},
    {"/stop_reason", [](const ResultRecord& r) { return r.stop_reason.empty(); }},
    {"/iterations/0/orientation_rms_rad", [](const ResultRecord& r) { return !r.iterations[0].orientation_rms_rad; }},
    {"/calibration/file", [](const ResultRecord& r) { return r.calibration.file.empty(); }},
    {"/calibration/kind", [](const ResultRecord& r) { return r.calibration.kind.empty(); }},
    {"/calibration/before/orientation_rad", [](const ResultRecord& r) { return !r.calibration.has_orientation(); }},
    {"/calibration/per_pose/after/orientation_rad",
     [](const ResultRecord& r) { return r.calibration.per_pose_after.orientation_rad.empty(); }},
    {"/calibration/per_pose/before/position_vector_m",
     [](const ResultRecord& r) { return r.calibration.per_pose_before.position_vector_m.empty(); }},
    {"/calibration/per_pose/after/position_vector_m",
     [](const ResultRecord& r) { return r.calibration.per_pose_after.position_vector_m.empty(); }},
    {"/calibration/rigidity", [](const ResultRecord& r) { return r.calibration.bad_poses().empty(); }},
    {"/calibration/rigidity/rule/median_factor",
     [](const ResultRecord& r) { return r.calibration.rigidity->rule.median_factor == 0; }},
    {"/calibration/rigidity/rule/sigmas",
     [](const ResultRecord& r) { return r.calibration.rigidity->rule.sigmas == 0; }},
    {"/calibration/rigidity/rule/floor_m",
     [](const ResultRecord& r) { return r.calibration.rigidity->rule.floor_m == 0; }},
    {"/calibration/before_unregistered", [](const ResultRecord& r) { return !r.calibration.before_unregistered; }},
    {"/verification", [](const ResultRecord& r) { return !r.verification; }},
    {"/identifiability/condition_number", [](const ResultRecord& r) { return !r.identifiability.condition_number; }},
    {"/identifiability/unidentifiable", [](const ResultRecord& r) { return r.identifiability.unidentifiable.empty(); }},
    {"/identifiability/unidentifiable/0/hint",
     [](const ResultRecord& r) { return r.identifiability.unidentifiable[0].hint.empty(); }},
    {"/identifiability/column_scaled", [](const ResultRecord& r) { return !r.identifiability.column_scaled; }},
    {"/identifiability/column_scaled/singular_values",
     [](const ResultRecord& r) { return r.identifiability.column_scaled->singular_values.empty(); }},
    {"/identifiability/column_scaled/rank",
     [](const ResultRecord& r) { return r.identifiability.column_scaled->rank == 0; }},
    {"/identifiability/column_scaled/condition_number",
     [](const ResultRecord& r) { return !r.identifiability.column_scaled->condition_number; }},
    {"/identifiability/column_scaled/log_det",
     [](const ResultRecord& r) { return !r.identifiability.column_scaled->log_det; }},
    {"/identifiability/standard_deviations",
     [](const ResultRecord& r) { return r.identifiability.standard_deviations.empty(); }},
    {"/identifiability/correlation_threshold",
     [](const ResultRecord& r) { return r.identifiability.correlation_threshold == 0.95; }},
    {"/identifiability/correlations", [](const ResultRecord& r) { return r.identifiability.correlations.empty(); }},
    {"/noise", [](const ResultRecord& r) { return r.noise == Noise{}; }},
    {"/noise/estimated", [](const ResultRecord& r) { return !r.noise.estimated; }},
    {"/noise/position_m", [](const ResultRecord& r) { return !r.noise.position_m; }},
    {"/noise/orientation_rad", [](const ResultRecord& r) { return !r.noise.orientation_rad; }},
    {"/robust", [](const ResultRecord& r) { return !r.robust; }},
    {"/robust/downweighted/1/line", [](const ResultRecord& r) { return r.robust->downweighted[1].line == 0; }},
    {"/floor", [](const ResultRecord& r) { return !r.floor; }},
    {"/floor/poses", [](const ResultRecord& r) { return r.floor->poses == 0; }},
    {"/floor/orientation_rms_rad", [](const ResultRecord& r) { return !r.floor->orientation_rms_rad; }},
    {"/floor/measurement_noise", [](const ResultRecord& r) { return !r.floor->noise_position_rms_m(); }},
    {"/floor/measurement_noise/orientation_rms_rad",
     [](const ResultRecord& r) { return r.floor->noise_position_rms_m() && !r.floor->noise_orientation_rms_rad(); }},
    {"/parameters/names",
     [](const ResultRecord& r) {
       return r.parameters.names == std::vector<std::string>{"eta 1", "eta 2", "eta 3"};
     }},
    {"/parameters/identified",
     [](const ResultRecord& r) {
       return r.parameters.identified == std::vector<bool>{true, true, true};
     }},
    {"/axes", [](const ResultRecord& r) { return r.axes.empty(); }},
    {"/axes/0/nominal/point",
     [](const ResultRecord& r) { return !r.axes[0].nominal_point && r.axes[0].calibrated_point; }},
    {"/axes/0/calibrated/point", [](const ResultRecord& r) { return !r.axes[0].calibrated_point; }},
    {"/axes/0/distance_m", [](const ResultRecord& r) { return !r.axes[0].distance_m; }},
    {"/registration", [](const ResultRecord& r) { return !r.registration; }},
    {"/registration/requested", [](const ResultRecord& r) { return !r.registration->requested; }},
    {"/registration/iterations", [](const ResultRecord& r) { return r.registration->iterations == 0; }},
    {"/registration/tool/quaternion_wxyz", [](const ResultRecord& r) { return !r.registration->tool_quaternion; }},
    {"/references", [](const ResultRecord& r) { return r.references.empty(); }},
    {"/renders", [](const ResultRecord& r) { return r.renders.empty(); }},
    {"/renders/0/magnification", [](const ResultRecord& r) { return r.renders[0].magnification == 1.0; }},
    {"/renders/0/legend", [](const ResultRecord& r) { return r.renders[0].legend.empty(); }},
};

const std::vector<Absent<CompareRecord>> kCompareKeys = {
    {"/settings/floor_sigma", [](const CompareRecord& c) { return !c.floor_sigma; }},
    {"/settings/floor_sigma/orientation_rad", [](const CompareRecord& c) { return !c.floor_sigma->orientation_rad; }},
    {"/settings/max_iterations", [](const CompareRecord& c) { return c.max_iterations == 0; }},
    {"/methods", [](const CompareRecord& c) { return c.method_names.empty(); }},
    {"/before/position_rms_m", [](const CompareRecord& c) { return !c.before_position; }},
    {"/before/orientation_rms_rad", [](const CompareRecord& c) { return !c.before_orientation; }},
    {"/floor/position_rms_m", [](const CompareRecord& c) { return !c.floor_position; }},
    {"/floor/orientation_rms_rad", [](const CompareRecord& c) { return !c.floor_orientation; }},
    {"/summary/0/verification/position_mean_m",
     [](const CompareRecord& c) { return c.methods[0].position_mean == SpreadData{}; }},
    {"/summary/0/verification/position_max_m",
     [](const CompareRecord& c) { return c.methods[0].position_max == SpreadData{}; }},
    {"/summary/0/verification/orientation_rms_rad",
     [](const CompareRecord& c) { return !c.methods[0].orientation_rms; }},
    {"/summary/0/verification/orientation_mean_rad",
     [](const CompareRecord& c) { return !c.methods[0].orientation_mean; }},
    {"/summary/0/verification/orientation_max_rad",
     [](const CompareRecord& c) { return !c.methods[0].orientation_max; }},
    {"/summary/0/floor_ratio/position", [](const CompareRecord& c) { return !c.methods[0].floor_ratio; }},
    {"/summary/0/floor_ratio/orientation",
     [](const CompareRecord& c) { return !c.methods[0].orientation_floor_ratio; }},
    {"/summary/0/iterations/count", [](const CompareRecord& c) { return c.methods[0].iterations.count == 0; }},
    {"/summary/0/convergence/1/index", [](const CompareRecord& c) { return c.methods[0].convergence[1].index == 0; }},
    {"/summary/0/convergence/1/orientation_rms_rad",
     [](const CompareRecord& c) { return c.methods[0].convergence_orientation().size() == 1; }},
    {"/trials", [](const CompareRecord& c) { return c.trial_results.empty(); }},
};

const std::vector<Absent<RunLog>> kRunLogKeys = {
    {"/methods/0/seconds/total", [](const RunLog& r) { return r.methods[0].total == 0; }},
    {"/methods/0/seconds/count", [](const RunLog& r) { return r.methods[0].seconds.count == 0; }},
};

template <class Record, class Parse>
void expect_defaults(const std::vector<Absent<Record>>& keys, const Record& full, Parse parse) {
  const std::string document = to_json(full);
  for (const Absent<Record>& k : keys) {
    try {
      EXPECT_TRUE(k.reads_default(parse(without(document, k.pointer)))) << "without " << k.pointer;
    } catch (const RecordFormatError& e) {
      ADD_FAILURE() << "without " << k.pointer << ": " << e.what();
    }
  }
}

TEST(OlderFiles, ResultWithoutEachOptionalOrDefaultedKey) {
  expect_defaults(kResultKeys, test::full_result(), [](const std::string& t) { return parse_result(t); });
}

TEST(OlderFiles, CompareWithoutEachOptionalOrDefaultedKey) {
  expect_defaults(kCompareKeys, test::full_compare(), [](const std::string& t) { return parse_compare(t); });
}

TEST(OlderFiles, RunLogWithoutEachDefaultedKey) {
  expect_defaults(kRunLogKeys, test::full_run_log(), [](const std::string& t) { return parse_run_log(t); });
}

TEST(OlderFiles, ShortParameterListsArePaddedAsTheReportReadThem) {
  Json j = Json::parse(to_json(test::full_result()));
  j["parameters"]["names"] = {"joint 1 a"};
  j["parameters"]["identified"] = {false, true, true, false, false};
  const Parameters p = parse_result(j.dump()).parameters;
  EXPECT_EQ(p.names, (std::vector<std::string>{"joint 1 a", "eta 2", "eta 3"}));
  EXPECT_EQ(p.identified, (std::vector<bool>{false, true, true}));  // one flag per eta
}

TEST(OlderFiles, ReadsTheReportTestsResultFixture) {
  const ResultRecord r = parse_result(test::older_result().dump());
  EXPECT_EQ(r.robot.name, "test-rp");
  EXPECT_EQ(r.calibration.poses, 12);
  EXPECT_EQ(r.calibration.per_pose_before.position_m.size(), 12u);
  EXPECT_DOUBLE_EQ(r.calibration.before.position_m.rms, 1.25 * 4e-3);
  EXPECT_EQ(r.iterations.size(), 4u);
  EXPECT_EQ(r.parameters.names[6], "tool phi_x");
  EXPECT_FALSE(r.parameters.identified[11]);
  EXPECT_EQ(r.axes[0].nominal_direction, (std::array<double, 3>{0, 0, 1}));  // integers where doubles go
  EXPECT_FALSE(r.axes[1].nominal_point);
  EXPECT_FALSE(r.identifiability.column_scaled);
  EXPECT_FALSE(r.floor);
  EXPECT_EQ(r.identifiability.correlation_threshold, 0.95);
}

TEST(OlderFiles, ReadsTheReportTestsCompareFixtures) {
  const CompareRecord c = parse_compare(test::older_compare().dump());
  EXPECT_EQ(c.robot, "kr500");
  EXPECT_EQ(c.trials, 4);
  ASSERT_EQ(c.methods.size(), 2u);
  EXPECT_EQ(c.methods[1].name, "ml");
  EXPECT_EQ(c.methods[1].position_rms.median, 3.6e-4);
  EXPECT_EQ(c.methods[1].convergence_position().size(), 3u);
  EXPECT_FALSE(c.floor_sigma);
  EXPECT_EQ(c.skipped[0].reason, "point data has none");
  const RunLog log = parse_run_log(test::older_run_log().dump());
  EXPECT_EQ(log.threads, 2);
  EXPECT_EQ(log.seconds_of("ml")->median, 0.012);
}

}  // namespace
}  // namespace poecal::record
