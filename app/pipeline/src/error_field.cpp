// The error field's panels: one scene per panel, alike but for the marker
// colours, so that automatic framing gives both the same camera; the reports
// layer frames them with titles, colour bar and legend.
#include "poecal/pipeline/error_field.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/image/colormap.hpp"
#include "poecal/image/png.hpp"
#include "poecal/reports/error_field.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal::pipeline {

namespace {

constexpr render::Rgb kFieldRobotColor{0.78, 0.78, 0.78};
constexpr double kFieldRobotOpacity = 0.35;
constexpr double kFieldMarkerFraction = 0.013;  // of the diagonal of the robot's joints and the markers

double largest_value(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

render::Rgb field_color(double error, double top) {
  const image::Rgba8 c = image::viridis(error / top);
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

double field_marker_radius(const ErrorFieldData& d, const std::vector<SE3>& links) {
  Vec3 lo = links.front().p, hi = lo;
  auto grow = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const SE3& l : links) grow(l.p);
  for (const Vec3& p : d.calibration.positions) grow(p);
  if (d.verification)
    for (const Vec3& p : d.verification->positions) grow(p);
  return kFieldMarkerFraction * std::max((hi - lo).norm(), 1e-3);
}

render::Scene field_scene(const ErrorFieldData& d, bool after, double top) {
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
    }
  };
  add(d.calibration, render::MarkerShape::sphere);
  if (d.verification) add(*d.verification, render::MarkerShape::cube);
  scene.marker_radius = field_marker_radius(d, robot.links);
  return scene;
}

double field_largest(const ErrorFieldData& d, bool after) {
  double m = largest_value(after ? d.calibration.after : d.calibration.before);
  if (d.verification) m = std::max(m, largest_value(after ? d.verification->after : d.verification->before));
  return m;
}

std::string field_caption(const ErrorFieldData& d, double top) {
  return fmt::format(
      "Measured tool positions of the calibration set (spheres){}, coloured by position error on one scale "
      "(viridis, 0 to {:.3f} mm: the largest error before calibration); left the nominal model's errors, right "
      "the calibrated model's; the calibrated robot drawn faint at the representative pose of the {} set.",
      d.verification ? " and the verification set (cubes)" : "", top * 1e3,
      d.verification ? "verification" : "calibration");
}

}  // namespace

double error_field_scale(const ErrorFieldData& data) {
  const double top = field_largest(data, false);
  return top > 0 ? top : 1e-6;  // all exact: a micrometre keeps the map defined
}

ErrorFieldDrawing draw_error_field(const ErrorFieldData& d, const ErrorFieldOptions& o) {
  const double top = error_field_scale(d);
  std::optional<render::Renderer> own;
  render::Renderer& renderer = o.renderer ? *o.renderer : own.emplace();
  render::RenderOptions ro;
  ro.width = o.panel_width;
  ro.height = o.panel_height;
  const render::Scene before = field_scene(d, false, top), after = field_scene(d, true, top);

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
  RenderedFigure& f = out.figure;
  f.name = "error_field";
  f.title = "Error field";
  f.caption = field_caption(d, top);
  return drawing;
}

ErrorFieldFigure finish_error_field(ErrorFieldDrawing drawing) {
  ErrorFieldFigure out = std::move(drawing.figure);
  RenderedFigure& f = out.figure;
  f.image = reports::compose_error_field(drawing.panels);
  f.width = f.image.width;
  f.height = f.image.height;
  f.png = image::encode_png(f.image, {.compression_level = 1,
                                      .text = {{"Title", drawing.panels.title}, {"Description", f.caption}}});
  return out;
}

ErrorFieldFigure render_error_field(const ErrorFieldData& d, const ErrorFieldOptions& o) {
  return finish_error_field(draw_error_field(d, o));
}

}  // namespace poecal::pipeline
