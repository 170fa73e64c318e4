// The error-field figure on a data set made here: one calibration pose with a
// large error before calibration, the rest small, and everything small after.
// Each marker's centre, projected with the figure's camera by the tests' own
// pinhole model, must show the colour map at its error (viridis's published
// colours), in the before and the after panel; the figure's data round-trips
// through result.json's record; a record without the keys is an input error.
// With arrows, dark grey pixels lie along each error vector magnified, to
// about its length, and none without; the auto factor follows its rule.
#include "poecal/core/error.hpp"
#include "poecal/core/model.hpp"
#include "poecal/image/colormap.hpp"
#include "poecal/pipeline/error_field.hpp"
#include "poecal/record/result_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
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

/// The record calibrate writes of `d`'s calibration set, without error vectors.
record::ResultRecord record_of(const ErrorFieldData& d, record::RepresentativePose pose) {
  record::ResultRecord r;
  r.calibration.per_pose_before.position_m = d.calibration.before;
  r.calibration.per_pose_after.position_m = d.calibration.after;
  for (const Vec3& p : d.calibration.positions) r.calibration.measured_position_m.push_back({p.x(), p.y(), p.z()});
  r.calibration.representative_pose = std::move(pose);
  return r;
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
  const record::ResultRecord r = record_of(d, {3, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}});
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

/// known_data with error vectors: calibration pose 0's along +x and pose 3's
/// along +z, both kLarge long; the rest small, along +x.
ErrorFieldData arrow_data() {
  ErrorFieldData d = known_data();
  d.calibration.before[3] = kLarge;
  for (std::size_t i = 0; i < d.calibration.positions.size(); ++i) {
    d.calibration.before_vector.push_back(i == 3 ? Vec3(0, 0, kLarge) : Vec3(d.calibration.before[i], 0, 0));
    d.calibration.after_vector.emplace_back(kAfter, 0, 0);
  }
  for (std::size_t i = 0; i < d.verification->positions.size(); ++i) {
    d.verification->before_vector.emplace_back(kSmall, 0, 0);
    d.verification->after_vector.emplace_back(0, kAfter, 0);
  }
  return d;
}

constexpr double kArrowFactor = 100;  // kLarge: a 0.2 m arrow

ErrorFieldFigure arrow_figure(std::optional<double> arrows) {
  ErrorFieldOptions o;
  o.panel_width = kPanelWidth;
  o.panel_height = kPanelHeight;
  o.arrows = arrows;
  return render_error_field(arrow_data(), o);
}

/// Where a sphere marker's arrow starts: on its surface, along the arrow.
Vec3 arrow_start(const ErrorFieldFigure& f, const Vec3& position, const Vec3& arrow) {
  return position + f.marker_radius_m * arrow.normalized();
}

/// Whether a dark grey pixel (the arrows' colour, not a viridis one) is within
/// a pixel of `start` + t (tip - start) in a panel.
bool arrow_at(const ErrorFieldFigure& f, const Vec3& start, const Vec3& tip, double t, bool after) {
  const Eigen::Vector2d p = project(f.camera, start + t * (tip - start), f.panel_width, f.panel_height);
  const int x0 = (after ? f.after_x : f.before_x) + static_cast<int>(p.x()), y0 = f.panel_y + static_cast<int>(p.y());
  for (int y = y0 - 1; y <= y0 + 1; ++y)
    for (int x = x0 - 1; x <= x0 + 1; ++x) {
      const image::Rgba8 c = f.figure.image.color(x, y);
      if (c.r < 120 && std::abs(c.r - c.g) < 20 && std::abs(c.g - c.b) < 20) return true;
    }
  return false;
}

TEST(ErrorField, ArrowsPointAlongTheErrorVectorsMagnified) {
  const ErrorFieldData d = arrow_data();
  const ErrorFieldFigure f = arrow_figure(kArrowFactor);
  EXPECT_DOUBLE_EQ(f.arrow_factor, kArrowFactor);
  for (const std::size_t i : {std::size_t{0}, std::size_t{3}}) {  // along +x, along +z
    const Vec3 arrow = kArrowFactor * d.calibration.before_vector[i];
    const Vec3 p = arrow_start(f, d.calibration.positions[i], arrow), tip = p + arrow;
    SCOPED_TRACE(i);
    // the shaft from the marker's surface, the head up to near the tip
    for (const double t : {0.1, 0.3, 0.5, 0.7, 0.9}) EXPECT_TRUE(arrow_at(f, p, tip, t, false)) << t;
    // nothing past the tip, nor on the other side of the marker
    for (const double t : {1.25, -0.4}) EXPECT_FALSE(arrow_at(f, p, tip, t, false)) << t;
    // after calibration the arrow is kAfter x 100 = 2 mm: none along the one before
    for (const double t : {0.3, 0.7}) EXPECT_FALSE(arrow_at(f, p, tip, t, true)) << t;
  }
  // the markers keep their colours at their centres
  EXPECT_TRUE(near(marker_pixel(f, d.calibration.positions[0], false), kViridisHigh, 6));
  EXPECT_THAT(f.figure.caption, HasSubstr("drawn 100 times larger"));
  EXPECT_NE(f.figure.png.find("tEXtMagnification" + std::string(1, '\0') + "100"), std::string::npos);
}

TEST(ErrorField, NoArrowsWithoutTheOption) {
  const ErrorFieldData d = arrow_data();
  const ErrorFieldFigure f = arrow_figure(std::nullopt);
  EXPECT_EQ(f.arrow_factor, 0);
  for (const std::size_t i : {std::size_t{0}, std::size_t{3}}) {
    const Vec3 arrow = kArrowFactor * d.calibration.before_vector[i];
    const Vec3 p = arrow_start(f, d.calibration.positions[i], arrow), tip = p + arrow;
    for (const double t : {0.1, 0.3, 0.5, 0.7, 0.9}) EXPECT_FALSE(arrow_at(f, p, tip, t, false)) << i << " " << t;
  }
  EXPECT_EQ(f.figure.png.find("tEXtMagnification"), std::string::npos);
  EXPECT_THAT(f.figure.caption, ::testing::Not(HasSubstr("arrows")));
}

TEST(ErrorField, BothPanelsShareTheCameraWithArrows) {
  // the panels' arrows differ; each frames the other's too
  ErrorFieldData d = arrow_data();
  d.calibration.after_vector[0] = Vec3(0, 0, -kLarge);  // an arrow after calibration only, reaching lower
  ErrorFieldOptions o;
  o.panel_width = kPanelWidth;
  o.panel_height = kPanelHeight;
  o.arrows = 400.0;
  const ErrorFieldFigure f = render_error_field(d, o);
  // the after panel's long arrow is in both panels' frame: its tip projects inside the panel
  const Vec3 arrow = 400.0 * d.calibration.after_vector[0];
  const Vec3 start = arrow_start(f, d.calibration.positions[0], arrow);
  const Eigen::Vector2d tip = project(f.camera, start + arrow, kPanelWidth, kPanelHeight);
  EXPECT_GT(tip.y(), 0);
  EXPECT_LT(tip.y(), kPanelHeight);
  EXPECT_TRUE(arrow_at(f, start, start + arrow, 0.5, true));
  // one camera: without the long arrow after calibration the frame is another
  d.calibration.after_vector[0] = Vec3(kAfter, 0, 0);
  EXPECT_NE(render_error_field(d, o).camera.eye, f.camera.eye);
}

TEST(ErrorField, AutoArrowFactorIsRoundAndATenthOfTheFigure) {
  ErrorFieldData d = arrow_data();  // q = 0: the link motions are the identity, at the origin
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  for (const auto* set : {&d.calibration, &*d.verification})
    for (const Vec3& p : set->positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double tenth = 0.1 * (hi - lo).norm();
  const double k = error_arrow_factor(d);
  // 1, 2 or 5 x 10^n
  const double mantissa = k / std::pow(10.0, std::floor(std::log10(k) + 1e-12));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9) << k;
  // the largest such factor whose longest arrow before calibration stays within a tenth
  EXPECT_LE(k * kLarge, tenth * (1 + 1e-12));
  const double next = std::abs(mantissa - 2) < 1e-9 ? 2.5 * k : 2 * k;
  EXPECT_GT(next * kLarge, tenth);
  EXPECT_DOUBLE_EQ(k, 50);  // 0.1 x 1.89 m / 2 mm = 94.6
  // the errors after calibration do not enter it
  d.calibration.after_vector[0] = Vec3(1, 0, 0);
  EXPECT_DOUBLE_EQ(error_arrow_factor(d), k);
  // all exact before calibration: 1
  for (Vec3& v : d.calibration.before_vector) v.setZero();
  for (Vec3& v : d.verification->before_vector) v.setZero();
  EXPECT_DOUBLE_EQ(error_arrow_factor(d), 1);
  // auto draws that factor
  EXPECT_DOUBLE_EQ(arrow_figure(0.0).arrow_factor, 50);
}

TEST(ErrorField, ArrowsFromARecordWithoutTheVectorsNameTheKey) {
  const ErrorFieldData d = known_data();
  const record::ResultRecord r = record_of(d, {1, std::vector<double>(6, 0.0)});
  const ErrorFieldData read = error_field_data(record::parse_result(record::to_json(r)), *builtin_robot("ur5"));
  ErrorFieldOptions o;
  o.panel_width = kPanelWidth;
  o.panel_height = kPanelHeight;
  EXPECT_NO_THROW(render_error_field(read, o));  // without arrows an older file still draws
  o.arrows = 0.0;
  try {
    render_error_field(read, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("calibration.per_pose.before.position_vector_m"));
    EXPECT_THAT(e.what(), HasSubstr("calibrate again"));
  }
}

TEST(ErrorField, VectorsRoundTripThroughTheRecord) {
  const ErrorFieldData d = arrow_data();
  record::ResultRecord r = record_of(d, {1, std::vector<double>(6, 0.0)});
  for (const Vec3& v : d.calibration.before_vector)
    r.calibration.per_pose_before.position_vector_m.push_back({v.x(), v.y(), v.z()});
  for (const Vec3& v : d.calibration.after_vector)
    r.calibration.per_pose_after.position_vector_m.push_back({v.x(), v.y(), v.z()});
  const std::string text = record::to_json(r);
  EXPECT_NE(text.find("\"position_vector_m\""), std::string::npos);
  const ErrorFieldData read = error_field_data(record::parse_result(text), *builtin_robot("ur5"));
  EXPECT_EQ(read.calibration.before_vector, d.calibration.before_vector);
  EXPECT_EQ(read.calibration.after_vector, d.calibration.after_vector);
}

}  // namespace
}  // namespace poecal::pipeline
