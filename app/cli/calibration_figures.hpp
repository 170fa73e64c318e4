// The render step of `calibrate` and `demo`: the nominal, actual and
// calibrated robots at one representative configuration of the data.
#pragma once

#include "poecal/estimate/calibration.hpp"
#include "poecal/render/figures.hpp"

#include <future>
#include <memory>
#include <vector>

namespace poecal::app {

/// The pose whose error before calibration is the median of its set: neither
/// the best case nor the worst.
std::size_t representative_pose(const SetReport& set);

/// The overlay (iso view) and the tool close-up at that pose of `shown`, deviations magnified automatically. Without `actual`, the
/// measured tool pose is drawn in its place.
std::vector<render::RenderedFigure> render_result_figures(const CalibrationResult& result, const MeasurementSet& shown,
                                                          const SetReport& shown_errors, const Model* actual,
                                                          render::Renderer* renderer = nullptr);

/// A renderer made and prepared for the figures of `nominal`'s calibration on
/// a thread of its own, so that the GL context, the meshes and the shaders
/// are ready when the calibration is: get() waits for it, and rethrows what
/// making it threw.
std::future<std::unique_ptr<render::Renderer>> prepare_renderer(Model nominal);

}  // namespace poecal::app
