#include "poecal/pipeline/comparison.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/magnify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace poecal::pipeline {

using render::Role;

namespace {

// See-through enough that the other robots show through the nominal, opaque
// enough that each colour stays recognisable where two overlap.
constexpr double kNominalOpacity = 0.45;
constexpr double kComparedOpacity = 0.62;

std::string_view color_name(Role role) {
  switch (role) {
    case Role::nominal: return "grey";
    case Role::actual: return "vermilion";
    case Role::calibrated: return "blue";
    case Role::measured: return "orange";
  }
  return "";
}

/// "#0072b2": the sRGB colour as result.json's legends write it.
std::string hex_color(Role role) {
  const render::Rgb c = render::role_color(role);
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

std::string format_factor(double k) {
  return std::abs(k - std::round(k)) < 1e-9 ? fmt::format("{}", std::llround(k)) : fmt::format("{:g}", k);
}

/// The model at q, placed by its own kinematics, drawn with its meshes or,
/// when it has none (an identified model), the nominal's.
render::RobotInstance instance(const Model& model, const Model& nominal, const Eigen::Ref<const Eigen::VectorXd>& q,
                               Role role, double opacity) {
  render::RobotInstance r;
  r.name = model.name;
  r.links = link_placements(model, q);
  r.visuals = model.visuals.empty() ? nominal.visuals : model.visuals;
  r.tool = forward_kinematics(model, q);
  r.color = render::role_color(role);
  r.opacity = opacity;
  return r;
}

void check_compatible(const Model& nominal, const Model* other, std::string_view what) {
  if (!other) return;
  if (other->dof() != nominal.dof())
    throw InputError(fmt::format("the {} model '{}' has {} joints, the nominal '{}' {}", what, other->name,
                                 other->dof(), nominal.name, nominal.dof()));
  for (std::size_t i = 0; i < nominal.joints.size(); ++i)
    if (other->joints[i].type != nominal.joints[i].type)
      throw InputError(fmt::format("joint {} of the {} model '{}' is not of the nominal's type", i + 1, what,
                                   other->name));
}

}  // namespace

render::Scene comparison_scene(const Model& nominal, const Comparison& c, const Eigen::Ref<const Eigen::VectorXd>& q,
                               double k) {
  if (q.size() != nominal.dof())
    throw InputError(fmt::format("robot '{}' has {} joints, but {} joint values were given", nominal.name,
                                 nominal.dof(), q.size()));
  if (nominal.visuals.empty())
    throw InputError(fmt::format("robot '{}' has no link meshes to draw: give them as \"visuals\" in its model file",
                                 nominal.name));
  check_compatible(nominal, c.actual, "actual");
  check_compatible(nominal, c.calibrated, "calibrated");
  render::Scene scene;
  scene.floor = true;  // documentation figures: the robot stands on something
  const bool alone = !c.actual && !c.calibrated && !c.measured_position;
  render::RobotInstance base = instance(nominal, nominal, q, Role::nominal, alone ? 1.0 : kNominalOpacity);
  if (alone) base.color.reset();  // the meshes' own colours
  scene.robots.push_back(std::move(base));
  if (c.actual) {
    scene.robots.push_back(instance(magnified_model(nominal, *c.actual, k), nominal, q, Role::actual,
                                    kComparedOpacity));
    // the calibrated robot is drawn in front where they coincide: the outline keeps the actual one in sight
    if (c.calibrated) scene.robots.back().outline = render::role_color(Role::actual);
  }
  if (c.calibrated) {
    Model m = c.calibrated_eta ? magnified_minimal_model(nominal, *c.calibrated_eta, k)
                               : magnified_model(nominal, *c.calibrated, k);
    scene.robots.push_back(instance(std::move(m), nominal, q, Role::calibrated, kComparedOpacity));
  }
  if (c.measured_position) {
    const SE3 f_nom = forward_kinematics(nominal, q);
    const SE3 measured{c.measured_orientation.value_or(f_nom.R), *c.measured_position};
    const SE3 shown = magnified_pose(f_nom, measured, k);
    render::Marker m;
    m.position = shown.p;
    if (c.measured_orientation) m.orientation = shown.R;
    m.color = render::role_color(Role::measured);
    scene.markers.push_back(m);
  }
  return scene;
}

std::vector<Role> comparison_roles(const Comparison& c) {
  std::vector<Role> roles{Role::nominal};
  if (c.actual) roles.push_back(Role::actual);
  if (c.calibrated) roles.push_back(Role::calibrated);
  if (c.measured_position) roles.push_back(Role::measured);
  return roles;
}

std::vector<record::ColorKey> color_keys(const std::vector<Role>& roles) {
  std::vector<record::ColorKey> keys;
  for (const Role role : roles) keys.push_back({std::string(render::role_name(role)), hex_color(role)});
  return keys;
}

std::string comparison_caption(const Model& nominal, const Comparison& c, const Eigen::Ref<const Eigen::VectorXd>& q,
                               double k) {
  const std::vector<Role> roles = comparison_roles(c);
  std::string who;
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (i > 0) who += i + 1 == roles.size() ? " and " : ", ";
    who += roles[i] == Role::measured ? fmt::format("the measured tool frame ({})", color_name(roles[i]))
                                      : fmt::format("{} ({})", role_name(roles[i]), color_name(roles[i]));
  }
  std::string joints;
  for (Eigen::Index i = 0; i < q.size(); ++i) joints += fmt::format("{}{:.3f}", i ? ", " : "", q[i]);
  std::string text = fmt::format("{}: {} at q = ({}); tool frames as RGB (x, y, z) axes.", nominal.name, who, joints);
  if (roles.size() > 1)
    text += fmt::format(" Deviations from the nominal drawn {} times larger (magnification {}x).", format_factor(k),
                        format_factor(k));
  if (c.actual && c.calibrated)
    text += " Where the calibrated robot coincides with the actual one, it is drawn in front, and the actual robot's "
            "silhouette is outlined in vermilion over it.";
  return text;
}

}  // namespace poecal::pipeline
