// A label burnt into a render for standalone images (CI artifacts, `poecal
// render --label`): a band at the top with the title, one at the bottom with
// the magnification and a scale bar. The render itself is left alone outside
// the bands; the caller measures the bar (the reports layer sees no camera).
#pragma once

#include "poecal/image/image.hpp"

#include <string>

namespace poecal::reports {

struct ImageLabel {
  std::string title;
  std::string magnification;   // e.g. "deviations drawn 20x"; empty: none
  double scale_bar_px = 0;     // the bar's length in pixels; 0: no bar
  std::string scale_bar_text;  // its stated length, e.g. "200 mm"
};

/// The bands' heights in pixels for an image of this size: top [0, top),
/// bottom [height - bottom, height).
struct LabelBands {
  int top = 0, bottom = 0;
};
LabelBands label_bands(int width, int height);

/// Where the bar lands: pixel row of its middle, first column, length.
struct ScaleBarPlacement {
  int row = 0, x0 = 0, length = 0;
};
ScaleBarPlacement scale_bar_placement(int width, int height, double length_px);

/// `image` with the label drawn over its bands (translucent white under the
/// text, so the scene stays faintly visible). Throws std::runtime_error when
/// cairo fails.
image::Image burn_label(const image::Image& image, const ImageLabel& label);

}  // namespace poecal::reports
