#include "urdf_visuals.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

namespace poecal::detail {

namespace {

SE3 to_se3(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return {Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(),
          Vec3(pose.position.x, pose.position.y, pose.position.z)};
}

bool is_finite(const SE3& g) { return g.R.allFinite() && g.p.allFinite(); }

bool positive(double x) { return std::isfinite(x) && x > 0; }

/// One <visual> or <collision>: collision elements have no material.
struct Element {
  const urdf::Pose& origin;
  const urdf::Geometry& geometry;
  const urdf::Material* material = nullptr;
};

/// urdfdom keeps colours as floats: "0.1" is 0.10000000149 as a double. The
/// shortest decimal that reads back as the float is what the URDF wrote.
double as_written(float x) {
  const std::string text = fmt::format("{}", x);
  double d = x;
  std::from_chars(text.data(), text.data() + text.size(), d);
  return d;
}

/// A colour of its own: urdfdom resolves a material named at the robot's top
/// level; a material with a texture only leaves the mesh's own colours.
std::optional<Vec4> material_color(const urdf::Material* material) {
  if (!material || !material->texture_filename.empty()) return std::nullopt;
  const urdf::Color& c = material->color;
  return Vec4(as_written(c.r), as_written(c.g), as_written(c.b), as_written(c.a));
}

/// The primitive's kind and size, or a message saying which value is wrong.
std::optional<LinkVisual> primitive(const urdf::Geometry& g, std::string& wrong) {
  LinkVisual v;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
      v.shape = VisualShape::box;
      v.size = Vec3(d.x, d.y, d.z);
      if (!positive(d.x) || !positive(d.y) || !positive(d.z))
        wrong = fmt::format("box size ({}, {}, {}) is not three positive lengths", d.x, d.y, d.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      v.shape = VisualShape::cylinder;
      v.size = Vec3(c.radius, c.length, 0);
      if (!positive(c.radius) || !positive(c.length))
        wrong = fmt::format("cylinder radius {} and length {}: both must be positive", c.radius, c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const double r = static_cast<const urdf::Sphere&>(g).radius;
      v.shape = VisualShape::sphere;
      v.size = Vec3(r, 0, 0);
      if (!positive(r)) wrong = fmt::format("sphere radius {} is not positive", r);
      break;
    }
    default: return std::nullopt;
  }
  return v;
}

void add_element(const std::string& link, const PlacedLink& at, const SE3& S_from_root, const Element& e,
                 const MeshSearch& search, UrdfModel& out) {
  std::optional<LinkVisual> made;
  std::string what;  // for the messages
  if (e.geometry.type == urdf::Geometry::MESH) {
    const auto& mesh = static_cast<const urdf::Mesh&>(e.geometry);
    what = fmt::format("mesh '{}'", mesh.filename);
    std::string why;
    const std::optional<std::string> file = search.resolve(mesh.filename, why);
    if (!file) {
      out.warnings.push_back(fmt::format("{}: link '{}': {} {}; the link is drawn without it", search.source(), link,
                                         what, why));
      return;
    }
    made.emplace();
    made->mesh = *file;
    made->uri = mesh.filename;
    made->scale = Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  } else {
    std::string wrong;
    made = primitive(e.geometry, wrong);
    if (!made) return;
    if (!wrong.empty()) {
      out.warnings.push_back(fmt::format("{}: link '{}': {}; the link is drawn without it", search.source(), link,
                                         wrong));
      return;
    }
    what = "a primitive";
  }
  LinkVisual& v = *made;
  v.link = at.moving_with;
  v.origin = S_from_root * at.pose * to_se3(e.origin);
  v.color = material_color(e.material);
  if (!is_finite(v.origin) || !v.scale.allFinite() || (v.color && !v.color->allFinite())) {
    out.warnings.push_back(fmt::format("{}: link '{}': {} has a non-finite pose, scale or colour; the link is drawn "
                                       "without it",
                                       search.source(), link, what));
    return;
  }
  out.model.visuals.push_back(std::move(v));
}

}  // namespace

void add_link_visuals(const urdf::ModelInterface& urdf, const std::map<std::string, PlacedLink>& placed,
                      const SE3& S_from_root, UrdfGeometry geometry, const MeshSearch& search, UrdfModel& out) {
  for (const auto& [name, link] : urdf.links_) {
    const PlacedLink& at = placed.at(name);
    if (geometry == UrdfGeometry::collision) {
      for (const urdf::CollisionSharedPtr& c : link->collision_array)
        if (c && c->geometry) add_element(name, at, S_from_root, {c->origin, *c->geometry, nullptr}, search, out);
      continue;
    }
    for (const urdf::VisualSharedPtr& v : link->visual_array)
      if (v && v->geometry)
        add_element(name, at, S_from_root, {v->origin, *v->geometry, v->material.get()}, search, out);
  }
}

}  // namespace poecal::detail
