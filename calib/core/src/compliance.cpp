#include "poecal/core/compliance.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/model.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace poecal {

MassesBeyond masses_beyond(std::span<const SE3> placements, const std::vector<PointMass>& masses, const SE3& tool,
                           const std::optional<Payload>& payload) {
  const std::size_t n = placements.size() - 1;
  MassesBeyond beyond;
  for (std::size_t L = 0; L <= n; ++L) {
    beyond.mass[L] = 0;
    beyond.moment[L].setZero();
  }
  for (const PointMass& m : masses) {
    const auto L = static_cast<std::size_t>(m.link);
    beyond.mass[L] += m.mass;
    beyond.moment[L] += m.mass * (placements[L] * m.centre);
  }
  if (payload) {
    beyond.mass[n] += payload->mass;
    beyond.moment[n] += payload->mass * (tool * payload->centre);
  }
  for (std::size_t L = n; L-- > 0;) {
    beyond.mass[L] += beyond.mass[L + 1];
    beyond.moment[L] += beyond.moment[L + 1];
  }
  return beyond;
}

void gravity_torques(std::span<const SE3> placements, std::span<const Vec6> axes, const std::vector<PointMass>& masses,
                     const SE3& tool, const Loading& loading, Eigen::Ref<JointVector> tau) {
  const MassesBeyond beyond = masses_beyond(placements, masses, tool, loading.payload);
  for (std::size_t j = 0; j < axes.size(); ++j)
    tau[static_cast<Eigen::Index>(j)] = axes[j].dot(beyond.wrench(j + 1, loading.gravity));
}

JointVector gravity_torques(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const Loading& loading) {
  const auto n = static_cast<std::size_t>(model.dof());
  std::array<SE3, kMaxCompliantDof + 1> placements;
  std::array<Vec6, kMaxCompliantDof> axes;
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = model.joints[j];
    axes[j] = Ad_apply(placements[j], joint.twist);
    placements[j + 1] = placements[j] * joint_exp(joint, q[static_cast<Eigen::Index>(j)]);
  }
  JointVector tau(model.dof());
  gravity_torques(std::span(placements.data(), n + 1), std::span(axes.data(), n), model.masses,
                  placements[n] * model.home, loading, tau);
  return tau;
}

JointVector deflected_joints(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  JointVector deflected = q;
  if (!model.compliance) return deflected;
  const JointVector tau = gravity_torques(model, q, model.compliance->loading);
  for (Eigen::Index j = 0; j < deflected.size(); ++j)
    deflected[j] += model.compliance->k[static_cast<std::size_t>(j)] * tau[j];
  return deflected;
}

void check_compliance(const Model& model, const Compliance& compliance) {
  if (model.dof() > kMaxCompliantDof)
    throw InputError(fmt::format("robot '{}' has {} joints; compliance handles at most {}", model.name, model.dof(),
                                 kMaxCompliantDof));
  if (compliance.k.size() != static_cast<std::size_t>(model.dof()))
    throw InputError(fmt::format("robot '{}' has {} joints, but {} compliances were given", model.name, model.dof(),
                                 compliance.k.size()));
  for (const PointMass& m : model.masses)
    if (m.link < 0 || m.link > model.dof() || !(m.mass >= 0) || !std::isfinite(m.mass) || !m.centre.allFinite())
      throw InputError(fmt::format("robot '{}': a mass of link {} is not a finite mass >= 0 on one of links 0..{}",
                                   model.name, m.link, model.dof()));
  for (double k : compliance.k)
    if (!std::isfinite(k)) throw InputError(fmt::format("robot '{}': a compliance is not finite", model.name));
  const Loading& l = compliance.loading;
  if (!l.gravity.allFinite() || (l.payload && !(std::isfinite(l.payload->mass) && l.payload->centre.allFinite())))
    throw InputError(fmt::format("robot '{}': gravity or payload not finite", model.name));
}

}  // namespace poecal
