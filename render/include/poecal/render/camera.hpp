// Views and automatic framing.
#pragma once

#include "poecal/core/lie.hpp"

#include <optional>
#include <span>
#include <string_view>

namespace poecal::render {

/// iso: from the front right, above; front: along +y (x to the right); side:
/// along -x (y to the right); top: down -z (x to the right); tool: iso
/// direction, close around the tool frames.
enum class View { iso, front, side, top, tool };

std::optional<View> parse_view(std::string_view name);
std::string_view view_name(View view);

/// A perspective camera: world z is up in the image except in the top view.
struct Camera {
  Vec3 eye = Vec3::Zero();
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  double fov_y = 0;  // radians
  double near = 0, far = 0;
};

/// The view matrix (world to eye) and the OpenGL projection of `camera` for
/// an image of width / height `aspect`.
Eigen::Matrix4d view_matrix(const Camera& camera);
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);

/// Where `p` falls in a width x height frame of `camera`: pixels from the top
/// left corner (x right, y down; pixel (i, j) covers [i, i+1) x [j, j+1));
/// none behind the camera.
std::optional<Eigen::Vector2d> project_to_image(const Camera& camera, const Vec3& p, int width, int height);

/// Unit vector from the target towards the eye.
Vec3 view_direction(View view);

/// The camera looking along `view` that shows every point, centred, with
/// `margin` (a fraction of the image) free at the tightest side.
Camera frame_points(std::span<const Vec3> points, View view, double aspect, double margin = 0.06);

}  // namespace poecal::render
