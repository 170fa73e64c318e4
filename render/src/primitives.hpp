// The meshes of the renderer's own markers.
#pragma once

#include "poecal/render/mesh.hpp"

namespace poecal::render {

/// An arrow along +z from the origin to (0, 0, 1): a shaft and a cone head.
TriangleMesh arrow_mesh();

/// The unit sphere.
TriangleMesh sphere_mesh();

// An error arrow's parts, scaled per arrow: the normals stay right under
// any scale (the renderer's normal matrix), the tessellation is that of the markers.

/// A closed cylinder of radius 1 along +z from 0 to 1.
TriangleMesh shaft_mesh();
/// A cone of base radius 1 at z = 0 (closed by a disc) and tip at (0, 0, 1).
TriangleMesh cone_mesh();

// URDF's primitives (LinkVisual), centred on their origin, at their size:
// the normals stay those of the shape, whatever its proportions.

/// A box of edge lengths size, along x, y and z.
TriangleMesh box_mesh(const Eigen::Vector3f& size);
/// A closed cylinder along z from -length/2 to length/2.
TriangleMesh cylinder_mesh(float radius, float length);
/// A sphere of this radius, finer than the marker sphere.
TriangleMesh sphere_mesh(float radius);

}  // namespace poecal::render
