// The program that shades meshes into the per-robot layers.
#pragma once

#include "gl_objects.hpp"

namespace poecal::render {

/// Blinn-Phong with a key and a fill light fixed to the camera, so every view
/// is lit alike. Writes the sRGB colour and the opacity of the nearest surface.
GlProgram make_mesh_program();

}  // namespace poecal::render
