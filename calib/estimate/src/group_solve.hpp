// Internal: weighted least-squares solves of the stacked row groups
// (position, rotation) from their triangular factors, and ML's estimate of
// each group's sigma by variance components.
#pragma once

#include "poecal/estimate/least_squares.hpp"

#include <Eigen/Core>

#include <vector>

namespace poecal::detail {

/// Sigmas never fall below this: on noise-free data the residuals vanish and
/// the weights must stay finite.
inline constexpr double kSigmaFloor = 1e-13;

/// A weighted solve of one or two row groups (position, rotation), with what
/// variance-component estimation needs: each group's post-fit residual sum of
/// squares and its redundancy n_g - tr(H_g).
struct GroupSolve {
  Eigen::VectorXd x;
  std::vector<double> post_rss, redundancy;
};

/// The weighted solution from every group's factor (rows divided by its
/// sigma); with `with_traces`, also each group's post-fit sum of squares and
/// redundancy.
GroupSolve solve_groups(const std::vector<const StackedQr*>& groups, const std::vector<double>& sigma,
                        double rank_tolerance, bool with_traces = true);

/// ML's weights: each group's sigma re-estimated from its own post-fit
/// residuals (variance components, corrected for the degrees of freedom) until
/// they settle; for Gaussian noise this is the maximum-likelihood estimate.
GroupSolve solve_variance_components(const std::vector<const StackedQr*>& groups, std::vector<double>& sigma,
                                     double rank_tolerance);

}  // namespace poecal::detail
