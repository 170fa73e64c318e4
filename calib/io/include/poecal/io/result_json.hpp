// result.json (schema poecal.result/1): a calibration result with the renders
// written beside it and the published figures it is compared with.
#pragma once

#include "poecal/estimate/calibration.hpp"
#include "poecal/io/reference.hpp"

#include <string>
#include <vector>

namespace poecal {

/// A render of the robots that belongs to the result (written by the app's
/// render step), so that a report re-drawn from result.json can show it.
/// A colour of a figure and what it shows ("calibrated", "#0072b2").
struct ColorKey {
  std::string label;
  std::string color;  // sRGB, "#rrggbb"
};

struct RenderRecord {
  std::string file;  // relative to result.json's folder
  std::string title, caption;
  double magnification = 1;
  std::vector<ColorKey> legend;
};

std::string result_to_json(const CalibrationResult& result, const std::vector<RenderRecord>& renders = {},
                           const std::vector<Reference>& references = {});

}  // namespace poecal
