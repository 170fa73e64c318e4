// Internal: what every identification method shares besides its rows: the
// stopping rule (docs/method.md, Identification) and Levenberg-Marquardt damping of
// any step that would raise the method's cost.
#pragma once

#include "poecal/estimate/identification.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <optional>

namespace poecal::detail {

/// Both RMS errors of `b` within `tolerance` (relative) of those of `a`.
bool rms_settled(const IterationRecord& a, const IterationRecord& b, double tolerance);

/// min |A x - b|^2 + lambda |D x|^2 with D the column norms of A (Marquardt's
/// scaling, so the damping does not depend on the parameters' units); lambda = 0
/// is the Gauss-Newton step, solved in the identifiable subspace.
Eigen::VectorXd damped_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double lambda,
                                double rank_tolerance);

/// Damping schedule: Gauss-Newton first; when its step raises the cost,
/// lambda from a tenth of the damping that worked last (else 1e-4) up by
/// tens to 1e7. The last is a step of about 1e-7 of the Gauss-Newton one along
/// the gradient; when even that raises the cost, the iterate is a minimum to
/// rounding. Starting below the last damping lets the steps grow again along
/// a long curved valley (a weakly identified direction of noisy data), where
/// restarting at 1e-4 crawled at a thousandth of the Gauss-Newton step.
inline constexpr double kFirstDamping = 1e-4;
inline constexpr double kDampingGrowth = 10;
inline constexpr double kSmallestDamping = 1e-12;
inline constexpr double kLargestDamping = 1e7;

/// Levenberg-Marquardt as the fallback of Gauss-Newton: `solve(lambda)` gives the
/// step for a damping, `trial(x)` the cost after it (infinite where the model is
/// undefined). Damps harder until a step does not raise `cost`; returns that
/// step's lambda, or nullopt when none was found, and keeps it in `last` for
/// the next update. The caller keeps the state of the last trial, which is the
/// accepted one.
template <typename Solve, typename Trial>
std::optional<double> descend(double cost, bool damping, Solve&& solve, Trial&& trial, double& last) {
  if (trial(solve(0.0)) <= cost || !damping) {
    last = 0;
    return 0.0;
  }
  double lambda = last > 0 ? std::max(last / kDampingGrowth, kSmallestDamping) : kFirstDamping;
  for (; lambda <= kLargestDamping * 1.000001; lambda *= kDampingGrowth)
    if (trial(solve(lambda)) <= cost) {
      last = lambda;
      return lambda;
    }
  return std::nullopt;
}

}  // namespace poecal::detail
