// The programs that shade meshes into the per-robot layers and resolve them.
#pragma once

#include "gl_objects.hpp"

namespace poecal::render {

/// Blinn-Phong with a key and a fill light fixed to the camera, so every view
/// is lit alike. Writes the sRGB colour and the opacity of the nearest surface.
GlProgram make_mesh_program();

/// The floor quad (floor.hpp): grid, contact shadow (a texture on unit 0),
/// faded edge; premultiplied.
GlProgram make_floor_program();

/// Resolves a multisampled colour and depth target (textures on units 0 and
/// 1) into a single-sampled one: draw 3 vertices, no attributes.
GlProgram make_resolve_program();

}  // namespace poecal::render
