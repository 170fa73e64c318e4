// Internal: a URDF's <visual> or <collision> elements as LinkVisuals, meshes
// and primitives, with their colours.
#pragma once

#include "poecal/io/urdf_model.hpp"
#include "urdf_meshes.hpp"

#include <urdf_model/model.h>

#include <map>
#include <string>

namespace poecal::detail {

/// Where a link is drawn: its pose in the URDF's root frame with the chain at
/// q = 0 and the joints off the chain at their values, and 1 + the last chain
/// joint above it (0: the base).
struct PlacedLink {
  SE3 pose;
  int moving_with = 0;
};

/// Every link's visuals (or collision shapes) into out.model.visuals; what
/// cannot be drawn (a missing mesh, a size that is not positive) is a warning
/// naming the file and the link, and left out.
void add_link_visuals(const urdf::ModelInterface& urdf, const std::map<std::string, PlacedLink>& placed,
                      const SE3& S_from_root, UrdfGeometry geometry, const MeshSearch& search, UrdfModel& out);

}  // namespace poecal::detail
