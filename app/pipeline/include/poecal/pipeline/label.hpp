// `--label`: title, magnification and a scale bar burnt into a render. The
// bar's length comes from the camera here (pipeline sees both the renderer and
// the reports layer, which draws the text with cairo).
#pragma once

#include "poecal/render/camera.hpp"
#include "poecal/render/renderer.hpp"

#include <string>

namespace poecal::pipeline {

struct ScaleBar {
  double metres = 0;  // a round length: 1, 2 or 5 x 10^n
  double pixels = 0;  // its length in the image at the depth of the camera's target (the robot's middle)
  std::string text;   // "200 mm", "1 m"
};

/// The longest round length whose bar is at most a quarter of the image width.
ScaleBar scale_bar(const render::Camera& camera, int width, int height);

/// The render with the title in a band at the top, the magnification (when
/// not empty) and the scale bar in one at the bottom.
render::Image label_render(const render::Image& image, const std::string& title, const std::string& magnification,
                           const ScaleBar& bar);

}  // namespace poecal::pipeline
