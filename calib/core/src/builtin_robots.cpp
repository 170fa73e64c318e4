// The built-in robots and their nominal DH tables, the values every test and
// demo file was made with.
#include "poecal/core/model.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstddef>

namespace poecal {

namespace {

constexpr double kPi = M_PI;

struct DhRow {
  JointType type;
  double a, alpha, d, offset, sign;
};

/// The meshes in assets/meshes/<robot>/ are authored in DH frame i of their
/// link (assets/meshes/README.md), so each is placed at that frame at q = 0.
std::vector<LinkVisual> dh_link_visuals(const std::string& name, const DhTable& table) {
  std::vector<LinkVisual> visuals;
  DhTable prefix = table;
  prefix.tool = SE3::identity();
  for (std::size_t i = 0; i <= table.joints.size(); ++i) {
    prefix.joints.assign(table.joints.begin(), table.joints.begin() + static_cast<std::ptrdiff_t>(i));
    LinkVisual v;
    v.link = static_cast<int>(i);
    v.mesh = fmt::format("{}meshes/{}/link{}.ply", kAssetsScheme, name, i);
    v.origin = dh_forward_kinematics(prefix, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(i)));
    visuals.push_back(std::move(v));
  }
  return visuals;
}

/// Link i's mass (i = 1..n), its centre of mass given in DH frame i, as the
/// meshes are.
struct DhMass {
  double mass;
  Vec3 centre;
};

std::vector<PointMass> dh_link_masses(const Model& model, const std::vector<DhMass>& masses) {
  std::vector<PointMass> out;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const SE3& frame = model.visuals[i + 1].origin;  // DH frame i at q = 0
    out.push_back({static_cast<int>(i) + 1, masses[i].mass, frame * masses[i].centre});
  }
  return out;
}

Model make_dh_robot(std::string name, std::initializer_list<DhRow> rows) {
  DhTable table;
  for (const DhRow& r : rows)
    table.joints.push_back({r.type, r.a, r.alpha, r.d, r.offset, r.sign, default_limits(r.type)});
  Model model = model_from_dh(name, table);
  model.visuals = dh_link_visuals(name, table);
  return model;
}

constexpr JointType R = JointType::revolute;
constexpr JointType P = JointType::prismatic;

Model ur5() {
  Model m = make_dh_robot("ur5", {{R, 0, kPi / 2, 0.089159, 0, 1},
                                  {R, -0.425, 0, 0, 0, 1},
                                  {R, -0.39225, 0, 0, 0, 1},
                                  {R, 0, kPi / 2, 0.10915, 0, 1},
                                  {R, 0, -kPi / 2, 0.09465, 0, 1},
                                  {R, 0, 0, 0.0823, 0, 1}});
  // Universal Robots' published masses and centres of mass of the UR5 (CB3),
  // "Parameters for calculations of kinematics and dynamics".
  m.masses = dh_link_masses(m, {{3.7, {0, -0.02561, 0.00193}},
                                {8.393, {0.2125, 0, 0.11336}},
                                {2.275, {0.15, 0, 0.0265}},
                                {1.219, {0, -0.0018, 0.01634}},
                                {1.219, {0, 0.0018, 0.01634}},
                                {0.1879, {0, 0, -0.001159}}});
  return m;
}

Model kr500() {
  return make_dh_robot("kr500", {{R, 0.5, -kPi / 2, 1.045, 0, -1},
                                 {R, 1.3, 0, 0, -kPi / 2, 1},
                                 {R, 0.055, -kPi / 2, 0, 0, 1},
                                 {R, 0, kPi / 2, 1.025, 0, -1},
                                 {R, 0, -kPi / 2, 0, 0, 1},
                                 {R, 0, 0, 0.29, 0, -1}});
}

Model scara() {
  Model m =
      make_dh_robot("scara",
                    {{R, 0.325, 0, 0.4, 0, 1}, {R, 0.275, kPi, 0, 0, 1}, {P, 0, 0, 0, 0, 1}, {R, 0, 0, 0.1, 0, 1}});
  // The quill travels 0.3 m; the DH table and the POE joints keep the same limits.
  m.dh->joints[2].limits = {0.0, 0.3};
  m.joints[2].limits = {0.0, 0.3};
  return m;
}

}  // namespace

const std::vector<std::string>& builtin_robot_names() {
  static const std::vector<std::string> names{"ur5", "kr500", "scara"};
  return names;
}

std::optional<Model> builtin_robot(std::string_view name) {
  if (name == "ur5") return ur5();
  if (name == "kr500") return kr500();
  if (name == "scara") return scara();
  return std::nullopt;
}

}  // namespace poecal
