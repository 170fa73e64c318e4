// The floor of documentation figures: a plane at the robots' lowest point with
// a light grid, fading out around them, and a soft contact shadow: the robots'
// triangles seen from straight above, each covered texel darkened the more the
// nearer the surface is to the floor, then blurred (a projected silhouette, no
// shadow map: one pass on the CPU, the same bytes every run).
#pragma once

#include "poecal/core/lie.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace poecal::render {

struct GpuMesh;

struct FloorPlacement {
  Vec3 center = Vec3::Zero();  // on the floor, below the middle of the robots
  double half_size = 1;        // the floor is the square center +- half_size in x and y
  double grid = 0.1;           // metres between grid lines: 1, 2 or 5 x 10^n
};

/// Below `points` (the robots' mesh vertices), reaching well beyond them.
FloorPlacement place_floor(std::span<const Vec3> points);

/// The grid spacing for a scene of this size: about a twelfth of it, rounded
/// to 1, 2 or 5 x 10^n metres.
double grid_spacing(double size);

/// Darkness in [0, 1] per texel of a `texels` x `texels` grid over the floor
/// square (row 0 at -y), from the triangles of `meshes` placed by `models`.
std::vector<float> contact_shadow(const FloorPlacement& floor, const std::vector<const GpuMesh*>& meshes,
                                  const std::vector<Eigen::Matrix4d>& models, int texels);

/// Texels of the shadow map.
inline constexpr int kShadowTexels = 128;

}  // namespace poecal::render
