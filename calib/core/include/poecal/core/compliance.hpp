// Joint compliance under gravity (docs/compliance.md): joint i of an elastic
// robot stands at q_i + k_i tau_i(q), where tau_i is the load of gravity on it
// from every mass beyond it, and q the value its encoder reads.
#pragma once

#include "poecal/core/lie.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace poecal {

struct Model;

/// A body's mass, carried by one link (`link` as LinkVisual's: 0 is the
/// base, i moves with joint i), its centre of mass in {S} at q = 0.
struct PointMass {
  int link = 0;
  double mass = 0;  // kg
  Vec3 centre = Vec3::Zero();
};

/// A mass carried at the tool, its centre in {T}.
struct Payload {
  double mass = 0;  // kg
  Vec3 centre = Vec3::Zero();
};

/// What loads the joints: gravity in {S} (m/s^2; a floor-mounted robot's
/// is 0, 0, -9.81) and a payload.
struct Loading {
  Vec3 gravity = Vec3(0, 0, -9.81);
  std::optional<Payload> payload;
};

/// An elastic robot: per joint, k in rad/Nm (revolute) or m/N (prismatic); 0 is rigid.
struct Compliance {
  std::vector<double> k;
  Loading loading;
};

/// The compliance parameters a minimal model identifies: the compliant joints
/// (0-based) and what loads them.
struct ComplianceSpec {
  std::vector<int> joints;
  Loading loading;
  /// Identify the payload's mass too (its centre as given; the given mass, or
  /// 0 without a payload, is where the iteration starts).
  bool estimate_payload_mass = false;
};

/// The most joints the compliance path handles; its buffers live on the stack.
inline constexpr int kMaxCompliantDof = 64;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCompliantDof, 1>;

/// The masses beyond each link L (links L..n and the payload): their total
/// mass and first moment sum m c(q), whose gravity wrench about {S}'s origin
/// is [moment x g; mass g].
struct MassesBeyond {
  std::array<double, kMaxCompliantDof + 1> mass;
  std::array<Vec3, kMaxCompliantDof + 1> moment;

  Vec6 wrench(std::size_t link, const Vec3& gravity) const {
    Vec6 W;
    W << moment[link].cross(gravity), mass[link] * gravity;
    return W;
  }
};

/// Of links placed at P_0..P_n (`placements`), the tool at `tool`.
MassesBeyond masses_beyond(std::span<const SE3> placements, const std::vector<PointMass>& masses, const SE3& tool,
                           const std::optional<Payload>& payload);

/// tau_i = xi_i(q)^T sum_b [c_b(q) x m_b g; m_b g]: the generalised force of
/// gravity on each joint (a torque about a revolute axis, a force along a
/// prismatic one), positive where it drives the joint's value up. `placements`
/// are P_0 .. P_n, `axes` the joints' twists at q in {S}, `tool` f(q).
void gravity_torques(std::span<const SE3> placements, std::span<const Vec6> axes, const std::vector<PointMass>& masses,
                     const SE3& tool, const Loading& loading, Eigen::Ref<JointVector> tau);

/// The same for a POE model standing rigid at q.
JointVector gravity_torques(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const Loading& loading);

/// q + k tau(q) for an elastic model (the joint values its links stand at),
/// q for a rigid one.
JointVector deflected_joints(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// InputError unless a compliance fits the model: one finite k per joint, at
/// most kMaxCompliantDof joints, finite gravity and payload.
void check_compliance(const Model& model, const Compliance& compliance);

}  // namespace poecal
