// Robot models: the nominal product-of-exponentials description (twists in
// {S}, home pose f(0)), and the DH / MDH tables it can be made from.
#pragma once

#include "poecal/core/compliance.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/core/visual.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

enum class JointType { revolute, prismatic };

struct JointLimits {
  double lower = 0;
  double upper = 0;
};

/// One joint of a POE model. Revolute with unit axis w through point p:
/// twist = [w; -w x p]. Prismatic with unit direction v: twist = [0; v].
struct Joint {
  JointType type = JointType::revolute;
  Vec6 twist = Vec6::Zero();
  JointLimits limits;
};

/// Default limits when a model gives none: half a turn each way for revolute
/// joints, half a metre for prismatic ones.
JointLimits default_limits(JointType type);

Joint revolute_joint(const Vec3& axis, const Vec3& point, JointLimits limits);
Joint prismatic_joint(const Vec3& direction, JointLimits limits);

/// A point on a revolute joint's axis (the foot of the perpendicular from the
/// origin of {S}); zero for prismatic joints.
Vec3 joint_axis_point(const Joint& joint);

enum class DhConvention { standard, modified };

/// One row of a DH table. Standard: T = Rz(theta) Tz(d) Tx(a) Rx(alpha); modified:
/// T = Rx(alpha) Tx(a) Rz(theta) Tz(d). Revolute: theta = sign q + offset;
/// prismatic: d = d + sign q with theta = offset.
struct DhJoint {
  JointType type = JointType::revolute;
  double a = 0, alpha = 0, d = 0, offset = 0, sign = 1;
  JointLimits limits;
};

/// A DH chain: f(q) = base * prod_i T_i(q_i) * tool.
struct DhTable {
  DhConvention convention = DhConvention::standard;
  std::vector<DhJoint> joints;
  SE3 base;
  SE3 tool;
};

/// f(q) of a DH chain, evaluated link by link (the independent check of the
/// POE conversion).
SE3 dh_forward_kinematics(const DhTable& table, const Eigen::Ref<const Eigen::VectorXd>& q);

/// One movable joint of the URDF a model was read from: its name, its child
/// link's name and that link's frame in {S} at q = 0.
struct UrdfJointName {
  std::string joint, link;
  SE3 frame;
};

/// The names of the URDF a model was read from, so that URDF export keeps its
/// links and frames: {S}'s link, {T}'s link and one entry per joint.
struct UrdfNames {
  std::string base_link, tip_link;
  std::vector<UrdfJointName> joints;
};

/// A nominal POE model: f(q) = exp(hat(xi_1) q_1) ... exp(hat(xi_n) q_n) f(0);
/// an elastic one takes it at the deflected joint values q + k tau(q).
/// `dh` keeps the table a model was made from, so simulations can perturb the
/// geometry the user knows.
struct Model {
  std::string name;
  std::vector<Joint> joints;
  SE3 home;
  std::optional<DhTable> dh;
  std::vector<LinkVisual> visuals;
  std::optional<UrdfNames> urdf;         // read from a URDF; kept by calibration
  std::vector<PointMass> masses;         // what gravity loads the joints with (compliance.hpp)
  std::optional<Compliance> compliance;  // an elastic robot: f(q) is taken at deflected_joints(q)

  int dof() const { return static_cast<int>(joints.size()); }
  int revolute_count() const;
  int prismatic_count() const;
};

/// "joint 3", or "joint 3 (arm_2_joint)" for a model read from a URDF; `joint` 0-based.
std::string joint_label(const Model& model, int joint);

/// The exact POE form of a DH chain: joint i's axis is z of DH frame i-1 (standard)
/// or of frame i (modified) at q = 0, in {S}; f(0) is the chain at q = 0.
Model model_from_dh(std::string name, const DhTable& table);

/// The built-in robots: "ur5", "kr500", "scara".
const std::vector<std::string>& builtin_robot_names();
std::optional<Model> builtin_robot(std::string_view name);

}  // namespace poecal
