#include "baseline_models.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace poecal::detail {

namespace {

/// The k-th unit twist [e_k] (k < 3: rotation about axis k; else translation along axis k - 3).
Vec6 unit_twist(int k) {
  Vec6 e = Vec6::Zero();
  e[k] = 1;
  return e;
}

/// Two unit vectors completing the unit vector w to a right-handed orthonormal basis.
std::array<Vec3, 2> perpendicular_pair(const Vec3& w) {
  const Vec3 a = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u1 = (a - a.dot(w) * w).normalized();
  return {u1, w.cross(u1)};
}

Model with_nominal_extras(Model m, const Model& nominal) {
  for (std::size_t i = 0; i < m.joints.size(); ++i) m.joints[i].limits = nominal.joints[i].limits;
  m.name = nominal.name;
  m.visuals = nominal.visuals;
  return m;
}

/// CM II, the adjoint error model: xi_i^a = Ad(exp(hat(delta_i))) xi_i and
/// f(0)^a = exp(hat(delta_st)) f(0), delta_i restricted to the complement of the
/// kernel of I - Ad(exp(hat(xi_i) q)), rebuilt from the current xi_i.
class AdjointModel final : public BaselineModel {
 public:
  explicit AdjointModel(const Model& nominal) : nominal_(nominal), joints_(nominal.joints), home_(nominal.home) {
    rebuild_basis();
  }

  int parameter_count() const override { return count_; }

  SE3 jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<PoseJacobian> J) const override {
    SE3 P;
    int col = 0;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const SE3 E = joint_exp(joints_[i], q[static_cast<Eigen::Index>(i)]);
      // Column Ad(P_i) (I - Ad(exp(hat(xi_i) q_i))) delta.
      for (const Vec6& b : basis_[i]) J.col(col++) = Ad_apply(P, b - Ad_apply(E, b));
      P = P * E;
    }
    for (int k = 0; k < 6; ++k) J.col(col++) = Ad_apply(P, unit_twist(k));
    return P * home_;
  }

  void update(const Eigen::VectorXd& d) override {
    int col = 0;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      Vec6 delta = Vec6::Zero();
      for (const Vec6& b : basis_[i]) delta += d[col++] * b;
      joints_[i].twist = Ad_apply(exp_se3(delta), joints_[i].twist);
    }
    home_ = exp_se3(d.tail<6>()) * home_;
    rebuild_basis();
  }

  std::unique_ptr<BaselineModel> clone() const override { return std::make_unique<AdjointModel>(*this); }

  Model poe_model() const override {
    Model m;
    m.joints = joints_;
    m.home = home_;
    return with_nominal_extras(m, nominal_);
  }

 private:
  void rebuild_basis() {
    basis_.clear();
    count_ = 6;
    for (const Joint& j : joints_) {
      const bool revolute = j.type == JointType::revolute;
      const Vec3 axis = revolute ? j.twist.head<3>() : j.twist.tail<3>();
      const auto [u1, u2] = perpendicular_pair(axis.normalized());
      std::vector<Vec6> b{twist(u1, Vec3::Zero()), twist(u2, Vec3::Zero())};
      if (revolute) b.insert(b.end(), {twist(Vec3::Zero(), u1), twist(Vec3::Zero(), u2)});
      count_ += static_cast<int>(b.size());
      basis_.push_back(std::move(b));
    }
  }

  const Model& nominal_;
  std::vector<Joint> joints_;
  SE3 home_;
  std::vector<std::vector<Vec6>> basis_;
  int count_ = 0;
};

/// A chain of constant frames and joint motions, f(q) = C_0 exp(hat(s_1) q_1) C_1 ...
/// exp(hat(s_n) q_n) C_n, as a POE model: xi_i = Ad(C_0 ... C_(i-1)) s_i.
Model chain_to_poe(const std::vector<SE3>& C, const std::vector<Vec6>& s, const Model& nominal) {
  Model m = nominal;
  SE3 T;
  for (std::size_t i = 0; i < s.size(); ++i) {
    T = T * C[i];
    m.joints[i].twist = Ad_apply(T, s[i]);
  }
  m.home = T * C.back();
  m.dh.reset();
  return with_nominal_extras(m, nominal);
}

/// CM III and CM IV, the local POE model: C_0 = T_01 = g_1, C_i = g_i^-1 g_(i+1),
/// C_n = g_n^-1 f(0), s_i = zeta_i; errors C_i <- C_i exp(hat(dp)). CM III keeps all
/// six components of every dp (redundant); CM IV only those that do not commute
/// with the next joint's motion.
class LocalPoeModel final : public BaselineModel {
 public:
  LocalPoeModel(const MinimalModel& model, bool redundant) : nominal_(model.nominal()) {
    const std::vector<SE3>& g = model.auxiliary_frames();
    SE3 previous;
    for (int i = 0; i < model.dof(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const bool revolute = nominal_.joints[ui].type == JointType::revolute;
      C_.push_back(previous.inverse() * g[ui]);
      previous = g[ui];
      s_.push_back(unit_twist(revolute ? 2 : 5));
      components_.push_back(redundant  ? std::vector<int>{0, 1, 2, 3, 4, 5}
                            : revolute ? std::vector<int>{0, 1, 3, 4}
                                       : std::vector<int>{0, 1});
    }
    C_.push_back(previous.inverse() * nominal_.home);
    components_.push_back({0, 1, 2, 3, 4, 5});
    for (const auto& c : components_) count_ += static_cast<int>(c.size());
  }

  int parameter_count() const override { return count_; }

  SE3 jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<PoseJacobian> J) const override {
    SE3 A;
    int col = 0;
    for (std::size_t i = 0; i < C_.size(); ++i) {
      A = A * C_[i];  // A_i: every factor up to and including C_i
      for (int k : components_[i]) J.col(col++) = Ad_apply(A, unit_twist(k));
      if (i < s_.size()) A = A * exp_se3(s_[i] * q[static_cast<Eigen::Index>(i)]);
    }
    return A;
  }

  void update(const Eigen::VectorXd& d) override {
    int col = 0;
    for (std::size_t i = 0; i < C_.size(); ++i) {
      Vec6 dp = Vec6::Zero();
      for (int k : components_[i]) dp[k] = d[col++];
      C_[i] = C_[i] * exp_se3(dp);
    }
  }

  std::unique_ptr<BaselineModel> clone() const override { return std::make_unique<LocalPoeModel>(*this); }
  Model poe_model() const override { return chain_to_poe(C_, s_, nominal_); }

 private:
  const Model& nominal_;
  std::vector<SE3> C_;
  std::vector<Vec6> s_;
  std::vector<std::vector<int>> components_;
  int count_ = 0;
};

/// DH or MDH with Hayati's beta where consecutive axes are (nearly) parallel,
/// plus a base error exp(hat(d)) on the left and a tool error on the right.
/// Each DH row is a product of elementary motions exp(hat(e_k) v), one per
/// parameter, and the joint's own motion.
class DhModel final : public BaselineModel {
 public:
  /// |sin alpha| below this: the axes are parallel enough for Hayati's beta.
  static constexpr double kParallel = 0.1;

  DhModel(const Model& nominal, const DhTable& table) : nominal_(nominal), base_(table.base), tool_(table.tool) {
    const bool standard = table.convention == DhConvention::standard;
    enum { kRx = 0, kRy = 1, kRz = 2, kTx = 3, kTz = 5 };
    const auto n = table.joints.size();
    for (std::size_t i = 0; i < n; ++i) {
      const DhJoint& j = table.joints[i];
      const bool hayati = std::abs(std::sin(j.alpha)) < kParallel && (standard ? i + 1 < n : i > 0);
      Row r;
      r.motion = unit_twist(j.type == JointType::revolute ? kRz : kTz) * j.sign;
      const std::vector<Factor> link = {{kRz, j.offset}, {kTz, j.d}};
      std::vector<Factor> normal = {{kTx, j.a}, {kRx, j.alpha}};
      if (!standard) normal = {{kRx, j.alpha}, {kTx, j.a}};
      if (hayati) normal.push_back({kRy, 0.0});
      r.before = standard ? std::vector<Factor>{} : normal;
      r.after = link;
      if (standard) r.after.insert(r.after.end(), normal.begin(), normal.end());
      count_ += static_cast<int>(r.before.size() + r.after.size());
      rows_.push_back(std::move(r));
    }
    count_ += 12;
  }

  int parameter_count() const override { return count_; }
  bool minimum_norm() const override { return false; }

  SE3 jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<PoseJacobian> J) const override {
    for (int k = 0; k < 6; ++k) J.col(k) = unit_twist(k);  // base error on the left, in {S}
    int col = 6;
    SE3 T = base_;
    // f = A exp(hat(e) v) B: the column of v is Ad(A exp(hat(e) v)) e.
    const auto walk = [&](const std::vector<Factor>& factors) {
      for (const Factor& f : factors) {
        T = T * exp_se3(unit_twist(f.axis) * f.value);
        J.col(col++) = Ad_apply(T, unit_twist(f.axis));
      }
    };
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      walk(rows_[i].before);
      T = T * exp_se3(rows_[i].motion * q[static_cast<Eigen::Index>(i)]);
      walk(rows_[i].after);
    }
    T = T * tool_;
    for (int k = 0; k < 6; ++k) J.col(col++) = Ad_apply(T, unit_twist(k));
    return T;
  }

  void update(const Eigen::VectorXd& d) override {
    base_ = exp_se3(d.head<6>()) * base_;
    int col = 6;
    for (Row& r : rows_) {
      for (Factor& f : r.before) f.value += d[col++];
      for (Factor& f : r.after) f.value += d[col++];
    }
    tool_ = tool_ * exp_se3(d.tail<6>());
  }

  std::unique_ptr<BaselineModel> clone() const override { return std::make_unique<DhModel>(*this); }

  Model poe_model() const override {
    std::vector<SE3> C{base_};
    std::vector<Vec6> s;
    for (const Row& r : rows_) {
      C.back() = C.back() * product(r.before);
      s.push_back(r.motion);
      C.push_back(product(r.after));
    }
    C.back() = C.back() * tool_;
    return chain_to_poe(C, s, nominal_);
  }

 private:
  struct Factor {
    int axis = 0;  // of unit_twist
    double value = 0;
  };
  /// Standard: motion, then Rz(offset) Tz(d) Tx(a) Rx(alpha) [Ry(beta)];
  /// modified: Rx(alpha) Tx(a) [Ry(beta)], then motion, Rz(offset) Tz(d).
  struct Row {
    std::vector<Factor> before, after;
    Vec6 motion = Vec6::Zero();
  };

  static SE3 product(const std::vector<Factor>& factors) {
    SE3 T;
    for (const Factor& f : factors) T = T * exp_se3(unit_twist(f.axis) * f.value);
    return T;
  }

  const Model& nominal_;
  SE3 base_, tool_;
  std::vector<Row> rows_;
  int count_ = 0;
};

}  // namespace

std::unique_ptr<BaselineModel> make_baseline(Method method, const MinimalModel& model) {
  const Model& nominal = model.nominal();
  switch (method) {
    case Method::cm2: return std::make_unique<AdjointModel>(nominal);
    case Method::cm3: return std::make_unique<LocalPoeModel>(model, true);
    case Method::cm4: return std::make_unique<LocalPoeModel>(model, false);
    case Method::dh:
      if (!nominal.dh)
        throw UsageError(fmt::format("method dh needs a robot with a DH table; {} is given by its joint twists only",
                                     nominal.name));
      return std::make_unique<DhModel>(nominal, *nominal.dh);
    default: break;
  }
  throw std::logic_error(fmt::format("{} is not a baseline method", method_name(method)));
}

}  // namespace poecal::detail
