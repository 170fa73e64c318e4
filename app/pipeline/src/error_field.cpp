// The error field's panels: one scene per panel, alike but for the marker
// colours and arrows, so that automatic framing gives both the same camera
// (each keeps the other's arrows in view); the reports layer frames them with
// titles, colour bar and legend.
#include "poecal/pipeline/error_field.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/image/colormap.hpp"
#include "poecal/image/png.hpp"
#include "poecal/record/result_json.hpp"
#include "poecal/reports/error_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

namespace poecal::pipeline {

namespace {

constexpr render::Rgb kFieldRobotColor{0.78, 0.78, 0.78};
constexpr double kFieldRobotOpacity = 0.35;
constexpr double kFieldMarkerFraction = 0.013;  // of the diagonal of the robot's joints and the markers
constexpr double kFieldArrowFraction = 0.1;     // auto: the longest arrow before calibration, of that diagonal

double largest_value(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

render::Rgb field_color(double error, double top) {
  const image::Rgba8 c = image::viridis(error / top);
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

/// The diagonal of the box around the robot's joints and the markers.
double field_size(const ErrorFieldData& d, const std::vector<SE3>& links) {
  Vec3 lo = links.front().p, hi = lo;
  auto grow = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const SE3& l : links) grow(l.p);
  for (const Vec3& p : d.calibration.positions) grow(p);
  if (d.verification)
    for (const Vec3& p : d.verification->positions) grow(p);
  return std::max((hi - lo).norm(), 1e-3);
}

/// Throws unless every set has error vectors before and after (arrows asked).
void require_vectors(const ErrorFieldData& d) {
  auto check = [](const ErrorFieldData::Set& set, std::string_view name) {
    const std::size_t n = set.positions.size();
    for (const auto& [vectors, when] : {std::pair{&set.before_vector, "before"}, std::pair{&set.after_vector, "after"}})
      if (vectors->size() != n)
        throw InputError(fmt::format("result.json has no '{}.per_pose.{}.{}' (written since the error arrows): "
                                     "calibrate again to draw them",
                                     name, when, record::kPositionVectorKey));
  };
  check(d.calibration, "calibration");
  if (d.verification) check(*d.verification, "verification");
}

/// factor 0: no arrows.
render::Scene field_scene(const ErrorFieldData& d, bool after, double top, double factor) {
  if (d.robot.visuals.empty())
    throw InputError(fmt::format("robot '{}' has no link meshes to draw: give them as \"visuals\" in its model file",
                                 d.robot.name));
  render::Scene scene;
  render::RobotInstance& robot = scene.robots.emplace_back();
  robot.name = d.robot.name;
  robot.links = link_placements(d.robot, d.q);
  robot.visuals = d.robot.visuals;
  robot.color = kFieldRobotColor;
  robot.opacity = kFieldRobotOpacity;
  auto add = [&](const ErrorFieldData::Set& set, render::MarkerShape shape) {
    for (std::size_t i = 0; i < set.positions.size(); ++i) {
      render::Marker& m = scene.markers.emplace_back();
      m.position = set.positions[i];
      m.color = field_color(after ? set.after[i] : set.before[i], top);
      m.shape = shape;
      m.true_color = true;
      if (factor > 0) m.arrow = factor * (after ? set.after_vector[i] : set.before_vector[i]);
    }
  };
  add(d.calibration, render::MarkerShape::sphere);
  if (d.verification) add(*d.verification, render::MarkerShape::cube);
  scene.marker_radius = kFieldMarkerFraction * field_size(d, robot.links);
  return scene;
}

/// Both panels keep every arrow's tip of both in view: one camera for both.
void frame_arrows(render::Scene& before, render::Scene& after) {
  std::vector<Vec3> tips;
  for (const render::Scene* s : {&before, &after})
    for (const render::Marker& m : s->markers)
      if (m.arrow) tips.push_back(render::arrow_tip(m, s->marker_radius));
  before.framed_points = tips;
  after.framed_points = std::move(tips);
}

double field_largest(const ErrorFieldData& d, bool after) {
  double m = largest_value(after ? d.calibration.after : d.calibration.before);
  if (d.verification) m = std::max(m, largest_value(after ? d.verification->after : d.verification->before));
  return m;
}

std::string field_caption(const ErrorFieldData& d, double top, double factor) {
  const std::string arrows =
      factor > 0 ? fmt::format("; arrows: each pose's error vector (measured minus model position) from its marker, "
                               "drawn {:g} times larger in both panels",
                               factor)
                 : "";
  return fmt::format(
      "Measured tool positions of the calibration set (spheres){}, coloured by position error on one scale "
      "(viridis, 0 to {:.3f} mm: the largest error before calibration); left the nominal model's errors, right "
      "the calibrated model's{}; the calibrated robot drawn faint at the representative pose of the {} set.",
      d.verification ? " and the verification set (cubes)" : "", top * 1e3, arrows,
      d.verification ? "verification" : "calibration");
}

double longest_vector(const std::vector<Vec3>& v) {
  double m = 0;
  for (const Vec3& x : v) m = std::max(m, x.norm());
  return m;
}

/// The largest 1, 2 or 5 x 10^n not above k.
double round_down(double k) {
  const double decade = std::pow(10.0, std::floor(std::log10(k)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= k * (1 + 1e-12)) return step * decade;
  return decade;
}

}  // namespace

double error_field_scale(const ErrorFieldData& data) {
  const double top = field_largest(data, false);
  return top > 0 ? top : 1e-6;  // all exact: a micrometre keeps the map defined
}

double error_arrow_factor(const ErrorFieldData& d) {
  double longest = longest_vector(d.calibration.before_vector);
  if (d.verification) longest = std::max(longest, longest_vector(d.verification->before_vector));
  if (!(longest > 0)) return 1;
  return round_down(kFieldArrowFraction * field_size(d, link_placements(d.robot, d.q)) / longest);
}

ErrorFieldDrawing draw_error_field(const ErrorFieldData& d, const ErrorFieldOptions& o) {
  const double top = error_field_scale(d);
  if (o.arrows) require_vectors(d);
  const double factor = !o.arrows ? 0 : *o.arrows > 0 ? *o.arrows : error_arrow_factor(d);
  std::optional<render::Renderer> own;
  render::Renderer& renderer = o.renderer ? *o.renderer : own.emplace();
  render::RenderOptions ro;
  ro.width = o.panel_width;
  ro.height = o.panel_height;
  render::Scene before = field_scene(d, false, top, factor), after = field_scene(d, true, top, factor);
  if (factor > 0) frame_arrows(before, after);

  ErrorFieldDrawing drawing;
  reports::ErrorFieldPanels& panels = drawing.panels;
  panels.title = "Error field: position error over the workspace";
  panels.before_title = fmt::format("Before calibration (largest {:.3f} mm)", field_largest(d, false) * 1e3);
  panels.after_title = fmt::format("After calibration (largest {:.3f} mm)", field_largest(d, true) * 1e3);
  std::vector<render::Image> images = renderer.render_each({before, after}, ro);  // the robot drawn once
  panels.before = std::move(images[0]);
  panels.after = std::move(images[1]);
  panels.scale_max_mm = top * 1e3;
  panels.scale_note = fmt::format("0 to {:.3f} mm: the largest error before calibration", top * 1e3);
  panels.verification = d.verification.has_value();
  if (factor > 0) panels.arrows_note = fmt::format("arrows: error x {:g}", factor);

  ErrorFieldFigure& out = drawing.figure;
  out.camera = renderer.camera(before, ro);
  const reports::ErrorFieldLayout layout = reports::error_field_layout(ro.width, ro.height);
  out.panel_width = ro.width;
  out.panel_height = ro.height;
  out.before_x = layout.before_x;
  out.after_x = layout.after_x;
  out.panel_y = layout.panel_y;
  out.scale_max_m = top;
  out.marker_radius_m = before.marker_radius;
  out.arrow_factor = factor;
  RenderedFigure& f = out.figure;
  f.name = "error_field";
  f.title = "Error field";
  f.caption = field_caption(d, top, factor);
  f.magnification = factor > 0 ? factor : 1;
  return drawing;
}

ErrorFieldFigure finish_error_field(ErrorFieldDrawing drawing) {
  ErrorFieldFigure out = std::move(drawing.figure);
  RenderedFigure& f = out.figure;
  f.image = reports::compose_error_field(drawing.panels);
  f.width = f.image.width;
  f.height = f.image.height;
  std::vector<std::pair<std::string, std::string>> text{{"Title", drawing.panels.title}, {"Description", f.caption}};
  if (out.arrow_factor > 0) text.emplace_back("Magnification", fmt::format("{:g}", out.arrow_factor));
  f.png = image::encode_png(f.image, {.compression_level = 1, .text = std::move(text)});
  return out;
}

ErrorFieldFigure render_error_field(const ErrorFieldData& d, const ErrorFieldOptions& o) {
  return finish_error_field(draw_error_field(d, o));
}

}  // namespace poecal::pipeline
