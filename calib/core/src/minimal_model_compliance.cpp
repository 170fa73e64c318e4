// The elastic minimal model (docs/compliance.md): joint loads under gravity,
// the deflected joints, and the Jacobian with the loads' own change.
#include "poecal/core/error.hpp"
#include "poecal/core/minimal_model.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal {

namespace {

/// How each parameter moves the rigid chain's links (and tool), at most 4 per
/// joint, 6 for the tool and one k per joint.
using ParameterMotions = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 5 * kMaxCompliantDof + 6>;

}  // namespace

void MinimalModel::add_compliance() {
  check_compliance(nominal_, Compliance{std::vector<double>(types_.size(), 0.0), compliance_->loading});
  for (int joint : compliance_->joints) {
    if (joint < 0 || joint >= dof() || k_entry_[static_cast<std::size_t>(joint)] >= 0)
      throw InputError(fmt::format("robot '{}': compliant joint {} is not one of its {} joints, or given twice",
                                   nominal_.name, joint + 1, dof()));
    k_entry_[static_cast<std::size_t>(joint)] = parameter_count();
    parameters_.push_back({joint, "k", types_[static_cast<std::size_t>(joint)] == JointType::revolute});
  }
  if (compliance_->estimate_payload_mass) {
    if (compliance_->joints.empty())
      throw InputError(fmt::format("robot '{}': the payload's mass shows only through compliant joints; none is given",
                                   nominal_.name));
    if (!compliance_->loading.payload) compliance_->loading.payload = Payload{};
    payload_entry_ = parameter_count();
    parameters_.push_back({dof(), "m_payload", false});
  }
}

Loading MinimalModel::loading(const Eigen::Ref<const Eigen::VectorXd>& eta) const {
  Loading load = compliance_ ? compliance_->loading : Loading{};
  if (payload_entry_ >= 0) load.payload->mass = eta[payload_entry_];
  return load;
}

int MinimalModel::compliance_parameter(int joint) const { return k_entry_[static_cast<std::size_t>(joint)]; }

JointVector MinimalModel::gravity_torques(const Eigen::Ref<const Eigen::VectorXd>& q,
                                          const Eigen::Ref<const Eigen::VectorXd>& eta) const {
  Chain chain;
  const SE3 tool = evaluate_at<false>(q, eta, nullptr, nullptr, &chain);
  const auto n = static_cast<std::size_t>(dof());
  JointVector tau(dof());
  poecal::gravity_torques(std::span(chain.placements.data(), n + 1), std::span(chain.axes.data(), n), nominal_.masses,
                          tool, loading(eta), tau);
  return tau;
}

JointVector MinimalModel::deflected(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& eta, const JointVector& tau) const {
  JointVector bent = q;
  for (int i = 0; i < dof(); ++i)
    if (const int e = k_entry_[static_cast<std::size_t>(i)]; e >= 0) bent[i] += eta[e] * tau[i];
  return bent;
}

Vec6 MinimalModel::zeta_derivative(int i, int r, const Eigen::Ref<const Eigen::VectorXd>& eta) const {
  const int o = offset_[static_cast<std::size_t>(i)];
  const double a = eta[o], b = eta[o + 1];
  const Vec3 w(a, b, std::sqrt(1 - a * a - b * b));
  const Vec3 dw = r == 0 ? Vec3(1, 0, -a / w.z()) : Vec3(0, 1, -b / w.z());
  if (types_[static_cast<std::size_t>(i)] == JointType::prismatic) return twist(Vec3::Zero(), dw);
  const Vec3 p(eta[o + 2], eta[o + 3], 0);
  if (r < 2) return twist(dw, p.cross(dw));  // zeta = [w; p x w]
  return twist(Vec3::Zero(), (r == 2 ? Vec3::UnitX() : Vec3::UnitY()).cross(w));
}

SE3 MinimalModel::elastic_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& eta, Eigen::Ref<PoseJacobian> J) const {
  const auto n = static_cast<std::size_t>(dof());
  const Loading load = loading(eta);
  const Vec3& g = load.gravity;
  // The rigid chain at q, which the loads are taken on, and how each parameter moves it.
  Chain rigid;
  ParameterMotions motions(6, parameter_count());
  Eigen::Ref<PoseJacobian> motions_ref(motions);
  const SE3 tool = evaluate_at<true>(q, eta, &motions_ref, nullptr, &rigid);
  const MassesBeyond beyond =
      masses_beyond(std::span(rigid.placements.data(), n + 1), nominal_.masses, tool, load.payload);
  JointVector tau(dof());
  for (std::size_t j = 0; j < n; ++j) tau[static_cast<Eigen::Index>(j)] = rigid.axes[j].dot(beyond.wrench(j + 1, g));

  Chain bent;
  const SE3 f = evaluate_at<true>(deflected(q, eta, tau), eta, &J, &tau, &bent);
  const double payload_mass = load.payload ? load.payload->mass : 0.0;
  const Vec3 payload_moment = load.payload ? Vec3(payload_mass * (tool * load.payload->centre)) : Vec3::Zero();
  // A parameter of joint i moves links i+1..n (the tool's, only the payload) by
  // the twist [w; v]: the masses' moment by w x M + m v, the joints beyond i with them.
  for (int p = 0; p < offset_[n] + 6; ++p) {
    const Vec3 w = motions.col(p).head<3>(), v = motions.col(p).tail<3>();
    const int i = parameters_[static_cast<std::size_t>(p)].joint;
    Vec6 change = Vec6::Zero();
    for (int j = 0; j < dof(); ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const int e = k_entry_[uj];
      if (e < 0) continue;
      const Vec3 axis_w = rigid.axes[uj].head<3>();
      double dtau = 0;
      if (i == dof()) {
        dtau = axis_w.dot((w.cross(payload_moment) + payload_mass * v).cross(g));
      } else {
        const auto from = static_cast<std::size_t>(std::max(i, j)) + 1;
        dtau = axis_w.dot((w.cross(beyond.moment[from]) + beyond.mass[from] * v).cross(g));
        const auto ui = static_cast<std::size_t>(i);
        if (j == i)
          dtau += Ad_apply(rigid.placements[ui] * g_[ui], zeta_derivative(i, p - offset_[ui], eta))
                      .dot(beyond.wrench(uj + 1, g));
        else if (j > i) dtau += (ad(motions.col(p)) * rigid.axes[uj]).dot(beyond.wrench(uj + 1, g));
      }
      change += eta[e] * dtau * bent.axes[uj];
    }
    J.col(p) += change;
  }
  // The payload's mass changes every load beyond it by the axis's share of its wrench.
  if (payload_entry_ >= 0) {
    Vec6 unit;
    unit << (tool * load.payload->centre).cross(g), g;
    Vec6 change = Vec6::Zero();
    for (std::size_t j = 0; j < n; ++j)
      if (const int e = k_entry_[j]; e >= 0) change += eta[e] * rigid.axes[j].dot(unit) * bent.axes[j];
    J.col(payload_entry_) = change;
  }
  return f;
}

}  // namespace poecal
