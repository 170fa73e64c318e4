// The minimal-parameter POE model of docs/method.md: constant auxiliary frames g_i
// and f(0), and the 4r + 2p + 6 parameters eta that describe the actual robot.
#pragma once

#include "poecal/core/model.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// 6 x N Jacobian of one pose, rows [dw; dv] in {S}.
using PoseJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One entry of eta: joint index (0-based; dof for the tool) and its name in
/// docs/method.md (a, b, c, d; phi_x.. t_z for the tool; k, a compliance).
/// Orientation parameters (a, b and k of revolute joints, phi) move the
/// rotation rows; all others only the position rows.
struct Parameter {
  int joint = 0;
  std::string name;
  bool orientation = false;
};

class MinimalModel {
 public:
  /// With `compliance`, eta ends in one k per compliant joint (docs/compliance.md),
  /// and the payload's mass when the spec identifies it:
  /// the joints stand at q + k tau(q), tau evaluated rigid at q with the geometry
  /// of eta and the nominal's masses. InputError when the spec does not fit.
  explicit MinimalModel(const Model& nominal, const std::optional<ComplianceSpec>& compliance = std::nullopt);

  int dof() const { return static_cast<int>(types_.size()); }
  /// 4r + 2p + 6, and the compliances.
  int parameter_count() const { return static_cast<int>(parameters_.size()); }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  /// "joint 2 c", "tool t_x".
  std::string parameter_label(int k) const;
  const std::vector<SE3>& auxiliary_frames() const { return g_; }
  const Model& nominal() const { return nominal_; }
  const std::optional<ComplianceSpec>& compliance() const { return compliance_; }
  /// The entry of eta of joint i's k; -1 when the joint is rigid.
  int compliance_parameter(int joint) const;
  /// The entry of eta of the payload's mass ("tool m_payload"); -1 when it is given.
  int payload_mass_parameter() const { return payload_entry_; }
  /// What loads the joints of the robot eta describes: the spec's, with the
  /// payload's mass from eta when it is identified.
  Loading loading(const Eigen::Ref<const Eigen::VectorXd>& eta) const;
  /// The joint loads tau(q) of the robot eta describes, standing rigid at q.
  JointVector gravity_torques(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& eta) const;

  /// f^a(q; eta) = [prod_i g_i exp(hat(zeta_i^a(eta_i)) q_i) g_i^-1] f(0) E(eta_{n+1}).
  SE3 forward_kinematics(const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& eta) const;

  /// f^a(q; eta), and in J the derivative of vee(log(f^a(eta + d) f^a(eta)^-1))
  /// with respect to d (docs/method.md, Error model): column block of joint i is
  /// Ad(P_i g_i) q_i Jl(zeta_i^a q_i) d(zeta_i^a)/d(eta_i), of the tool
  /// Ad(P_{n+1} f(0)) [[Jl_SO3(phi), 0], [hat(t) Jl_SO3(phi), I]], of joint i's
  /// tau_i Ad(P_i g_i) zeta_i^a; an elastic model's geometric columns add
  /// the change of the loads with the geometry, sum_j k_j dtau_j/deta Ad(P_j g_j) zeta_j^a
  /// (docs/compliance.md).
  SE3 identification_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                              Eigen::Ref<PoseJacobian> J) const;

  /// The actual robot as a POE model: xi_i^a = Ad(g_i) zeta_i^a, home f(0) E.
  Model actual_model(const Eigen::Ref<const Eigen::VectorXd>& eta, std::string name) const;

  /// The inverse of actual_model: the eta of a POE model with the same joint
  /// types, whose joint directions lie within 90 degrees of the nominal ones.
  /// nullopt when one does not (no eta describes it).
  std::optional<Eigen::VectorXd> eta_of(const Model& actual) const;

  /// False when a direction parameter pair leaves the unit disc (a^2 + b^2 >= 1),
  /// where the model is undefined: the iteration has diverged.
  bool valid(const Eigen::Ref<const Eigen::VectorXd>& eta) const;

 private:
  void add_compliance();

  /// The links of one evaluation, for the joint loads: P_0..P_n and the joints' twists in {S}.
  struct Chain {
    std::array<SE3, kMaxCompliantDof + 1> placements;
    std::array<Vec6, kMaxCompliantDof> axes;
  };

  template <bool WithJacobian>
  SE3 evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
               Eigen::Ref<PoseJacobian>* J) const;
  /// f^a at joint values that stand as given; `tau` fills the k columns, `chain` records the links.
  /// q + k tau at these loads.
  JointVector deflected(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                        const JointVector& tau) const;
  /// An elastic model's f^a and its whole Jacobian, the loads' change included.
  SE3 elastic_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                       Eigen::Ref<PoseJacobian> J) const;
  /// The change of joint i's twist zeta_i^a (in {i}) with its r-th parameter.
  Vec6 zeta_derivative(int i, int r, const Eigen::Ref<const Eigen::VectorXd>& eta) const;
  template <bool WithJacobian>
  SE3 evaluate_at(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                  Eigen::Ref<PoseJacobian>* J, const JointVector* tau, Chain* chain) const;

  Model nominal_;
  std::vector<JointType> types_;
  std::vector<int> offset_;  // first entry of eta_i; offset_[dof] is the tool
  std::vector<SE3> g_;
  std::vector<SE3> step_;  // g_{i-1}^-1 g_i (g_0 = identity): the constant links of the chain
  SE3 tail_;               // g_n^-1 f(0)
  std::vector<Parameter> parameters_;
  std::optional<ComplianceSpec> compliance_;
  std::vector<int> k_entry_;  // per joint, its k's entry of eta; -1: rigid
  int payload_entry_ = -1;    // the payload mass's entry of eta; -1: given
};

}  // namespace poecal
