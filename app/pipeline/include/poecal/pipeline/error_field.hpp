// The error-field figure (figures/error_field.png): the calibrated robot,
// faint, at the representative pose, and every measured tool position of both
// sets coloured by its position error, before and after calibration side by
// side with one camera and one colour scale, and optionally each pose's error
// vector as an arrow, magnified. Drawn from result.json's record
// and the calibrated model alone, so that `poecal render --result` redraws
// the bytes `poecal calibrate` wrote.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/pipeline/figures.hpp"
#include "poecal/record/result_record.hpp"
#include "poecal/render/camera.hpp"
#include "poecal/render/renderer.hpp"
#include "poecal/reports/error_field.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

/// What the figure shows, in metres and the measurement frame.
struct ErrorFieldData {
  struct Set {
    std::vector<Vec3> positions;        // measured tool positions
    std::vector<double> before, after;  // position errors, one per position
    /// Error vectors (measured minus model position), one per position; empty
    /// when the record lacks them (files older than the arrows).
    std::vector<Vec3> before_vector, after_vector;
  };
  Model robot;  // the calibrated model, drawn with its own visuals
  Eigen::VectorXd q;
  Set calibration;
  std::optional<Set> verification;
};

/// From result.json's record and the calibrated model; the robot is drawn at
/// the representative pose of the verification set, else of the calibration
/// set. InputError naming the key when the record lacks the figure's data
/// (files older than it), or when it does not fit the model.
ErrorFieldData error_field_data(const record::ResultRecord& record, Model calibrated);

/// The same from the calibration itself, as its result.json and
/// calibrated.json will hold it (the model through its JSON text): what
/// calibrate draws is what `render --result` will.
ErrorFieldData error_field_data(const CalibrationResult& result, const MeasurementSet& calibration,
                                const MeasurementSet* verification);

/// Fills the record's measured positions and representative poses from the
/// sets the calibration read (in the order of its per-pose errors).
void add_error_field_data(record::ResultRecord& record, const MeasurementSet& calibration,
                          const MeasurementSet* verification);

struct ErrorFieldFigure {
  RenderedFigure figure;  // name "error_field"; png carries title and caption as tEXt chunks
  render::Camera camera;  // of both panels
  int panel_width = 0, panel_height = 0;
  int before_x = 0, after_x = 0, panel_y = 0;  // the panels' top left corners in the figure
  double scale_max_m = 0;                      // the colour map's top
  double marker_radius_m = 0;
  double arrow_factor = 0;  // the arrows' magnification; 0: no arrows
};

/// Each panel is panel_width x panel_height pixels; the figure adds titles,
/// the colour bar and the legend around them.
struct ErrorFieldOptions {
  int panel_width = 800, panel_height = 600;
  render::Renderer* renderer = nullptr;  // null: a new one
  /// Error arrows: none, 0 (auto: error_arrow_factor) or the factor. Data
  /// without error vectors is then an InputError naming the key.
  std::optional<double> arrows = std::nullopt;
};

/// The colour scale's top: the largest error before calibration of either set.
double error_field_scale(const ErrorFieldData& data);

/// `--error-arrows auto`: the largest factor 1, 2 or 5 x 10^n that keeps the
/// longest arrow before calibration within a tenth of the figure's size (the
/// diagonal of the box around the robot's joints and the markers, which the
/// marker radius is a fraction of); 1 when no error before calibration is
/// above zero.
double error_arrow_factor(const ErrorFieldData& data);

ErrorFieldFigure render_error_field(const ErrorFieldData& data, const ErrorFieldOptions& options = {});

/// render_error_field in two steps: the panels, drawn with the renderer (on
/// its thread), then the figure's layout and PNG, on any thread, so that they
/// can run while the renderer draws something else.
struct ErrorFieldDrawing {
  reports::ErrorFieldPanels panels;
  ErrorFieldFigure figure;  // all but the figure's pixels and PNG
};
ErrorFieldDrawing draw_error_field(const ErrorFieldData& data, const ErrorFieldOptions& options = {});
ErrorFieldFigure finish_error_field(ErrorFieldDrawing drawing);

}  // namespace poecal::pipeline
