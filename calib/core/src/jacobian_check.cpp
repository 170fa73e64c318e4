#include "poecal/core/jacobian_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace poecal {

namespace {

std::string row(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:.9g}", i ? " " : "", v[i]);
  return s;
}

}  // namespace

JacobianCheck compare_jacobians(const Eigen::Ref<const Eigen::MatrixXd>& analytic, Eigen::MatrixXd numeric) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols())
    throw std::invalid_argument(fmt::format("compare_jacobians: the analytic Jacobian is {}x{}, the numeric one {}x{}",
                                            analytic.rows(), analytic.cols(), numeric.rows(), numeric.cols()));
  JacobianCheck c;
  c.analytic = analytic;
  c.numeric = std::move(numeric);
  c.column_error.resize(c.analytic.cols());
  for (Eigen::Index k = 0; k < c.analytic.cols(); ++k) {
    double e = (c.analytic.col(k) - c.numeric.col(k)).norm();
    if (!std::isfinite(e)) e = std::numeric_limits<double>::infinity();
    c.column_error[k] = e;
    const double relative = e / std::max(1.0, c.analytic.col(k).norm());
    if (c.worst_absolute_column < 0 || e > c.max_absolute_error) {
      c.max_absolute_error = e;
      c.worst_absolute_column = k;
    }
    if (c.worst_relative_column < 0 || relative > c.max_relative_error) {
      c.max_relative_error = relative;
      c.worst_relative_column = k;
    }
  }
  return c;
}

std::string JacobianCheck::summary() const {
  if (worst_absolute_column < 0) return fmt::format("no columns ({} rows)", numeric.rows());
  const Eigen::Index k = worst_absolute_column;
  return fmt::format("largest error {:.3g} in column {} (relative {:.3g} in column {}); column {}: analytic [{}], "
                     "numeric [{}]",
                     max_absolute_error, k, max_relative_error, worst_relative_column, k, row(analytic.col(k)),
                     row(numeric.col(k)));
}

}  // namespace poecal
