// The two programs of a frame: shading meshes into per-robot layers, and
// compositing the layers by depth.
#pragma once

#include "gl_objects.hpp"

namespace poecal::render {

/// Blinn-Phong with a key and a fill light fixed to the camera, so every view
/// is lit alike. Writes the sRGB colour and the opacity of the nearest surface.
GlProgram make_mesh_program();

/// Per pixel: the resolved layers sorted by depth (a sorting network over
/// `layers` registers: no dynamic indexing, which llvmpipe runs slowly) and
/// blended front to back over the background. Writes premultiplied alpha, as
/// cairo's ARGB32 wants it.
GlProgram make_composite_program(int layers);

/// At most this many layers (robots plus one for triads and markers).
inline constexpr int kMaxLayers = 8;

}  // namespace poecal::render
