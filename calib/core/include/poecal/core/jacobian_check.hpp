// Jacobian checks, after Ceres' GradientChecker: central differences of a
// function f: R^n -> R^m, or of one with values in SO(3) or SE(3) differenced
// by left or right perturbation, compared column by column with an analytic
// Jacobian. The result reports the numeric Jacobian and the errors; the caller
// judges them (the tests assert on them).
#pragma once

#include "poecal/core/lie.hpp"

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace poecal {

/// Central differences with step h err by h^2 |f'''| / 6 (truncation) plus
/// eps |f| / h (rounding): h = eps^(1/3) = 6.1e-6 balances them at about
/// eps^(2/3) = 3.7e-11 per unit of scale (of x, of f and of its derivatives).
/// The step is absolute: it suits arguments of order 1.
inline const double kCentralDifferenceStep = std::cbrt(std::numeric_limits<double>::epsilon());

/// The error allowed per unit of scale at that step: 1e3 eps^(2/3) = 3.7e-8,
/// room for the constants of the truncation and rounding terms.
inline const double kCentralDifferenceTolerance = 1e3 * std::pow(std::numeric_limits<double>::epsilon(), 2.0 / 3.0);

/// How the values of a Lie-group-valued f are differenced. left: the Jacobian J
/// with f(x + d) = exp(hat(J d)) f(x), the numeric column vee(log(f(x + h e_k)
/// f(x - h e_k)^-1)) / 2h (this project's convention: identification Jacobians,
/// the left Jacobians of exp). right: f(x + d) = f(x) exp(hat(J d)), the column
/// vee(log(f(x - h e_k)^-1 f(x + h e_k))) / 2h.
enum class Perturbation { left, right };

/// The comparison of an analytic Jacobian J with the numeric one N, by columns:
/// e_k = |J e_k - N e_k| (Euclidean), a NaN or infinite column counts as infinite.
struct JacobianCheck {
  Eigen::MatrixXd analytic;      ///< J, m x n, as given
  Eigen::MatrixXd numeric;       ///< N, m x n
  Eigen::VectorXd column_error;  ///< e_k, n entries
  /// The largest e_k, and its column (-1 when n = 0).
  double max_absolute_error = 0;
  Eigen::Index worst_absolute_column = -1;
  /// The largest e_k / max(1, |J e_k|): relative for long columns, absolute
  /// for short ones (whose numeric value is mostly rounding), and its column.
  double max_relative_error = 0;
  Eigen::Index worst_relative_column = -1;

  /// "largest error 1.2e-09 in column 3 (relative 4.0e-10 in column 3)", then
  /// J e_k and N e_k of the column with the largest error.
  std::string summary() const;
};

/// Compares `analytic` with `numeric`; std::invalid_argument if their shapes differ.
JacobianCheck compare_jacobians(const Eigen::Ref<const Eigen::MatrixXd>& analytic, Eigen::MatrixXd numeric);

/// a - b for vector values (any Eigen vector, as an Eigen::VectorXd) and for doubles.
struct VectorMinus {
  template <typename A, typename B>
  auto operator()(const A& a, const B& b) const {
    if constexpr (std::is_arithmetic_v<A>) return a - b;
    else return Eigen::VectorXd(a - b);
  }
};

/// N e_k = minus(f(x + h e_k), f(x - h e_k)) / 2h for f of any value type,
/// `minus(a, b)` the tangent vector from b to a (an Eigen vector or a double).
/// `rows` is m, the size of the result when n = 0.
template <typename F, typename Minus>
Eigen::MatrixXd central_differences(const F& f, const Eigen::VectorXd& x, const Minus& minus, Eigen::Index rows,
                                    double h = kCentralDifferenceStep) {
  Eigen::MatrixXd N(rows, x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x, less = x;
    plus[k] += h;
    less[k] -= h;
    const auto d = minus(f(plus), f(less));
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(d)>>) {
      if (N.rows() != 1) N.resize(1, x.size());
      N(0, k) = d / (2 * h);
    } else {
      if (N.rows() != d.size()) N.resize(d.size(), x.size());
      N.col(k) = d / (2 * h);
    }
  }
  return N;
}

/// The general form: f's values differenced by `minus`, as in central_differences.
template <typename F, typename Minus>
JacobianCheck check_jacobian_with(const F& f, const Eigen::VectorXd& x,
                                  const Eigen::Ref<const Eigen::MatrixXd>& analytic, const Minus& minus,
                                  double h = kCentralDifferenceStep) {
  return compare_jacobians(analytic, central_differences(f, x, minus, analytic.rows(), h));
}

/// f: R^n -> R^m (a vector or, for m = 1, a double): N e_k = (f(x + h e_k) - f(x - h e_k)) / 2h.
template <typename F>
JacobianCheck check_jacobian(const F& f, const Eigen::VectorXd& x, const Eigen::Ref<const Eigen::MatrixXd>& analytic,
                             double h = kCentralDifferenceStep) {
  return check_jacobian_with(f, x, analytic, VectorMinus{}, h);
}

/// f: R^n -> SO(3) (a Mat3), 3 x n: N e_k = log(f(x + h e_k) f(x - h e_k)^T) / 2h
/// (left) or log(f(x - h e_k)^T f(x + h e_k)) / 2h (right).
template <typename F>
JacobianCheck check_rotation_jacobian(const F& f, const Eigen::VectorXd& x,
                                      const Eigen::Ref<const Eigen::MatrixXd>& analytic,
                                      Perturbation side = Perturbation::left, double h = kCentralDifferenceStep) {
  const auto minus = [side](const Mat3& a, const Mat3& b) {
    return side == Perturbation::left ? log_so3(a * b.transpose()) : log_so3(b.transpose() * a);
  };
  return check_jacobian_with(f, x, analytic, minus, h);
}

/// f: R^n -> SE(3), 6 x n in twist coordinates [w; v]: N e_k = log(f(x + h e_k)
/// f(x - h e_k)^-1) / 2h (left) or log(f(x - h e_k)^-1 f(x + h e_k)) / 2h (right).
template <typename F>
JacobianCheck check_pose_jacobian(const F& f, const Eigen::VectorXd& x,
                                  const Eigen::Ref<const Eigen::MatrixXd>& analytic,
                                  Perturbation side = Perturbation::left, double h = kCentralDifferenceStep) {
  const auto minus = [side](const SE3& a, const SE3& b) {
    return side == Perturbation::left ? log_se3(a * b.inverse()) : log_se3(b.inverse() * a);
  };
  return check_jacobian_with(f, x, analytic, minus, h);
}

}  // namespace poecal
