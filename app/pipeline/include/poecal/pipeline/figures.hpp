// The renders of a calibration: the nominal, actual and calibrated robots at
// one representative configuration of the data, their deviations magnified,
// as PNG files with title, caption and legend for result.json and the report.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/render/colors.hpp"
#include "poecal/render/renderer.hpp"

#include <Eigen/Core>

#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

struct RenderedFigure {
  std::string name;  // file stem, e.g. "robot_overlay_iso"
  std::string title;
  std::string caption;  // names the colours and the magnification
  double magnification = 1;
  std::vector<render::Role> legend;
  int width = 0, height = 0;
  std::string png;      // the file's bytes
  render::Image image;  // its pixels
};

struct FigureOptions {
  int width = 1280, height = 960;
  render::Background background = render::Background::white;
  const Eigen::VectorXd* calibrated_eta = nullptr;
  std::optional<Vec3> measured_position;
  std::optional<Mat3> measured_orientation;
  bool side_by_side = true;  // also the robots side by side (one more frame)
  /// A renderer to draw with, prepared by prepare_calibration_figures; null:
  /// a new one.
  render::Renderer* renderer = nullptr;
};

/// What render_calibration_figures will need of `renderer` for robots drawn
/// with the meshes of `nominal` (Renderer::prepare), while the calibration
/// that they show is still running: on a thread of its own.
void prepare_calibration_figures(render::Renderer& renderer, const Model& nominal, const FigureOptions& options = {});

/// The report's renders at joint values q: the overlay in the iso view, the
/// tool close-up, and the robots side by side. magnify <= 0 picks
/// suggested_magnification. `actual` may be null (measured data).
std::vector<RenderedFigure> render_calibration_figures(const Model& nominal, const Model* actual,
                                                       const Model& calibrated, const Eigen::VectorXd& q,
                                                       double magnify, const FigureOptions& options = {});

/// The pose whose error before calibration is the median of its set: neither
/// the best case nor the worst.
std::size_t representative_pose(const SetReport& set);
/// The same rule on a set's errors before calibration (0 when empty).
std::size_t median_error_pose(const std::vector<double>& errors_before);

/// The overlay (iso view) and the tool close-up at that pose of `shown`,
/// deviations magnified automatically. Without `actual`, the measured tool
/// pose is drawn in its place.
std::vector<RenderedFigure> render_result_figures(const CalibrationResult& result, const MeasurementSet& shown,
                                                  const SetReport& shown_errors, const Model* actual,
                                                  render::Renderer* renderer = nullptr);

/// A renderer made and prepared for the figures of `nominal`'s calibration on
/// a thread of its own, so that the GL context, the meshes and the shaders
/// are ready when the calibration is: get() waits for it, and rethrows what
/// making it threw.
std::future<std::unique_ptr<render::Renderer>> prepare_renderer(Model nominal);

}  // namespace poecal::pipeline
