#include "poecal/estimate/inverse_kinematics.hpp"

#include "poecal/core/kinematics.hpp"
#include "poecal/core/random.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace poecal {

namespace {

/// Newton stops this far below the success tolerances: the last steps are
/// quadratic, so one more costs little and leaves margin to the target.
constexpr double kStopFraction = 1e-3;
/// No single step turns a joint by more than this (rad, or m for prismatic
/// joints): far from the solution the linearisation is poor.
constexpr double kMaxStep = 0.5;
constexpr double kInitialDamping = 1e-3, kMinDamping = 1e-14, kMaxDamping = 1e8;
/// A joint value this close to its limit counts as within it.
constexpr double kLimitSlack = 1e-12;

}  // namespace

std::string_view ik_status_name(IkStatus status) {
  switch (status) {
    case IkStatus::reached: return "reached";
    case IkStatus::singular: return "singular";
    case IkStatus::unreachable: return "unreachable";
  }
  return "?";
}

InverseKinematics::InverseKinematics(const Model& model, IkOptions options)
    : model_(model),
      options_(options),
      length_(std::max(model.home.p.norm(), 0.1)),
      q_(model.dof()),
      trial_(model.dof()),
      step_(model.dof()),
      gradient_(model.dof()),
      J_(6, model.dof()),
      normal_(model.dof(), model.dof()),
      damped_(model.dof(), model.dof()),
      ldlt_(model.dof()) {}

SE3 InverseKinematics::tool_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                     Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const {
  SE3 g;
  for (int i = 0; i < model_.dof(); ++i) {
    const Joint& joint = model_.joints[static_cast<std::size_t>(i)];
    J.col(i) = Ad_apply(g, joint.twist);
    g = g * joint_exp(joint, q[i]);
  }
  const SE3 f = g * model_.home;
  for (int i = 0; i < model_.dof(); ++i) J.col(i).tail<3>() -= f.p.cross(J.col(i).head<3>().eval());
  return f;
}

/// e = [log(R_target R^T); (p_target - p) / L], and |e|^2.
double InverseKinematics::cost(const SE3& target, const SE3& f, Eigen::Ref<Vec6> e) const {
  e.head<3>() = log_so3(target.R * f.R.transpose());
  e.tail<3>() = (target.p - f.p) / length_;
  return e.squaredNorm();
}

int InverseKinematics::descend(const SE3& target) {
  const double stop_w = kStopFraction * options_.orientation_tolerance;
  const double stop_p = kStopFraction * options_.position_tolerance / length_;
  double lambda = kInitialDamping;
  double c = cost(target, forward_kinematics(model_, q_), e_);
  int it = 0;
  for (; it < options_.max_iterations; ++it) {
    if (e_.head<3>().norm() < stop_w && e_.tail<3>().norm() < stop_p) break;
    tool_jacobian(q_, J_);
    J_.bottomRows<3>() /= length_;
    normal_.noalias() = J_.transpose() * J_;
    gradient_.noalias() = J_.transpose() * e_;
    bool accepted = false;
    while (!accepted && lambda < kMaxDamping) {
      damped_ = normal_;
      damped_.diagonal().array() += lambda;
      ldlt_.compute(damped_);
      step_ = ldlt_.solve(gradient_);
      const double largest = step_.lpNorm<Eigen::Infinity>();
      if (largest > kMaxStep) step_ *= kMaxStep / largest;
      trial_ = q_ + step_;
      const double trial_cost = cost(target, forward_kinematics(model_, trial_), trial_e_);
      if (trial_cost < c) {
        accepted = true;
        q_.swap(trial_);
        e_ = trial_e_;
        c = trial_cost;
        lambda = std::max(lambda / 10, kMinDamping);
      } else {
        lambda *= 10;
      }
    }
    if (!accepted) break;  // no step lowers the error: a local minimum or the best digits
  }
  return it;
}

/// Wraps revolute joints by whole turns into their limits where that is possible.
bool InverseKinematics::within_limits(Eigen::VectorXd& q) const {
  constexpr double kTurn = 2 * std::numbers::pi;
  for (int i = 0; i < model_.dof(); ++i) {
    const Joint& joint = model_.joints[static_cast<std::size_t>(i)];
    const double lo = joint.limits.lower - kLimitSlack, hi = joint.limits.upper + kLimitSlack;
    if (joint.type == JointType::revolute) {
      while (q[i] > hi && q[i] - kTurn >= lo) q[i] -= kTurn;
      while (q[i] < lo && q[i] + kTurn <= hi) q[i] += kTurn;
    }
    if (q[i] < lo || q[i] > hi) return false;
  }
  return true;
}

double InverseKinematics::smallest_singular_value() {
  tool_jacobian(q_, J_);
  J_.bottomRows<3>() /= length_;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_);
  return svd.singularValues().minCoeff();
}

IkSolution InverseKinematics::solve(const SE3& target, const Eigen::Ref<const Eigen::VectorXd>& seed) {
  IkSolution best;
  double best_error = std::numeric_limits<double>::infinity();
  Random rng(options_.restart_seed);
  for (int start = 0; start <= options_.restarts; ++start) {
    if (start == 0) {
      q_ = seed;
    } else {
      for (int i = 0; i < model_.dof(); ++i) {
        const JointLimits& l = model_.joints[static_cast<std::size_t>(i)].limits;
        q_[i] = rng.uniform(l.lower, l.upper);
      }
    }
    const int iterations = descend(target);
    const SE3 f = forward_kinematics(model_, q_);
    const double dp = (target.p - f.p).norm(), dw = rotation_angle_between(f.R, target.R);
    const bool inside = within_limits(q_);
    const bool reached = dp <= options_.position_tolerance && dw <= options_.orientation_tolerance && inside;
    const double error = dw + dp / length_ + (inside ? 0.0 : 1.0);
    if (reached || error < best_error) {
      best_error = error;
      best = {q_, IkStatus::unreachable, dp, dw, iterations, start + 1};
    }
    if (reached) {
      best.status = smallest_singular_value() < options_.singular_threshold ? IkStatus::singular : IkStatus::reached;
      return best;
    }
  }
  best.starts = options_.restarts + 1;
  return best;
}

}  // namespace poecal
