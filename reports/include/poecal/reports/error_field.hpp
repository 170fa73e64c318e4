// The error-field figure's flat part: the two renders the render step made
// (before and after calibration, one camera) side by side under their titles,
// a colour bar in mm of the viridis scale (poecal/image/colormap.hpp) and the
// legend of the marker shapes (and of the error arrows, with their factor),
// drawn with cairo around the pixels it is given.
#pragma once

#include "poecal/image/image.hpp"

#include <string>

namespace poecal::reports {

struct ErrorFieldPanels {
  std::string title;
  std::string before_title, after_title;
  image::Image before, after;  // the same size
  double scale_max_mm = 1;     // the colour bar's top: the map's t = 1
  std::string scale_note;      // under the bar: what its top is
  bool verification = true;    // the legend shows the verification marker
  std::string arrows_note;     // under the legend beside an arrow ("arrows: error x 200"); empty: no arrows
};

/// Where the panels land in the figure: its size, each panel's top left corner.
struct ErrorFieldLayout {
  int width = 0, height = 0;
  int before_x = 0, after_x = 0, panel_y = 0;
};

ErrorFieldLayout error_field_layout(int panel_width, int panel_height);

/// The figure, opaque, on white; the same panels give the same pixels.
/// Throws std::runtime_error when cairo fails.
image::Image compose_error_field(const ErrorFieldPanels& panels);

}  // namespace poecal::reports
