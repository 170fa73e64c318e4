// What a robot looks like: the meshes and shapes drawn with its links. A model
// carries them (model.hpp); a render places them where the kinematics puts each link.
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

/// What a visual draws: a mesh file, or one of URDF's primitive shapes, each
/// centred on the visual's origin (URDF 1.0, <geometry>).
enum class VisualShape {
  mesh,      // the file `mesh`, scaled by `scale`
  box,       // edge lengths size = (x, y, z)
  cylinder,  // size = (radius, length, 0), the axis along z
  sphere,    // size = (radius, 0, 0)
};

/// A kind and its parameters rather than a variant: the mesh fields stay where
/// the built-in robots and model files have always put them.
struct LinkVisual {
  int link = 0;               // 0: the base; i: moves with joint i
  std::string mesh;           // the mesh file (shape mesh); empty for the primitives
  SE3 origin;                 // pose of the mesh or shape in {S} at q = 0
  Vec3 scale = Vec3::Ones();  // of the mesh; the primitives carry their size instead
  std::optional<Vec4> color;  // RGBA in [0, 1], instead of the mesh's own colours (primitives: grey)
  std::string uri{};          // the mesh as a URDF named it ("package://..."), kept by URDF export; else empty
  VisualShape shape = VisualShape::mesh;
  Vec3 size = Vec3::Zero();  // of a primitive, as VisualShape says; zero for meshes
};

/// A primitive visual of `link` (shape box, cylinder or sphere; size as VisualShape says).
inline LinkVisual primitive_visual(int link, VisualShape shape, const Vec3& size, const SE3& origin) {
  LinkVisual v;
  v.link = link;
  v.shape = shape;
  v.size = size;
  v.origin = origin;
  return v;
}

}  // namespace poecal
