// Observability of a stacked identification Jacobian: the column-scaled
// singular values and the indices built from them (O1 of Borm and Menq, O5 of
// Nahvi and Hollerbach, D-optimality), and the parameter covariance.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace poecal {

/// Of A D^-1, where A is the noise-weighted Jacobian (rows divided by their
/// sigmas) and D = diag(|A_j|) scales every column to unit norm, so that the
/// numbers do not depend on the units of the parameters.
struct Observability {
  Eigen::VectorXd singular_values;  // descending
  int rank = 0;
  double condition_number = 0;  // sigma_max / sigma_min; inf if singular
  double o1 = 0;                // (sigma_1 ... sigma_n)^(1/n) / sqrt(m)
  double o5 = 0;                // sigma_min^2 / sigma_max
  double log_det = 0;           // log det(D^-1 A^T A D^-1) = 2 sum log sigma_i; -inf if singular
};

/// `A`: any matrix with the Jacobian's A^T A (its triangular factor R will
/// do); `poses`: the m of O1; a column of zero norm stays unscaled.
Observability observability(const Eigen::Ref<const Eigen::MatrixXd>& A, int poses, double rank_tolerance);

/// The same indices from the column-scaled singular values alone.
Observability observability_from_singular_values(Eigen::VectorXd singular_values, int poses, double rank_tolerance);

/// C = (A^T A)^+ of the noise-weighted Jacobian (the covariance of the
/// estimate when the rows are weighted by the true sigmas), as standard
/// deviations sqrt(C_jj) and correlations rho_ij = C_ij / sqrt(C_ii C_jj).
struct ParameterCovariance {
  Eigen::VectorXd standard_deviations;
  Eigen::MatrixXd correlation;
};

ParameterCovariance parameter_covariance(const Eigen::Ref<const Eigen::MatrixXd>& A, double rank_tolerance);

/// A pair of parameters (column indices, i < j) whose estimates correlate.
struct Correlation {
  int i = 0, j = 0;
  double rho = 0;
};

/// Every pair with |rho| above `threshold`, strongest first.
std::vector<Correlation> strong_correlations(const Eigen::MatrixXd& correlation, double threshold);

}  // namespace poecal
