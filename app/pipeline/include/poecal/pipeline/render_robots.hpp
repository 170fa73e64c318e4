// `poecal render`: the nominal robot, and the actual and calibrated models
// given, at given joint values, into one PNG file.
#pragma once

#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"
#include "poecal/render/renderer.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

struct RenderCommandOptions {
  RobotSource robot;
  std::string actual;                         // model file; empty: none
  std::string calibrated;                     // model file; empty: none
  std::optional<std::vector<double>> joints;  // one per joint; none: all zero
  double magnify = 0;                         // > 0: the factor; 0: suggested_magnification
  render::RenderOptions render;
  std::string out;  // PNG file
  /// --result with --error-field: the error-field figure of that result.json,
  /// with calibrated.json beside it for the robot; no --robot then.
  std::string result;
  bool error_field = false;
  std::optional<double> error_arrows;  // --error-arrows with --error-field: none, 0 (auto) or the factor
  /// Burns a title, the magnification and a scale bar into the image (label.hpp).
  bool label = false;
};

struct RenderRun {
  double magnification = 1;
  std::string caption;
};

/// Refuses (UsageError) an --out that is one of the files it reads, and
/// --error-field without --result (or the other way round). A result.json
/// older than the error field's keys is an InputError naming the key.
RenderRun run_render(const RenderCommandOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
