// The figures of a calibration: nominal, actual and calibrated robots at one
// configuration, their deviations magnified, as PNG files for the report.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/render/colors.hpp"
#include "poecal/render/renderer.hpp"
#include "poecal/render/scene.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace poecal::render {

/// What to compare with the nominal robot.
struct Comparison {
  const Model* actual = nullptr;      // the simulated truth, when known
  const Model* calibrated = nullptr;  // the identified model
  /// The calibrated model's minimal parameters: with them the magnified model
  /// is MinimalModel(nominal).actual_model(k eta) (magnify.hpp).
  const Eigen::VectorXd* calibrated_eta = nullptr;
  /// For measured data without a true model: the tool as measured at these
  /// joint values, a sphere (and a triad when the orientation was measured).
  std::optional<Vec3> measured_position;
  std::optional<Mat3> measured_orientation;
};

/// The robots of `comparison` at q, each in its role's colour (colors.hpp),
/// deviations from the nominal magnified k times, all drawn with the
/// nominal's meshes. The nominal alone is drawn opaque in its meshes' own
/// colours; with others every robot is see-through.
Scene comparison_scene(const Model& nominal, const Comparison& comparison, const Eigen::Ref<const Eigen::VectorXd>& q,
                       double k);

/// The roles shown in a comparison scene, in the order of its robots and
/// markers: the legend of its figure.
std::vector<Role> comparison_roles(const Comparison& comparison);

/// "nominal (grey), actual (vermilion) and calibrated (blue) ...; deviations
/// from the nominal drawn 200 times larger".
std::string comparison_caption(const Model& nominal, const Comparison& comparison, const Eigen::Ref<const Eigen::VectorXd>& q,
                               double k);

struct RenderedFigure {
  std::string name;     // file stem, e.g. "robot_overlay_iso"
  std::string title;
  std::string caption;  // names the colours and the magnification
  double magnification = 1;
  std::vector<Role> legend;
  int width = 0, height = 0;
  std::string png;      // the file's bytes
  Image image;          // its pixels
};

struct FigureOptions {
  int width = 1280, height = 960;
  Background background = Background::white;
  const Eigen::VectorXd* calibrated_eta = nullptr;
  std::optional<Vec3> measured_position;
  std::optional<Mat3> measured_orientation;
  bool side_by_side = true;  // also the robots side by side (one more frame)
  /// A renderer to draw with, prepared by prepare_calibration_figures; null:
  /// a new one.
  Renderer* renderer = nullptr;
};

/// What render_calibration_figures will need of `renderer` for robots drawn
/// with the meshes of `nominal` (Renderer::prepare), while the calibration
/// that they show is still running: on a thread of its own.
void prepare_calibration_figures(Renderer& renderer, const Model& nominal, const FigureOptions& options = {});

/// The report's renders at joint values q: the overlay in the iso view, the
/// tool close-up, and the robots side by side. magnify <= 0 picks
/// suggested_magnification. `actual` may be null (measured data).
std::vector<RenderedFigure> render_calibration_figures(const Model& nominal, const Model* actual,
                                                       const Model& calibrated, const Eigen::VectorXd& q,
                                                       double magnify, const FigureOptions& options = {});

}  // namespace poecal::render
