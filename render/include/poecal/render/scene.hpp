// What a render shows: robots as link placements with the visuals they carry,
// tool-frame triads and measured points. No kinematics and no GL here: the
// placements come from poecal/core/kinematics.hpp, Renderer draws the scene.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/visual.hpp"
#include "poecal/render/colors.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal::render {

/// One robot at one configuration.
struct RobotInstance {
  std::string name;                 // for messages
  std::vector<SE3> links;           // P_0 .. P_n: each link's motion from q = 0
  std::vector<LinkVisual> visuals;  // visual v drawn at links[v.link] * v.origin
  std::optional<SE3> tool;          // the tool frame f(q), drawn as an axis triad
  std::optional<Rgb> color;         // every link in this colour; none: the meshes' own colours
  double opacity = 1;               // below 1 the robot is see-through (overlays)
  /// Also drawn as a silhouette outline in this colour, over the robots it
  /// coincides with (overlays: the actual robot under the calibrated one).
  std::optional<Rgb> outline;
};

/// sphere: a ball of the marker radius; cube: an axis-aligned cube of
/// half-edge 0.75 radius, so that at one point both show (the sphere through
/// the faces, the corners through the sphere).
enum class MarkerShape { sphere, cube };

/// A measured tool position (a small sphere), and its frame when measured.
struct Marker {
  Vec3 position = Vec3::Zero();
  std::optional<Mat3> orientation;  // drawn as a triad when given
  Rgb color = kMeasuredColor;
  MarkerShape shape = MarkerShape::sphere;
  /// Lit so that a surface facing the viewer shows `color` itself, no
  /// highlight: data colours then read against their colour bar.
  bool true_color = false;
  /// An arrow `*arrow` long (metres, magnified as the figure wants) from the
  /// marker's surface along it (its radius from `position`; a cube's
  /// half-edge): a shaft and a cone head, dark grey, lit like the marker.
  /// Shorter than its head it is the head alone, shortened to its length.
  std::optional<Vec3> arrow = std::nullopt;
};

/// Where a marker's arrow ends when markers are `radius` large (framing
/// scenes that must share a camera: Scene::framed_points); its position without one.
Vec3 arrow_tip(const Marker& marker, double radius);

struct Scene {
  std::vector<RobotInstance> robots;
  std::vector<Marker> markers;
  double triad_length = 0;   // metres; 0: 12% of the robots' size
  double marker_radius = 0;  // metres; 0: 1.5% of the robots' size
  /// A floor at the robots' lowest point, with a grid and a contact shadow
  /// (documentation figures; not in the tool close-up).
  bool floor = false;
  /// Built-in robots drawn with their real robot's meshes where installed
  /// (assets.hpp, real_look); false: the generated ones.
  bool real_looks = true;
  /// Points the automatic framing keeps in view besides what is drawn: scenes
  /// that must share a camera (the error field's panels) list each other's arrows.
  std::vector<Vec3> framed_points = {};
};

}  // namespace poecal::render
