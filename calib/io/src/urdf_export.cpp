#include "poecal/io/urdf_export.hpp"

#include "poecal/core/auxiliary_frames.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace poecal {

namespace {

/// Below this cos(pitch) roll and yaw are one rotation about z: roll = 0.
constexpr double kGimbalLock = 1e-9;

/// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 rpy(const Mat3& R) {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  if (cp < kGimbalLock) {
    const double pitch = R(2, 0) < 0 ? M_PI / 2 : -M_PI / 2;
    return {0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  }
  return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), cp), std::atan2(R(1, 0), R(0, 0))};
}

std::string origin(const SE3& g) {
  const Vec3 a = rpy(g.R);
  return fmt::format(R"(<origin xyz="{:.17g} {:.17g} {:.17g}" rpy="{:.17g} {:.17g} {:.17g}"/>)", g.p.x(), g.p.y(),
                     g.p.z(), a.x(), a.y(), a.z());
}

bool has_urdf_names(const Model& model) { return model.urdf && model.urdf->joints.size() == model.joints.size(); }

/// The reference the URDF the model came from wrote (package://...), else the file.
std::string mesh_uri(const LinkVisual& v) {
  if (!v.uri.empty()) return v.uri;
  return std::filesystem::path(v.mesh).is_absolute() ? "file://" + v.mesh : v.mesh;
}

/// Joint i's frame at q = 0 and its axis in that frame. A model from a URDF
/// keeps that URDF's link frame with its origin moved onto the (calibrated)
/// axis, so the links stay where the user's tools expect them; other models
/// use the auxiliary frame, z along the axis.
struct JointFrame {
  SE3 frame;
  Vec3 axis;
};

JointFrame joint_frame(const Model& model, std::size_t i) {
  const Joint& j = model.joints[i];
  if (!has_urdf_names(model)) return {auxiliary_frame(j), Vec3::UnitZ()};
  SE3 g = model.urdf->joints[i].frame;
  const bool revolute = j.type == JointType::revolute;
  const Vec3 w = revolute ? Vec3(j.twist.head<3>()) : Vec3(j.twist.tail<3>());
  if (revolute) {
    const Vec3 p = joint_axis_point(j);
    g.p = p + (g.p - p).dot(w) * w;
  }
  return {g, g.R.transpose() * w};
}

std::string link_name(const Model& model, int link) {
  if (!has_urdf_names(model)) return fmt::format("link_{}", link);
  return link == 0 ? model.urdf->base_link : model.urdf->joints[static_cast<std::size_t>(link - 1)].link;
}

std::string joint_name(const Model& model, int joint) {
  if (!has_urdf_names(model)) return fmt::format("joint_{}", joint);
  return model.urdf->joints[static_cast<std::size_t>(joint - 1)].joint;
}

std::string visual_xml(const LinkVisual& v, const SE3& link_frame, std::size_t index) {
  std::string s = fmt::format(
      "    <visual>\n      {}\n      <geometry><mesh filename=\"{}\" scale=\"{:.17g} {:.17g} {:.17g}\"/></geometry>\n",
      origin(link_frame.inverse() * v.origin), mesh_uri(v), v.scale.x(), v.scale.y(), v.scale.z());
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
    const JointFrame g = joint_frame(model, static_cast<std::size_t>(i));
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
