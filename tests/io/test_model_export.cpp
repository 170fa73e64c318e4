// Export: calibrated.json, POE, and the nearest DH / MDH tables load back and
// reproduce the model's poses; what DH cannot represent is reported.
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_export.hpp"
#include "poecal/io/model_file.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace poecal {
namespace {

using test::builtin;

/// The round-trip bar for calibrated.json and POE; DH tables of exact
/// (non-parallel) geometry are built through a few more products.
constexpr double kExportRoundTrip = 1e-12;
constexpr double kDhExact = 1e-11;

/// A calibrated model as calibrate writes it: the minimal model's actual robot.
Model calibrated_model(const std::string& robot, std::uint64_t seed) {
  const MinimalModel m(builtin(robot));
  Random rng(seed);
  Eigen::VectorXd eta(m.parameter_count());
  for (Eigen::Index k = 0; k < eta.size(); ++k) eta[k] = rng.normal(1e-3);
  return m.actual_model(eta, robot + "-calibrated");
}

Model load_back(const std::string& text) { return parse_model_json(text, "export.json"); }

TEST(CalibratedJson, RoundTripsTheCalibratedPoses) {
  for (const std::string robot : {"ur5", "kr500", "scara"}) {
    const Model calibrated = calibrated_model(robot, 1);
    const ExportResidual r = compare_models(calibrated, load_back(model_to_json(calibrated)), 500, 2);
    EXPECT_LT(r.position, kExportRoundTrip) << robot;
    EXPECT_LT(r.orientation, kExportRoundTrip) << robot;
  }
}

TEST(Export, PoeRoundTrips) {
  const Model calibrated = calibrated_model("kr500", 3);
  const ModelExport e = export_model(calibrated, ExportFormat::poe);
  EXPECT_NE(e.text.find("\"convention\": \"poe\""), std::string::npos);
  const ExportResidual r = compare_models(calibrated, load_back(e.text), 500, 4);
  EXPECT_LT(r.position, kExportRoundTrip);
  EXPECT_LT(r.orientation, kExportRoundTrip);
}

using DhCase = std::tuple<std::string, ExportFormat>;
class DhExport : public ::testing::TestWithParam<DhCase> {};

TEST_P(DhExport, NominalRobotsAreExact) {
  const auto& [robot, format] = GetParam();
  const Model nominal = builtin(robot);
  const ModelExport e = export_model(nominal, format);
  const ExportResidual r = compare_models(nominal, load_back(e.text), 500, 5);
  EXPECT_LT(r.position, kDhExact);
  EXPECT_LT(r.orientation, kDhExact);
  for (double beta : e.unrepresented_angle) EXPECT_LT(std::abs(beta), 1e-12);
}

TEST_P(DhExport, GeneralAxesAreExact) {
  // Every axis moved and turned at random: no two consecutive axes stay parallel.
  const auto& [robot, format] = GetParam();
  Model actual = builtin(robot);
  actual.dh.reset();
  actual = perturbed_robot(actual, 6, {0.05, 0.2});
  const ModelExport e = export_model(actual, format);
  const ExportResidual r = compare_models(actual, load_back(e.text), 500, 7);
  EXPECT_LT(r.position, 1e-9);  // the normals of nearly parallel axes are far away: digits are lost
  EXPECT_LT(r.orientation, 1e-9);
}

TEST_P(DhExport, NearlyParallelAxesReportWhatDhCannotRepresent) {
  const auto& [robot, format] = GetParam();
  const Model calibrated = calibrated_model(robot, 8);
  const ModelExport e = export_model(calibrated, format);
  const ExportResidual r = compare_models(calibrated, load_back(e.text), 500, 9);
  double largest = 0;
  for (double beta : e.unrepresented_angle) largest = std::max(largest, std::abs(beta));
  // ur5 joints 2-4, kr500 joints 2-3 and all scara axes are parallel in the nominal robot.
  EXPECT_GT(largest, 1e-5);
  // The pose error is the tilt's effect: of its order times the robot's size, not more.
  EXPECT_GT(r.orientation, 0.1 * largest);
  EXPECT_LT(r.orientation, 20 * largest);
  EXPECT_LT(r.position, 20 * largest * 2.5);
}

std::string dh_case_name(const ::testing::TestParamInfo<DhCase>& info) {
  return std::get<0>(info.param) + (std::get<1>(info.param) == ExportFormat::dh ? "_dh" : "_mdh");
}

INSTANTIATE_TEST_SUITE_P(Robots, DhExport,
                         ::testing::Combine(::testing::Values("ur5", "kr500", "scara"),
                                            ::testing::Values(ExportFormat::dh, ExportFormat::mdh)),
                         dh_case_name);

TEST(Export, FormatNames) {
  for (std::string_view name : export_format_names()) EXPECT_TRUE(parse_export_format(name).has_value());
  EXPECT_FALSE(parse_export_format("xyz").has_value());
}

}  // namespace
}  // namespace poecal
