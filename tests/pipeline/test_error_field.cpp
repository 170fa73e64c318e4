// The error-field figure on a data set made here: one calibration pose with a
// large error before calibration, the rest small, and everything small after.
// Each marker's centre, projected with the figure's camera by the tests' own
// pinhole model, must show the colour map at its error (viridis's published
// colours), in the before and the after panel; the figure's data round-trips
// through result.json's record; a record without the keys is an input error.
#include "poecal/core/error.hpp"
#include "poecal/core/model.hpp"
#include "poecal/image/colormap.hpp"
#include "poecal/pipeline/error_field.hpp"
#include "poecal/record/result_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace poecal::pipeline {
namespace {

using ::testing::HasSubstr;

constexpr int kPanelWidth = 400, kPanelHeight = 300;
constexpr double kLarge = 2e-3, kSmall = 1e-4, kAfter = 2e-5;

/// Markers on a ring below the UR5's base, where the faint robot covers none.
ErrorFieldData known_data() {
  ErrorFieldData d;
  d.robot = *builtin_robot("ur5");
  d.q = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < 6; ++i) {
    const double a = i * M_PI / 3;
    d.calibration.positions.emplace_back(0.7 * std::cos(a), 0.7 * std::sin(a), -0.4);
    d.calibration.before.push_back(i == 0 ? kLarge : kSmall);
    d.calibration.after.push_back(kAfter);
  }
  d.verification.emplace();
  d.verification->positions = {Vec3(0.45, 0.45, -0.4), Vec3(-0.45, -0.45, -0.4)};
  d.verification->before = {kSmall, kSmall};
  d.verification->after = {kAfter, kAfter};
  return d;
}

/// The tests' pinhole model (pixel centres at half-integers, y down).
Eigen::Vector2d project(const render::Camera& c, const Vec3& p, int width, int height) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 r = f.cross(c.up).normalized();
  const Vec3 u = r.cross(f);
  const Vec3 d = p - c.eye;
  const double t = std::tan(0.5 * c.fov_y);
  const double x = d.dot(r) / (d.dot(f) * t * width / height), y = d.dot(u) / (d.dot(f) * t);
  return {0.5 * (x + 1) * width, 0.5 * (1 - y) * height};
}

/// viridis's published colours (matplotlib) at the ends.
constexpr image::Rgba8 kViridisLow{0x44, 0x01, 0x54, 255}, kViridisHigh{0xfd, 0xe7, 0x25, 255};

::testing::AssertionResult near(image::Rgba8 a, image::Rgba8 b, int tolerance) {
  if (std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << int(a.r) << ", " << int(a.g) << ", " << int(a.b) << ") against ("
                                       << int(b.r) << ", " << int(b.g) << ", " << int(b.b) << ")";
}

image::Rgba8 marker_pixel(const ErrorFieldFigure& f, const Vec3& position, bool after) {
  const Eigen::Vector2d p = project(f.camera, position, f.panel_width, f.panel_height);
  const int x = (after ? f.after_x : f.before_x) + static_cast<int>(p.x());
  return f.figure.image.color(x, f.panel_y + static_cast<int>(p.y()));
}

ErrorFieldFigure known_figure() {
  ErrorFieldOptions o;
  o.panel_width = kPanelWidth;
  o.panel_height = kPanelHeight;
  return render_error_field(known_data(), o);
}

TEST(ErrorField, MarkersShowTheColourMapAtTheirErrors) {
  const ErrorFieldData d = known_data();
  const ErrorFieldFigure f = known_figure();
  EXPECT_DOUBLE_EQ(f.scale_max_m, kLarge);  // the largest error before calibration
  // before: the large error at the map's top, a small one near its bottom
  EXPECT_TRUE(near(marker_pixel(f, d.calibration.positions[0], false), kViridisHigh, 6));
  EXPECT_TRUE(near(marker_pixel(f, d.calibration.positions[3], false), image::viridis(kSmall / kLarge), 6));
  // a cube's faces are turned away from the eye, lit less (within a fifth here)
  EXPECT_TRUE(near(marker_pixel(f, d.verification->positions[0], false), image::viridis(kSmall / kLarge), 20));
  // after: all at the low end
  for (const Vec3& p : d.calibration.positions) EXPECT_TRUE(near(marker_pixel(f, p, true), kViridisLow, 6));
  for (const Vec3& p : d.verification->positions) EXPECT_TRUE(near(marker_pixel(f, p, true), kViridisLow, 20));
}

TEST(ErrorField, IsAPngWithItsCaptionInATextChunk) {
  const ErrorFieldFigure f = known_figure();
  EXPECT_EQ(f.figure.name, "error_field");
  EXPECT_EQ(f.figure.png.substr(1, 3), "PNG");
  EXPECT_THAT(f.figure.caption, HasSubstr("spheres"));
  EXPECT_THAT(f.figure.caption, HasSubstr("cubes"));
  EXPECT_THAT(f.figure.caption, HasSubstr("2.000 mm"));
  EXPECT_NE(f.figure.png.find("tEXtDescription" + std::string(1, '\0') + f.figure.caption), std::string::npos);
  EXPECT_GT(f.figure.image.width, 2 * kPanelWidth);
  EXPECT_EQ(known_figure().figure.png, f.figure.png);  // deterministic
}

TEST(ErrorField, DataRoundTripsThroughTheRecord) {
  const ErrorFieldData d = known_data();
  record::ResultRecord r;
  r.calibration.per_pose_before.position_m = d.calibration.before;
  r.calibration.per_pose_after.position_m = d.calibration.after;
  for (const Vec3& p : d.calibration.positions) r.calibration.measured_position_m.push_back({p.x(), p.y(), p.z()});
  r.calibration.representative_pose = record::RepresentativePose{3, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}};
  const record::ResultRecord back = record::parse_result(record::to_json(r));
  EXPECT_EQ(back.calibration.measured_position_m, r.calibration.measured_position_m);
  const ErrorFieldData read = error_field_data(back, *builtin_robot("ur5"));
  EXPECT_EQ(read.calibration.positions, d.calibration.positions);
  EXPECT_EQ(read.calibration.before, d.calibration.before);
  EXPECT_DOUBLE_EQ(read.q(4), 0.5);
  EXPECT_FALSE(read.verification.has_value());
}

TEST(ErrorField, ARecordWithoutTheKeysNamesThem) {
  record::ResultRecord r;
  r.calibration.per_pose_before.position_m = {1e-3};
  r.calibration.per_pose_after.position_m = {1e-4};
  try {
    error_field_data(r, *builtin_robot("ur5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("calibration.per_pose.measured_position_m"));
  }
  r.calibration.measured_position_m = {{0, 0, 0}};
  try {
    error_field_data(r, *builtin_robot("ur5"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("calibration.representative_pose"));
  }
}

}  // namespace
}  // namespace poecal::pipeline
