// What a render shows: robots placed by their own kinematics, tool-frame
// triads and measured points. No GL here; Renderer draws it.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/render/colors.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace poecal::render {

/// One robot at one configuration, drawn with `model.visuals`.
struct RobotInstance {
  Model model;
  Eigen::VectorXd joints;
  std::optional<Rgb> color;  // every link in this colour; none: the meshes' own colours
  double opacity = 1;        // below 1 the robot is see-through (overlays)
  bool tool_frame = true;    // f(q) drawn as an axis triad
};

/// A measured tool position (a small sphere), and its frame when measured.
struct Marker {
  Vec3 position = Vec3::Zero();
  std::optional<Mat3> orientation;  // drawn as a triad when given
  Rgb color = kMeasuredColor;
};

struct Scene {
  std::vector<RobotInstance> robots;
  std::vector<Marker> markers;
  double triad_length = 0;   // metres; 0: 12% of the robots' size
  double marker_radius = 0;  // metres; 0: 1.5% of the robots' size
};

/// P_0 = I and P_i = exp(hat(xi_1) q_1) ... exp(hat(xi_i) q_i), i = 1..n: the
/// motion of link i from q = 0 (METHOD.md, Nominal model), which carries its
/// visuals: link i's mesh is drawn at P_i origin.
std::vector<SE3> link_motions(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace poecal::render
