// Internal: Huber's weights of the robust estimator (docs/method.md, Identification
// beyond the paper), one per pose and unit block of ML's residual.
#pragma once

#include "residual_rows.hpp"

#include <array>
#include <vector>

namespace poecal::detail {

/// Huber's threshold c_d on a block's standardised residual u = |y_b| / s (the
/// norm of its d rows over the group's scale s, per row), weight min(1, c_d / u).
/// docs/method.md names no threshold: c_1 = 1.345 is the usual one, which makes the
/// estimator 95% efficient at the normal distribution; c_3 and c_9 have that
/// same efficiency for blocks of 3 and 9 rows (a larger c would also do so on
/// sqrt(d) times the RMS, but bounds an outlier's pull less tightly).
double huber_threshold(int d);

/// min(1, k / u).
double huber_weight(double u, double k);

/// The median of `values`, which it reorders (the mean of the middle two for
/// an even count); `values` must not be empty.
double median_in_place(std::vector<double>& values);

/// The median of the chi-square distribution with d degrees of freedom; d is
/// a block's row count (1, 3 or 9).
double chi_square_median(int d);

/// The rows a block of each unit group has in the robust method's residual
/// (0: no such group).
std::array<int, 2> block_rows(Rows rows);

/// MAD generalised to blocks of d rows: with Gaussian noise of deviation s per
/// component, |y_b|^2 / s^2 is chi-square with d degrees of freedom, so
/// s = sqrt(median_b |y_b|^2 / chi_square_median(d)); times `redundancy`
/// (sqrt(N / (N - n)), as ML's sigmas are corrected for the degrees of
/// freedom). Never below `floor`. `scratch` keeps its allocation between calls.
double robust_scale(const PerBlock& squares, int group, int d, double redundancy, double floor,
                    std::vector<double>& scratch);

/// Huber's weight of every block from its squared residual and its group's scale.
void huber_weights(const PerBlock& squares, const std::array<int, 2>& d, const std::array<double, 2>& scale,
                   PerBlock& weights);

}  // namespace poecal::detail
