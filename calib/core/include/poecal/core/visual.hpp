// What a robot looks like: the meshes drawn with its links. A model carries
// them (model.hpp); a render places them where the kinematics puts each link.
#pragma once

#include "poecal/core/lie.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace poecal {

/// A mesh drawn with one link of a robot. Link i's mesh is placed at
/// exp(hat(xi_1) q_1) ... exp(hat(xi_i) q_i) origin, so a calibrated or actual
/// model moves the same meshes with its own twists. Paths starting with
/// "assets://" name files in poecal's assets folder (the built-in robots);
/// model files resolve other relative paths against their own folder.
inline constexpr std::string_view kAssetsScheme = "assets://";

struct LinkVisual {
  int link = 0;  // 0: the base; i: moves with joint i
  std::string mesh;
  SE3 origin;  // pose of the mesh in {S} at q = 0
  Vec3 scale = Vec3::Ones();
  std::optional<Vec4> color;  // RGBA in [0, 1], instead of the mesh's own colours
  std::string uri{};          // the mesh as a URDF named it ("package://..."), kept by URDF export; else empty
};

}  // namespace poecal
