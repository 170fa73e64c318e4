// The meshes of the renderer's own markers.
#pragma once

#include "poecal/render/mesh.hpp"

namespace poecal::render {

/// An arrow along +z from the origin to (0, 0, 1): a shaft and a cone head.
TriangleMesh arrow_mesh();

/// The unit sphere.
TriangleMesh sphere_mesh();

}  // namespace poecal::render
