#include "poecal/io/urdf_export.hpp"

#include "poecal/core/auxiliary_frames.hpp"
#include "poecal/io/urdf_model.hpp"
#include "urdf_frames.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace poecal {

namespace {

std::string origin(const SE3& g) {
  return fmt::format(R"(<origin xyz="{}" rpy="{}"/>)", detail::xyz_text(g.p), detail::xyz_text(detail::rpy(g.R)));
}

bool has_urdf_names(const Model& model) { return model.urdf && model.urdf->joints.size() == model.joints.size(); }

/// The reference the URDF the model came from wrote (package://...), else the file.
std::string mesh_uri(const LinkVisual& v) {
  if (!v.uri.empty()) return v.uri;
  return std::filesystem::path(v.mesh).is_absolute() ? "file://" + v.mesh : v.mesh;
}

/// Joint i's frame at q = 0 and its axis in that frame: a model from a URDF
/// keeps that URDF's link frames (calibrated_link_frame); other models use the
/// auxiliary frame, z along the axis.
detail::JointFrame joint_frame(const Model& model, std::size_t i) {
  const Joint& j = model.joints[i];
  if (!has_urdf_names(model)) return {auxiliary_frame(j), Vec3::UnitZ()};
  return detail::calibrated_link_frame(j, model.urdf->joints[i].frame);
}

std::string link_name(const Model& model, int link) {
  if (!has_urdf_names(model)) return fmt::format("link_{}", link);
  return link == 0 ? model.urdf->base_link : model.urdf->joints[static_cast<std::size_t>(link - 1)].link;
}

std::string joint_name(const Model& model, int joint) {
  if (!has_urdf_names(model)) return fmt::format("joint_{}", joint);
  return model.urdf->joints[static_cast<std::size_t>(joint - 1)].joint;
}

/// URDF's <geometry> element of the visual: the mesh or the primitive.
std::string geometry_xml(const LinkVisual& v) {
  switch (v.shape) {
    case VisualShape::box:
      return fmt::format("<box size=\"{:.17g} {:.17g} {:.17g}\"/>", v.size.x(), v.size.y(), v.size.z());
    case VisualShape::cylinder:
      return fmt::format("<cylinder radius=\"{:.17g}\" length=\"{:.17g}\"/>", v.size.x(), v.size.y());
    case VisualShape::sphere: return fmt::format("<sphere radius=\"{:.17g}\"/>", v.size.x());
    case VisualShape::mesh: break;
  }
  return fmt::format("<mesh filename=\"{}\" scale=\"{:.17g} {:.17g} {:.17g}\"/>", mesh_uri(v), v.scale.x(), v.scale.y(),
                     v.scale.z());
}

std::string visual_xml(const LinkVisual& v, const SE3& link_frame, std::size_t index) {
  std::string s = fmt::format("    <visual>\n      {}\n      <geometry>{}</geometry>\n",
                              origin(link_frame.inverse() * v.origin), geometry_xml(v));
  if (v.color)
    s += fmt::format("      <material name=\"poecal_visual_{}\"><color rgba=\"{} {} {} {}\"/></material>\n", index,
                     (*v.color)[0], (*v.color)[1], (*v.color)[2], (*v.color)[3]);
  return s + "    </visual>\n";
}

std::string link_xml(const Model& model, int link, const SE3& frame) {
  std::string body;
  for (std::size_t k = 0; k < model.visuals.size(); ++k)
    if (model.visuals[k].link == link) body += visual_xml(model.visuals[k], frame, k);
  const std::string name = link_name(model, link);
  if (body.empty()) return fmt::format("  <link name=\"{}\"/>\n", name);
  return fmt::format("  <link name=\"{}\">\n{}  </link>\n", name, body);
}

}  // namespace

UrdfOptions exported_urdf_chain(const Model& model) {
  if (!has_urdf_names(model)) return {"link_0", "tool", {}};
  std::string tip = model.urdf->tip_link;
  // The tip was the last joint's own link: the tool frame needs a link of its own.
  if (tip == model.urdf->joints.back().link || tip == model.urdf->base_link) tip += "_tool";
  return {model.urdf->base_link, tip, {}};
}

std::string model_to_urdf(const Model& model) {
  const UrdfOptions chain = exported_urdf_chain(model);
  std::string out = fmt::format("<?xml version=\"1.0\"?>\n<!-- written by poecal: POE model as a URDF; {} is {{S}}, {} "
                                "is {{T}} -->\n<robot name=\"{}\">\n",
                                chain.base_link, chain.tip_link, model.name);
  SE3 previous;  // g_{i-1}; {S} for the first joint
  out += link_xml(model, 0, previous);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[static_cast<std::size_t>(i)];
    const detail::JointFrame g = joint_frame(model, static_cast<std::size_t>(i));
    const bool revolute = j.type == JointType::revolute;
    out += link_xml(model, i + 1, g.frame);
    out += fmt::format("  <joint name=\"{0}\" type=\"{1}\">\n    <parent link=\"{2}\"/>\n    <child link=\"{3}\"/>\n"
                       "    {4}\n    <axis xyz=\"{5:.17g} {6:.17g} {7:.17g}\"/>\n    <limit lower=\"{8:.17g}\" "
                       "upper=\"{9:.17g}\" effort=\"0\" velocity=\"0\"/>\n"
                       "  </joint>\n",
                       joint_name(model, i + 1), revolute ? "revolute" : "prismatic", link_name(model, i),
                       link_name(model, i + 1), origin(previous.inverse() * g.frame), g.axis.x(), g.axis.y(),
                       g.axis.z(), j.limits.lower, j.limits.upper);
    previous = g.frame;
  }
  out += fmt::format("  <link name=\"{0}\"/>\n  <joint name=\"{0}_joint\" type=\"fixed\">\n    <parent link=\"{1}\"/>\n"
                     "    <child link=\"{0}\"/>\n    {2}\n  </joint>\n</robot>\n",
                     chain.tip_link, link_name(model, model.dof()), origin(previous.inverse() * model.home));
  return out;
}

}  // namespace poecal
