// Compensation (the fourth step of calibration): the joint values that put
// the calibrated robot at a target tool pose, by damped least-squares Newton
// (Levenberg-Marquardt) on its POE model.
#pragma once

#include "poecal/core/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cstdint>
#include <string_view>

namespace poecal {

/// reached: within the tolerances and the joint limits; singular: reached at a
/// configuration whose Jacobian has (nearly) lost rank, where the joint values
/// are not determined; unreachable: no start converged within the limits.
enum class IkStatus { reached, singular, unreachable };
std::string_view ik_status_name(IkStatus status);

struct IkOptions {
  int max_iterations = 100;
  /// Success, in m and rad (the accuracy target).
  double position_tolerance = 1e-9;
  double orientation_tolerance = 1e-9;
  /// Starts tried after the seed when it does not converge (deterministic).
  int restarts = 24;
  std::uint64_t restart_seed = 1;
  /// Smallest singular value of the Jacobian (rows [dw; dp / L], L the reach of
  /// the home pose) below which the solution counts as singular.
  double singular_threshold = 1e-6;
};

struct IkSolution {
  Eigen::VectorXd q;
  IkStatus status = IkStatus::unreachable;
  double position_residual = 0;     // |p_target - p(q)|, m
  double orientation_residual = 0;  // angle of R(q)^T R_target, rad
  int iterations = 0;               // of the start that was kept
  int starts = 0;                   // starts tried
};

/// Solves f(q) = target for one model; keeps its buffers across calls, so
/// solving a file of targets does not allocate per target.
class InverseKinematics {
 public:
  explicit InverseKinematics(const Model& model, IkOptions options = {});

  /// From `seed` first, then from deterministic restarts within the limits.
  IkSolution solve(const SE3& target, const Eigen::Ref<const Eigen::VectorXd>& seed);

  /// Rows [dw; dp] of the tool at q: the space Jacobian with its translation
  /// rows moved from the origin of {S} to the tool point, J_v - hat(p) J_w.
  SE3 tool_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                    Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const;

 private:
  /// Levenberg-Marquardt from q_; returns the iterations taken.
  int descend(const SE3& target);
  double cost(const SE3& target, const SE3& f, Eigen::Ref<Vec6> e) const;
  bool within_limits(Eigen::VectorXd& q) const;
  double smallest_singular_value();

  const Model& model_;
  IkOptions options_;
  double length_;  // L: makes metres and radians comparable in the cost
  Eigen::VectorXd q_, trial_, step_, gradient_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
  Eigen::MatrixXd normal_, damped_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Vec6 e_, trial_e_;
};

}  // namespace poecal
