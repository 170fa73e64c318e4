#include "poecal/calib/urdf_export.hpp"

#include "poecal/calib/auxiliary_frames.hpp"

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

std::string mesh_uri(const std::string& mesh) {
  return std::filesystem::path(mesh).is_absolute() ? "file://" + mesh : mesh;
}

std::string visual_xml(const LinkVisual& v, const SE3& link_frame, std::size_t index) {
  std::string s = fmt::format("    <visual>\n      {}\n      <geometry><mesh filename=\"{}\" scale=\"{:.17g} {:.17g} {:.17g}\"/></geometry>\n",
                              origin(link_frame.inverse() * v.origin), mesh_uri(v.mesh), v.scale.x(), v.scale.y(),
                              v.scale.z());
  if (v.color)
    s += fmt::format("      <material name=\"poecal_visual_{}\"><color rgba=\"{} {} {} {}\"/></material>\n", index, (*v.color)[0],
                     (*v.color)[1], (*v.color)[2], (*v.color)[3]);
  return s + "    </visual>\n";
}

std::string link_xml(const Model& model, int link, const SE3& frame) {
  std::string body;
  for (std::size_t k = 0; k < model.visuals.size(); ++k)
    if (model.visuals[k].link == link) body += visual_xml(model.visuals[k], frame, k);
  if (body.empty()) return fmt::format("  <link name=\"link_{}\"/>\n", link);
  return fmt::format("  <link name=\"link_{}\">\n{}  </link>\n", link, body);
}

}  // namespace

std::string model_to_urdf(const Model& model) {
  std::string out = fmt::format("<?xml version=\"1.0\"?>\n<!-- written by poecal: {} -->\n<robot name=\"{}\">\n",
                                "POE model as a URDF; link_0 is {S}, tool is {T}", model.name);
  SE3 previous;  // g_{i-1}; {S} for the first joint
  out += link_xml(model, 0, previous);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[static_cast<std::size_t>(i)];
    const SE3 g = auxiliary_frame(j);
    const bool revolute = j.type == JointType::revolute;
    out += link_xml(model, i + 1, g);
    out += fmt::format(
        "  <joint name=\"joint_{0}\" type=\"{1}\">\n    <parent link=\"link_{2}\"/>\n    <child link=\"link_{0}\"/>\n"
        "    {3}\n    <axis xyz=\"0 0 1\"/>\n    <limit lower=\"{4:.17g}\" upper=\"{5:.17g}\" effort=\"0\" velocity=\"0\"/>\n"
        "  </joint>\n",
        i + 1, revolute ? "revolute" : "prismatic", i, origin(previous.inverse() * g), j.limits.lower, j.limits.upper);
    previous = g;
  }
  out += fmt::format("  <link name=\"tool\"/>\n  <joint name=\"tool_joint\" type=\"fixed\">\n    <parent link=\"link_{}\"/>\n"
                     "    <child link=\"tool\"/>\n    {}\n  </joint>\n</robot>\n",
                     model.dof(), origin(previous.inverse() * model.home));
  return out;
}

}  // namespace poecal
