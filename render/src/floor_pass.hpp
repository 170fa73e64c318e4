// The floor's part of a frame. The floor has no edges to smooth (it fades
// out, and the shader draws its lines one pixel wide), so it is drawn without
// multisampling straight into the band's single-sampled target, which is
// read back as the frame's rearmost layer: resolving its samples cost more
// than drawing it.
#pragma once

#include "composite.hpp"
#include "draw_list.hpp"
#include "gl_objects.hpp"

#include <Eigen/Core>

#include <vector>

namespace poecal::render {

class FloorPass {
 public:
  /// The contact shadow of the list's robots: CPU work alone, which a frame
  /// runs on another thread while llvmpipe draws the robots.
  static std::vector<float> shadow_of(const DrawList& list);
  /// Uploads it for the frame's bands.
  void upload_shadow(const std::vector<float>& shade);
  /// Clears the bound framebuffer, all of it (llvmpipe clears a whole target
  /// tile by tile, a part of it pixel by pixel), and draws the floor in `r`.
  void draw_band(const DrawList& list, const Eigen::Matrix4d& view_projection, const Rect& r);

 private:
  GlProgram program_;  // made with the first floor
  GlTexture shadow_;
};

}  // namespace poecal::render
