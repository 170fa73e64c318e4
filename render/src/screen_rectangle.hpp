// The pixels a box can reach in a frame, for the tiles a layer marks: its
// part in front of the near plane, projected. Plain arithmetic, no GL.
#pragma once

#include "composite.hpp"
#include "draw_list.hpp"

#include <Eigen/Core>

namespace poecal::render {

/// The box [lo, hi] (model coordinates) under `model_view_projection` (GL's
/// clip space) in a width x height frame, one pixel wider on each side for
/// the edge samples; empty when the box lies wholly outside one plane of the
/// view volume. A box reaching behind the camera (close-ups) is clipped at
/// the near plane rather than taken to cover the frame. The rectangle may
/// extend beyond the frame.
Rect box_rectangle(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix4d& model_view_projection,
                   int width, int height);

/// Marks the tiles the box [lo, hi] can reach: those of its outline (the
/// convex hull of its projection), which for a slanted link holds far fewer
/// tiles than its rectangle.
void mark_box_tiles(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix4d& model_view_projection,
                    TileMask& tiles, int width, int height);

/// The tiles a layer can touch, and each of its meshes' rectangle (to skip
/// the meshes outside a band: the UR5's real meshes are 96 000 triangles).
void mark_tiles(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view_projection, int width, int height,
                TileMask& tiles, std::vector<Rect>& rectangles);

}  // namespace poecal::render
