// Writing JSON model files: the DH table a model came from, when it still
// describes the model, else its POE form; visuals and URDF names after.
#include "poecal/io/model_file.hpp"

#include "model_file_keys.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace poecal {

namespace {

using ordered_json = nlohmann::ordered_json;

// Tighter than any real geometry change (calibrations move axes by 1e-5 and
// more), looser than the rounding of copying a model around.
constexpr double kDhMatchTolerance = 1e-12;

ordered_json vec_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  ordered_json out = ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

ordered_json pose_json(const SE3& g) {
  return {{"position", vec_json(g.p)}, {"quaternion", vec_json(quaternion_from_rotation(g.R))}};
}

ordered_json limits_json(const JointLimits& limits) { return {limits.lower, limits.upper}; }

std::string_view joint_type_name(JointType type) { return type == JointType::revolute ? "revolute" : "prismatic"; }

ordered_json dh_joint_json(const DhJoint& j) {
  return {{"type", joint_type_name(j.type)},
          {"a", j.a},
          {"alpha", j.alpha},
          {"d", j.d},
          {"offset", j.offset},
          {"sign", j.sign},
          {"limits", limits_json(j.limits)}};
}

ordered_json poe_joint_json(const Joint& j) {
  ordered_json out = {{"type", joint_type_name(j.type)}};
  if (j.type == JointType::revolute) {
    out["axis"] = vec_json(j.twist.head<3>());
    out["point"] = vec_json(joint_axis_point(j));
  } else {
    out["axis"] = vec_json(j.twist.tail<3>());
  }
  out["limits"] = limits_json(j.limits);
  return out;
}

ordered_json model_header_json(const Model& model, std::string_view convention) {
  return {{"schema", kModelSchema}, {"name", model.name}, {"convention", convention}};
}

ordered_json dh_model_json(const Model& model, const DhTable& table) {
  ordered_json out = model_header_json(model, table.convention == DhConvention::standard ? "dh" : "mdh");
  out["joints"] = ordered_json::array();
  for (const DhJoint& j : table.joints) out["joints"].push_back(dh_joint_json(j));
  out["base"] = pose_json(table.base);
  out["tool"] = pose_json(table.tool);
  return out;
}

ordered_json poe_model_json(const Model& model) {
  ordered_json out = model_header_json(model, "poe");
  out["joints"] = ordered_json::array();
  for (const Joint& j : model.joints) out["joints"].push_back(poe_joint_json(j));
  out["home"] = pose_json(model.home);
  return out;
}

ordered_json visuals_json(const std::vector<LinkVisual>& visuals) {
  ordered_json out = ordered_json::array();
  namespace key = detail::visual_key;
  const auto k = [](std::string_view name) { return std::string(name); };
  for (const LinkVisual& v : visuals) {
    ordered_json item = {{k(key::link), v.link}};
    switch (v.shape) {
      case VisualShape::mesh: item[k(key::mesh)] = v.mesh; break;
      case VisualShape::box: item[k(key::box)] = vec_json(v.size); break;
      case VisualShape::cylinder:
        item[k(key::cylinder)] = {{k(key::radius), v.size.x()}, {k(key::length), v.size.y()}};
        break;
      case VisualShape::sphere: item[k(key::sphere)] = {{k(key::radius), v.size.x()}}; break;
    }
    item[k(key::origin)] = pose_json(v.origin);
    if (v.shape == VisualShape::mesh) item[k(key::scale)] = vec_json(v.scale);
    if (v.color) item[k(key::color)] = vec_json(*v.color);
    if (v.shape == VisualShape::mesh && !v.uri.empty()) item[k(key::uri)] = v.uri;
    out.push_back(std::move(item));
  }
  return out;
}

ordered_json masses_json(const std::vector<PointMass>& masses) {
  namespace key = detail::load_key;
  const auto k = [](std::string_view name) { return std::string(name); };
  ordered_json out = ordered_json::array();
  for (const PointMass& m : masses)
    out.push_back({{k(key::link), m.link}, {k(key::mass), m.mass}, {k(key::centre), vec_json(m.centre)}});
  return out;
}

ordered_json compliance_json(const Compliance& c) {
  namespace key = detail::load_key;
  const auto k = [](std::string_view name) { return std::string(name); };
  ordered_json out = {{k(key::k), c.k}, {k(key::gravity), vec_json(c.loading.gravity)}};
  if (c.loading.payload)
    out[k(key::payload)] = {{k(key::mass), c.loading.payload->mass},
                            {k(key::centre), vec_json(c.loading.payload->centre)}};
  return out;
}

bool nearly_equal(const SE3& a, const SE3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() <= kDhMatchTolerance;
}

/// A model whose twists were changed after it was made from a table (an
/// identified model) still carries that table; writing it would silently turn
/// the file back into the nominal robot.
bool dh_table_describes(const Model& model, const DhTable& table) {
  const Model rebuilt = model_from_dh(model.name, table);
  if (rebuilt.dof() != model.dof() || !nearly_equal(rebuilt.home, model.home)) return false;
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& a = rebuilt.joints[i];
    const Joint& b = model.joints[i];
    if (a.type != b.type || a.limits.lower != b.limits.lower || a.limits.upper != b.limits.upper ||
        (a.twist - b.twist).cwiseAbs().maxCoeff() > kDhMatchTolerance)
      return false;
  }
  return true;
}

/// JSON has no inf or NaN (nlohmann writes null), so such a model would make
/// a file that cannot be read back.
bool is_finite(const Model& model) {
  bool finite = model.home.matrix().allFinite();
  for (const Joint& j : model.joints)
    finite = finite && j.twist.allFinite() && std::isfinite(j.limits.lower) && std::isfinite(j.limits.upper);
  return finite;
}

}  // namespace

std::string model_to_json(const Model& model) {
  if (!is_finite(model))
    throw std::invalid_argument(fmt::format("model_to_json: model '{}' has a non-finite twist, home pose or limit",
                                            model.name));
  const bool write_dh = model.dh && dh_table_describes(model, *model.dh);
  ordered_json out = write_dh ? dh_model_json(model, *model.dh) : poe_model_json(model);
  if (!model.visuals.empty()) out["visuals"] = visuals_json(model.visuals);
  if (model.urdf) {
    ordered_json joints = ordered_json::array();
    for (const UrdfJointName& j : model.urdf->joints)
      joints.push_back({{"name", j.joint}, {"link", j.link}, {"frame", pose_json(j.frame)}});
    out["urdf"] = {{"base_link", model.urdf->base_link}, {"tip_link", model.urdf->tip_link}, {"joints", joints}};
  }
  if (!model.masses.empty()) out[std::string(detail::load_key::masses)] = masses_json(model.masses);
  if (model.compliance) out[std::string(detail::load_key::compliance)] = compliance_json(*model.compliance);
  return out.dump(2) + "\n";
}

}  // namespace poecal
