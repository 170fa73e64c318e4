// Internal: what every identification method shares besides its rows: the
// stopping rule (METHOD.md, Identification) and Levenberg-Marquardt damping of
// any step that would raise the method's cost.
#pragma once

#include "poecal/calib/identification.hpp"

#include <Eigen/Core>

#include <optional>

namespace poecal::detail {

/// Both RMS errors of `b` within `tolerance` (relative) of those of `a`.
bool rms_settled(const IterationRecord& a, const IterationRecord& b, double tolerance);

/// min |A x - b|^2 + lambda |D x|^2 with D the column norms of A (Marquardt's
/// scaling, so the damping does not depend on the parameters' units); lambda = 0
/// is the Gauss-Newton step, solved in the identifiable subspace.
Eigen::VectorXd damped_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double lambda,
                                double rank_tolerance);

/// Damping schedule: Gauss-Newton first, then lambda = 1e-4, 1e-3, ... 1e7. The
/// last is a step of about 1e-7 of the Gauss-Newton one along the gradient;
/// when even that raises the cost, the iterate is a minimum to rounding.
inline constexpr double kFirstDamping = 1e-4;
inline constexpr double kDampingGrowth = 10;
inline constexpr int kDampingSteps = 12;

/// Levenberg-Marquardt as the fallback of Gauss-Newton: `solve(lambda)` gives the
/// step for a damping, `trial(x)` the cost after it (infinite where the model is
/// undefined). Damps harder until a step does not raise `cost`; returns that
/// step's lambda, or nullopt when none was found. The caller keeps the state of
/// the last trial, which is the accepted one.
template <typename Solve, typename Trial>
std::optional<double> descend(double cost, bool damping, Solve&& solve, Trial&& trial) {
  double lambda = 0;
  for (int k = 0; k <= kDampingSteps; ++k) {
    if (trial(solve(lambda)) <= cost || !damping) return lambda;
    lambda = k == 0 ? kFirstDamping : lambda * kDampingGrowth;
  }
  return std::nullopt;
}

}  // namespace poecal::detail
