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

namespace poecal::render {

class FloorPass {
 public:
  /// The contact shadow of the list's robots, for the frame's bands.
  void upload_shadow(const DrawList& list);
  /// Clears `r` of the bound framebuffer and draws the floor there.
  void draw_band(const DrawList& list, const Eigen::Matrix4d& view_projection, const Rect& r);

 private:
  GlProgram program_;  // made with the first floor
  GlTexture shadow_;
};

}  // namespace poecal::render
