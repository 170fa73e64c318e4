#include "identifier.hpp"

#include "poecal/core/error.hpp"

#include "iteration_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poecal::detail {

namespace {

/// The cost of some groups of a pass: their weighted sum of squared residuals.
double group_cost(const std::vector<Accumulator>& acc, const std::vector<std::size_t>& groups,
                  const std::vector<double>& sigma) {
  double cost = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) cost += acc[groups[g]].qr().sum_of_squares() / (sigma[g] * sigma[g]);
  return cost;
}

/// How much a step lowered the cost in chi-square units (each group's sum of
/// squares over its variance, estimated from its residuals before the step):
/// a parameter moved by one standard deviation changes it by about 1.
double chi_square_drop(const std::vector<Accumulator>& before, const std::vector<Accumulator>& after,
                       const std::vector<std::size_t>& groups) {
  double drop = 0;
  for (const std::size_t g : groups) {
    const StackedQr &b = before[g].qr(), &a = after[g].qr();
    if (!(b.sum_of_squares() > 0)) return std::numeric_limits<double>::infinity();
    drop += static_cast<double>(b.rows()) * (1 - a.sum_of_squares() / b.sum_of_squares());
  }
  return drop;
}

}  // namespace

Rows Identifier::rows_of(Method method) const {
  if (data_.kind == MeasurementKind::point) return Rows::position;
  if (method == Method::mim) return Rows::rotation;
  if (method == Method::ml || method == Method::robust) return detail::ml_rows(data_.kind);
  return Rows::twist;  // TIM, and the baselines' error (the same y)
}

Rows Identifier::pass_rows() const {
  const Rows rows = rows_of(options_.method);
  return rows == Rows::rotation ? Rows::split : rows;
}

Identifier::Pass Identifier::make_pass() const {
  Pass p;
  const Rows rows = rows_of(options_.method);
  if (rows == Rows::rotation) p.acc = {Accumulator(rows_.position()), Accumulator(rows_.orientation())};
  else p.acc.assign(rows == Rows::split ? 2 : 1, Accumulator(active_));
  if (options_.method == Method::robust) p.squares.assign(data_.size(), {0.0, 0.0});
  return p;
}

void Identifier::run_pass(const Eigen::VectorXd& eta, Pass& pass) {
  pass.errors = rows_.run(eta, pass_rows(), &pass.acc[0], pass.acc.size() > 1 ? &pass.acc[1] : nullptr,
                          weights_.empty() ? nullptr : &weights_, pass.squares.empty() ? nullptr : &pass.squares);
}

void Identifier::check_equation_count() const {
  const Rows rows = rows_of(options_.method);
  // MIM solves its two halves separately, each from three rows per pose; the
  // nine coordinates of three points on one rigid body carry six independent equations.
  const int per_pose = rows == Rows::rotation || rows == Rows::smr_points ? 6 : detail::rows_per_pose(rows);
  const auto equations = static_cast<std::size_t>(per_pose) * data_.size();
  const auto n = active_.size();
  if (equations > n) return;
  throw NotIdentifiableError(fmt::format(
      "{}: {} poses of {} data give {} independent equations for {} parameters; at least {} poses are needed",
      data_.source, data_.size(), kind_name(data_.kind), equations, n, n / static_cast<std::size_t>(per_pose) + 1));
}

IterationRecord Identifier::record(const Pass& pass, int index) const {
  IterationRecord r;
  r.index = index;
  const ErrorSums& e = pass.errors;
  const auto n = static_cast<double>(std::max<std::size_t>(e.poses, 1));
  r.position_rms = std::sqrt(e.position / n);
  if (data_.has_orientation()) r.orientation_rms = std::sqrt(e.orientation / n);
  for (const Accumulator& a : pass.acc) r.cost += a.qr().sum_of_squares();
  return r;
}

/// Non-finite errors (coordinates so large that their squares overflow, or an
/// update that blew up) would put NaN in every result: stop instead.
void Identifier::check_finite(const IterationRecord& r) const {
  if (std::isfinite(r.position_rms) && (!r.orientation_rms || std::isfinite(*r.orientation_rms))) return;
  throw NotIdentifiableError(fmt::format(
      "{}: the identification diverged: the errors at iteration {} are not finite (position RMS {} m); check the "
      "data's units and magnitudes",
      data_.source, r.index, r.position_rms));
}

/// Moves eta along the step `gn` solved from `groups` of the current pass, damped
/// while it would raise those groups' cost; on return the current pass is at the
/// new eta. False when no step lowers the cost.
bool Identifier::descend_in(const std::vector<std::size_t>& groups, const std::vector<double>& sigma,
                            const GroupSolve& gn) {
  if (!gn.x.allFinite())
    throw NotIdentifiableError(fmt::format("{}: the identification diverged: the update is not finite", data_.source));
  const std::vector<int>& columns = current_.acc[groups.front()].columns();
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  const auto solve = [&](double lambda) -> Eigen::VectorXd {
    if (lambda == 0) return gn.x;
    if (A.size() == 0) {
      const auto n = static_cast<Eigen::Index>(columns.size());
      A.resize(static_cast<Eigen::Index>(groups.size()) * n, n);
      b.resize(A.rows());
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const StackedQr& q = current_.acc[groups[g]].qr();
        A.middleRows(static_cast<Eigen::Index>(g) * n, n) = q.R() / sigma[g];
        b.segment(static_cast<Eigen::Index>(g) * n, n) = q.z() / sigma[g];
      }
    }
    return detail::damped_solution(A, b, lambda, options_.rank_tolerance);
  };
  Eigen::VectorXd eta = eta_;
  double step = 0;
  const auto trial = [&](const Eigen::VectorXd& x) {
    eta = eta_;
    for (std::size_t j = 0; j < columns.size(); ++j) eta[columns[j]] += x[static_cast<Eigen::Index>(j)];
    step = x.lpNorm<Eigen::Infinity>();
    if (!model_.valid(eta)) return std::numeric_limits<double>::infinity();
    run_pass(eta, trial_);
    return group_cost(trial_.acc, groups, sigma);
  };
  // a damping memory per sub-problem: {0, 1}, {1} and {0} are scaled differently
  double& last = last_damping_[groups.size() > 1 ? 2 : groups.front()];
  const std::optional<double> lambda =
      detail::descend(group_cost(current_.acc, groups, sigma), options_.damping, solve, trial, last);
  if (!lambda) return false;
  if (!model_.valid(eta))
    throw NotIdentifiableError(fmt::format("{}: the identification diverged (a joint direction left the unit disc)",
                                           data_.source));
  eta_ = eta;
  last_chi_square_drop_ = std::max(last_chi_square_drop_, chi_square_drop(current_.acc, trial_.acc, groups));
  std::swap(current_, trial_);
  last_step_ = std::max(last_step_, step);
  return true;
}

/// One update of eta; false when no step lowers the cost. The current pass
/// holds the method's rows at eta before and after.
bool Identifier::step(Method method) {
  const double tol = options_.rank_tolerance;
  const Rows rows = rows_of(method);
  last_step_ = 0;
  last_chi_square_drop_ = 0;
  if (method == Method::robust) return robust_step();
  if (rows == Rows::split) {
    std::vector<double> sigma = sigma_;
    const std::vector<const StackedQr*> qr{&current_.acc[0].qr(), &current_.acc[1].qr()};
    const GroupSolve s = options_.sigma ? solve_groups(qr, sigma, tol, false)
                                        : solve_variance_components(qr, sigma, tol);
    sigma_ = sigma;
    return descend_in({0, 1}, sigma, s);
  }
  if (rows == Rows::rotation) {  // MIM: orientation first, then position at the updated eta
    if (!descend_in({1}, {1.0}, solve_groups({&current_.acc[1].qr()}, {1.0}, tol, false))) return false;
    return descend_in({0}, {1.0}, solve_groups({&current_.acc[0].qr()}, {1.0}, tol, false));
  }
  return descend_in({0}, {1.0}, solve_groups({&current_.acc[0].qr()}, {1.0}, tol, false));
}

/// Steps with `method` until the stopping rule holds or after
/// options.max_iterations steps, recording each iterate.
void Identifier::iterate(Method method, IdentificationResult& result) {
  int quiet = 0;  // updates in a row within the noise
  for (int it = 1;; ++it) {
    result.converged = false;
    if (it > options_.max_iterations) {
      result.stop_reason = StopReason::max_iterations;
      return;
    }
    if (!step(method)) {  // no step lowers the cost: a minimum to rounding
      result.converged = true;
      result.stop_reason = StopReason::no_descent;
      return;
    }
    result.iterations.push_back(record(current_, result.iterations.back().index + 1));
    check_finite(result.iterations.back());
    result.converged = true;
    if (last_step_ < options_.step_tolerance) {
      result.stop_reason = StopReason::step_below_tolerance;
      return;
    }
    if (detail::rms_settled(result.iterations[result.iterations.size() - 2], result.iterations.back(),
                            options_.rms_tolerance)) {
      result.stop_reason = StopReason::rms_settled;
      return;
    }
    quiet = last_chi_square_drop_ < options_.noise_cost_tolerance ? quiet + 1 : 0;
    if (quiet == 2) {
      result.stop_reason = StopReason::within_noise;
      return;
    }
  }
}

IdentificationResult Identifier::run() {
  check();
  if (options_.sigma) sigma_ = {options_.sigma->position, options_.sigma->orientation};
  const Method method = options_.method;
  current_ = make_pass();
  trial_ = make_pass();

  IdentificationResult result;
  result.method = method;
  run_pass(eta_, current_);
  result.iterations.push_back(record(current_, 0));
  check_finite(result.iterations.back());
  // Robust: ML to convergence first, then as many reweighted steps again.
  iterate(method == Method::robust ? Method::ml : method, result);
  if (method == Method::robust) {
    iterate(Method::robust, result);
    reweight(false);  // the weights of the final residuals, and the rows under them
    run_pass(eta_, current_);
    result.robust = robust_weights();
  }

  // The loop ends right after a pass at the final eta: ML's rows are there already.
  const Rows rows = rows_of(method);
  const bool ml_rows_at_solution = method == Method::ml || method == Method::robust || rows == Rows::position;
  result.identifiability = identifiability(ml_rows_at_solution ? &current_.acc : nullptr);
  result.eta = eta_;
  result.identified = active_;
  result.sigma_position = sigma_[0];
  if (rows_of(Method::ml) == Rows::split) result.sigma_orientation = sigma_[1];
  result.sigma_estimated = !options_.sigma.has_value();
  return result;
}

}  // namespace poecal::detail
