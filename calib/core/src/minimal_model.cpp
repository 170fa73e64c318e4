#include "poecal/core/minimal_model.hpp"

#include "poecal/core/auxiliary_frames.hpp"
#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal {

namespace {

/// The unit vector [a, b, sqrt(1 - a^2 - b^2)] of a joint's actual direction in {i}.
Vec3 unit_direction(double a, double b) { return {a, b, std::sqrt(1 - a * a - b * b)}; }

/// Rotation by q about the unit axis w: cos q I + sin q hat(w) + (1 - cos q) w w^T.
Mat3 axis_rotation(const Vec3& w, double s, double c) {
  return c * Mat3::Identity() + s * hat(w) + (1 - c) * w * w.transpose();
}

/// q Jl_SO3(q w) u for a unit axis w: the rotation change of exp(hat(w) q)
/// when w moves by u.
Vec3 rotation_derivative(const Vec3& w, const Vec3& u, double q, double s, double c) {
  const Vec3 wu = w.cross(u);
  return q * u + (1 - c) * wu + (q - s) * w.cross(wu);
}

/// Ad(g) [0; v] = [0; R v]: a third of Ad_apply's work.
Vec6 translation_column(const SE3& g, const Vec3& v) { return twist(Vec3::Zero(), g.R * v); }

}  // namespace

MinimalModel::MinimalModel(const Model& nominal, const std::optional<ComplianceSpec>& compliance)
    : nominal_(nominal), compliance_(compliance) {
  static constexpr const char* kRevolute[] = {"a", "b", "c", "d"};
  static constexpr const char* kPrismatic[] = {"a", "b"};
  static constexpr const char* kTool[] = {"phi_x", "phi_y", "phi_z", "t_x", "t_y", "t_z"};
  SE3 previous_inverse;
  int next = 0;
  for (int i = 0; i < nominal.dof(); ++i) {
    const Joint& joint = nominal.joints[static_cast<std::size_t>(i)];
    types_.push_back(joint.type);
    offset_.push_back(next);
    const SE3 g = auxiliary_frame(joint);
    g_.push_back(g);
    step_.push_back(previous_inverse * g);
    previous_inverse = g.inverse();
    if (joint.type == JointType::revolute) {
      for (int k = 0; k < 4; ++k) parameters_.push_back({i, kRevolute[k], k < 2});
      next += 4;
    } else {
      for (const char* name : kPrismatic) parameters_.push_back({i, name, false});
      next += 2;
    }
  }
  offset_.push_back(next);
  for (int k = 0; k < 6; ++k) parameters_.push_back({dof(), kTool[k], k < 3});
  tail_ = previous_inverse * nominal.home;
  k_entry_.assign(types_.size(), -1);
  if (compliance_) add_compliance();
}

std::string MinimalModel::parameter_label(int k) const {
  const Parameter& p = parameters_[static_cast<std::size_t>(k)];
  return p.joint == dof() ? fmt::format("tool {}", p.name) : fmt::format("joint {} {}", p.joint + 1, p.name);
}

bool MinimalModel::valid(const Eigen::Ref<const Eigen::VectorXd>& eta) const {
  for (int i = 0; i < dof(); ++i) {
    const double a = eta[offset_[i]], b = eta[offset_[i] + 1];
    if (!(a * a + b * b < 1)) return false;
  }
  return eta.allFinite();
}

template <bool WithJacobian>
SE3 MinimalModel::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                           Eigen::Ref<PoseJacobian>* J) const {
  if (!compliance_) return evaluate_at<WithJacobian>(q, eta, J, nullptr, nullptr);
  if constexpr (WithJacobian) return elastic_jacobian(q, eta, *J);
  else return evaluate_at<false>(deflected(q, eta, gravity_torques(q, eta)), eta, nullptr, nullptr, nullptr);
}

template <bool WithJacobian>
SE3 MinimalModel::evaluate_at(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& eta,
                              Eigen::Ref<PoseJacobian>* J, const JointVector* tau, Chain* chain) const {
  // Joint i's twist in {S} at q: a link of the chain, and with tau its k's column.
  const auto record_axis = [&](int i, const SE3& T, const Vec6& zeta) {
    const Vec6 axis = Ad_apply(T, zeta);
    if (chain) chain->axes[static_cast<std::size_t>(i)] = axis;
    if constexpr (WithJacobian)
      if (const int e = k_entry_[static_cast<std::size_t>(i)]; tau && e >= 0) J->col(e) = (*tau)[i] * axis;
  };
  SE3 T;  // P_i g_i, then P_{i+1} f(0)
  for (int i = 0; i < dof(); ++i) {
    T = T * step_[static_cast<std::size_t>(i)];
    const int o = offset_[i];
    const double qi = q[i], a = eta[o], b = eta[o + 1];
    const Vec3 w = unit_direction(a, b);
    SE3 e;
    if (types_[static_cast<std::size_t>(i)] == JointType::revolute) {
      const Vec3 p(eta[o + 2], eta[o + 3], 0);
      const double s = std::sin(qi), c = std::cos(qi);
      e.R = axis_rotation(w, s, c);
      e.p = p - e.R * p;
      if constexpr (WithJacobian) {
        const Vec3 da = rotation_derivative(w, Vec3(1, 0, -a / w.z()), qi, s, c);
        const Vec3 db = rotation_derivative(w, Vec3(0, 1, -b / w.z()), qi, s, c);
        J->col(o) = Ad_apply(T, twist(da, p.cross(da)));
        J->col(o + 1) = Ad_apply(T, twist(db, p.cross(db)));
        J->col(o + 2) = translation_column(T, Vec3::UnitX() - e.R.col(0));
        J->col(o + 3) = translation_column(T, Vec3::UnitY() - e.R.col(1));
      }
      if (tau || chain) record_axis(i, T, twist(w, p.cross(w)));
    } else {
      e.p = w * qi;
      if constexpr (WithJacobian) {
        J->col(o) = translation_column(T, qi * Vec3(1, 0, -a / w.z()));
        J->col(o + 1) = translation_column(T, qi * Vec3(0, 1, -b / w.z()));
      }
      if (tau || chain) record_axis(i, T, twist(Vec3::Zero(), w));
    }
    T = T * e;
    if (chain) chain->placements[static_cast<std::size_t>(i) + 1] = T * g_[static_cast<std::size_t>(i)].inverse();
  }
  T = T * tail_;
  const int o = offset_[static_cast<std::size_t>(dof())];
  const Vec3 phi = eta.segment<3>(o);
  const Vec3 t = eta.segment<3>(o + 3);
  Mat3 Jl;
  const Mat3 R = exp_so3(phi, WithJacobian ? &Jl : nullptr);
  if constexpr (WithJacobian) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 j = Jl.col(k);
      J->col(o + k) = Ad_apply(T, twist(j, t.cross(j)));
      J->col(o + 3 + k) << Vec3::Zero(), T.R.col(k);
    }
  }
  return T * SE3{R, t};
}

template SE3 MinimalModel::evaluate_at<false>(const Eigen::Ref<const Eigen::VectorXd>&,
                                              const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<PoseJacobian>*,
                                              const JointVector*, Chain*) const;
template SE3 MinimalModel::evaluate_at<true>(const Eigen::Ref<const Eigen::VectorXd>&,
                                             const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<PoseJacobian>*,
                                             const JointVector*, Chain*) const;

SE3 MinimalModel::forward_kinematics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                     const Eigen::Ref<const Eigen::VectorXd>& eta) const {
  return evaluate<false>(q, eta, nullptr);
}

SE3 MinimalModel::identification_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                          const Eigen::Ref<const Eigen::VectorXd>& eta,
                                          Eigen::Ref<PoseJacobian> J) const {
  return evaluate<true>(q, eta, &J);
}

Model MinimalModel::actual_model(const Eigen::Ref<const Eigen::VectorXd>& eta, std::string name) const {
  Model m;
  m.name = std::move(name);
  for (int i = 0; i < dof(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int o = offset_[i];
    const Vec3 w = unit_direction(eta[o], eta[o + 1]);
    Joint joint{types_[ui], Vec6::Zero(), nominal_.joints[ui].limits};
    if (types_[ui] == JointType::revolute)
      joint.twist = Ad_apply(g_[ui], twist(w, Vec3(eta[o + 2], eta[o + 3], 0).cross(w)));
    else joint.twist = Ad_apply(g_[ui], twist(Vec3::Zero(), w));
    m.joints.push_back(joint);
  }
  const int o = offset_[static_cast<std::size_t>(dof())];
  m.home = nominal_.home * SE3{exp_so3(eta.segment<3>(o)), eta.segment<3>(o + 3)};
  m.visuals = nominal_.visuals;  // the actual robot is drawn with the nominal's meshes
  m.urdf = nominal_.urdf;        // and keeps the names (and nominal link frames) of its URDF
  m.masses = nominal_.masses;
  if (compliance_) {
    m.compliance = Compliance{std::vector<double>(types_.size(), 0.0), loading(eta)};
    for (std::size_t i = 0; i < types_.size(); ++i)
      if (k_entry_[i] >= 0) m.compliance->k[i] = eta[k_entry_[i]];
  }
  return m;
}

std::optional<Eigen::VectorXd> MinimalModel::eta_of(const Model& actual) const {
  Eigen::VectorXd eta(parameter_count());
  for (int i = 0; i < dof(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int o = offset_[i];
    const Vec6 zeta = Ad_apply(g_[ui].inverse(), actual.joints[ui].twist);
    if (types_[ui] == JointType::revolute) {
      const Vec3 w = zeta.head<3>().normalized();
      if (!(w.z() > 0)) return std::nullopt;
      // The axis's point nearest the origin of {i}, w x v, slid along w onto z = 0.
      const Vec3 nearest = w.cross(zeta.tail<3>() / zeta.head<3>().norm());
      const Vec3 p = nearest - (nearest.z() / w.z()) * w;
      eta.segment<4>(o) << w.x(), w.y(), p.x(), p.y();
    } else {
      const Vec3 v = zeta.tail<3>().normalized();
      if (!(v.z() > 0)) return std::nullopt;
      eta.segment<2>(o) << v.x(), v.y();
    }
  }
  const SE3 E = nominal_.home.inverse() * actual.home;
  eta.segment<3>(offset_[static_cast<std::size_t>(dof())]) = log_so3(E.R);
  eta.segment<3>(offset_[static_cast<std::size_t>(dof())] + 3) = E.p;
  for (std::size_t i = 0; i < types_.size(); ++i)
    if (k_entry_[i] >= 0) eta[k_entry_[i]] = actual.compliance ? actual.compliance->k[i] : 0.0;
  if (payload_entry_ >= 0)  // the start: the actual robot's payload, else the given one
    eta[payload_entry_] = actual.compliance && actual.compliance->loading.payload
                              ? actual.compliance->loading.payload->mass
                              : compliance_->loading.payload->mass;
  return eta;
}

}  // namespace poecal
