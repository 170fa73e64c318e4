#include "poecal/calib/identification.hpp"

#include "poecal/calib/error.hpp"
#include "poecal/calib/least_squares.hpp"
#include "poecal/calib/rigid_body.hpp"

#include "baseline_identification.hpp"
#include "iteration_control.hpp"
#include "residual_rows.hpp"
#include "robust_weights.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace poecal {

std::string_view method_name(Method method) {
  switch (method) {
    case Method::ml: return "ml";
    case Method::mim: return "mim";
    case Method::tim: return "tim";
    case Method::cm2: return "cm2";
    case Method::cm3: return "cm3";
    case Method::cm4: return "cm4";
    case Method::dh: return "dh";
    case Method::robust: return "robust";
  }
  return "?";
}

const std::vector<Method>& all_methods() {
  static const std::vector<Method> methods{Method::tim, Method::mim, Method::ml, Method::robust,
                                           Method::cm2, Method::cm3, Method::cm4, Method::dh};
  return methods;
}

bool is_baseline(Method method) {
  return method == Method::cm2 || method == Method::cm3 || method == Method::cm4 || method == Method::dh;
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : all_methods())
    if (method_name(m) == name) return m;
  return std::nullopt;
}

std::string_view stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::step_below_tolerance: return "step below tolerance";
    case StopReason::rms_settled: return "rms settled";
    case StopReason::max_iterations: return "maximum iterations";
    case StopReason::no_descent: return "no step lowers the cost";
  }
  return "?";
}

std::array<Vec3, 3> smr_layout(const MeasurementSet& data) {
  const std::vector<Vec3> layout = body_layout(data);
  if (layout.size() < 3) return {};
  return {layout[0], layout[1], layout[2]};
}

namespace {

using detail::Accumulator;
using detail::ErrorSums;
using detail::Rows;

/// Sigmas never fall below this: on noise-free data the residuals vanish and
/// the weights must stay finite.
constexpr double kSigmaFloor = 1e-13;

/// A weighted solve of one or two row groups (position, rotation), with what
/// variance-component estimation needs: each group's post-fit residual sum of
/// squares and its redundancy n_g - tr(H_g).
struct GroupSolve {
  Eigen::VectorXd x;
  std::vector<double> post_rss, redundancy;
};

/// The minimum-norm solution of A x = b and, if asked, tr(H_g) for every
/// n-row group of A: the group's block of the hat matrix A A^+ (the full
/// problem's hat matrix has the same traces).
struct StackedSolve {
  Eigen::VectorXd x;
  std::vector<double> traces;
};

StackedSolve solve_stacked(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int groups, double rank_tolerance,
                           bool with_traces) {
  const auto n = A.cols();
  StackedSolve s;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.rows(), n);
  qr.setThreshold(rank_tolerance);
  qr.compute(A);
  if (qr.rank() == n) {
    s.x = qr.solve(b);
    if (!with_traces) return s;
    // A P = Q R, so H = (A P R^-1)(A P R^-1)^T and tr(H_g) = |A_g P R^-1|_F^2.
    const auto R = qr.matrixR().topLeftCorner(n, n).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd X = R.transpose().solve((A * qr.colsPermutation()).transpose());
    for (int g = 0; g < groups; ++g) s.traces.push_back(X.middleCols(g * n, n).squaredNorm());
    return s;
  }
  // Rank deficient: the undetermined combinations stay where they are.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A.rows(), n);
  cod.setThreshold(rank_tolerance);
  cod.compute(A);
  s.x = cod.solve(b);
  if (!with_traces) return s;
  const Eigen::MatrixXd H = A * cod.pseudoInverse();
  for (int g = 0; g < groups; ++g) s.traces.push_back(H.diagonal().segment(g * n, n).sum());
  return s;
}

GroupSolve solve_groups(const std::vector<const StackedQr*>& groups, const std::vector<double>& sigma,
                        double rank_tolerance, bool with_traces = true) {
  const int n = groups.front()->cols();
  const auto G = static_cast<int>(groups.size());
  Eigen::MatrixXd A(G * n, n);
  Eigen::VectorXd b(G * n);
  for (int g = 0; g < G; ++g) {
    A.middleRows(g * n, n) = groups[static_cast<std::size_t>(g)]->R() / sigma[static_cast<std::size_t>(g)];
    b.segment(g * n, n) = groups[static_cast<std::size_t>(g)]->z() / sigma[static_cast<std::size_t>(g)];
  }
  StackedSolve solved = solve_stacked(A, b, G, rank_tolerance, with_traces);
  GroupSolve s;
  s.x = std::move(solved.x);
  if (!with_traces) return s;
  for (int g = 0; g < G; ++g) {
    const StackedQr& q = *groups[static_cast<std::size_t>(g)];
    s.post_rss.push_back((q.z() - q.R() * s.x).squaredNorm() + std::max(0.0, q.sum_of_squares() - q.z().squaredNorm()));
    s.redundancy.push_back(static_cast<double>(q.rows()) - solved.traces[static_cast<std::size_t>(g)]);
  }
  return s;
}

/// ML's weights: each group's sigma re-estimated from its own post-fit
/// residuals (variance components, corrected for the degrees of freedom) until
/// they settle; for Gaussian noise this is the maximum-likelihood estimate.
GroupSolve solve_variance_components(const std::vector<const StackedQr*>& groups, std::vector<double>& sigma,
                                     double rank_tolerance) {
  constexpr int kMaxRounds = 20;
  constexpr double kSettled = 1e-6;
  GroupSolve s;
  for (int round = 0; round < kMaxRounds; ++round) {
    s = solve_groups(groups, sigma, rank_tolerance);
    double change = 0;
    for (std::size_t g = 0; g < sigma.size(); ++g) {
      if (s.redundancy[g] < 0.5) continue;  // nothing left to estimate this group from
      const double next = std::max(kSigmaFloor, std::sqrt(s.post_rss[g] / s.redundancy[g]));
      change = std::max(change, std::abs(next - sigma[g]) / sigma[g]);
      sigma[g] = next;
    }
    if (change < kSettled) break;
  }
  return s;
}

class Identifier {
 public:
  Identifier(const MinimalModel& model, const MeasurementSet& data, const IdentificationOptions& options)
      : model_(model),
        data_(data),
        options_(options),
        eta_(Eigen::VectorXd::Zero(model.parameter_count())),
        rows_(model, data),
        active_(rows_.active()) {}

  IdentificationResult run();
  void check() const {
    check_joint_count(data_, model_.nominal());
    check_equation_count();
    // Huber's threshold and the robust scale are set for blocks of 1, 3 and 9 rows
    if (options_.method == Method::robust && data_.kind == MeasurementKind::points && data_.points_per_pose != 3)
      throw UsageError(fmt::format("method robust cannot handle points data with {} points per pose, only 3 (as "
                                   "smr3); ml handles any number",
                                   data_.points_per_pose));
  }
  /// Fills in what a baseline's result shares with the others at its eta.
  IdentificationResult describe(IdentificationResult r);

 private:
  /// The row groups of one pass: MIM fills its rotation and position halves in
  /// one split pass, each over its own columns.
  struct Pass {
    std::vector<Accumulator> acc;
    ErrorSums errors;
    detail::PerBlock squares;  // robust: each block's |y|^2
  };

  Rows rows_of(Method method) const;
  Rows pass_rows() const;
  Pass make_pass() const;
  void run_pass(const Eigen::VectorXd& eta, Pass& pass);
  void check_equation_count() const;
  void iterate(Method method, IdentificationResult& result);
  bool step(Method method);
  bool robust_step();
  void reweight(bool rescale);
  RobustWeights robust_weights() const;
  bool descend_in(const std::vector<std::size_t>& groups, const std::vector<double>& sigma, const GroupSolve& gn);
  IterationRecord record(const Pass& pass, int index) const;
  void check_finite(const IterationRecord& r) const;
  Identifiability identifiability(std::vector<Accumulator>* at_solution);
  void add_observability(Identifiability& id, const Eigen::MatrixXd& R, const std::vector<int>& columns) const;

  const MinimalModel& model_;
  const MeasurementSet& data_;
  const IdentificationOptions& options_;
  Eigen::VectorXd eta_;
  detail::RowPass rows_;
  const std::vector<int>& active_;
  std::vector<double> sigma_{1.0, 1.0};  // position, rotation: an unweighted first pass
  Pass current_, trial_;
  double last_step_ = 0;  // |delta eta|_inf of the last accepted update
  std::array<double, 3> last_damping_{};  // of groups {0}, {1} and {0, 1}
  detail::PerBlock weights_;     // robust: Huber's weight of each block; empty: all 1
  std::vector<double> scratch_;  // robust: for the medians
  int robust_steps_ = 0;
};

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

/// The cost of some groups of a pass: their weighted sum of squared residuals.
double group_cost(const std::vector<Accumulator>& acc, const std::vector<std::size_t>& groups,
                  const std::vector<double>& sigma) {
  double cost = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) cost += acc[groups[g]].qr().sum_of_squares() / (sigma[g] * sigma[g]);
  return cost;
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
  if (method == Method::robust) return robust_step();
  if (rows == Rows::split) {
    std::vector<double> sigma = sigma_;
    const std::vector<const StackedQr*> qr{&current_.acc[0].qr(), &current_.acc[1].qr()};
    const GroupSolve s = options_.sigma ? solve_groups(qr, sigma, tol, false) : solve_variance_components(qr, sigma, tol);
    sigma_ = sigma;
    return descend_in({0, 1}, sigma, s);
  }
  if (rows == Rows::rotation) {  // MIM: orientation first, then position at the updated eta
    if (!descend_in({1}, {1.0}, solve_groups({&current_.acc[1].qr()}, {1.0}, tol, false))) return false;
    return descend_in({0}, {1.0}, solve_groups({&current_.acc[0].qr()}, {1.0}, tol, false));
  }
  return descend_in({0}, {1.0}, solve_groups({&current_.acc[0].qr()}, {1.0}, tol, false));
}

/// Robust: Huber's weights from the current pass's residual blocks, and with
/// `rescale` the scale of each unit group: robust (MAD of the blocks) unless given.
void Identifier::reweight(bool rescale) {
  const std::array<int, 2> d = detail::block_rows(rows_of(Method::robust));
  const auto equations = static_cast<double>((d[0] + d[1]) * static_cast<int>(data_.size()));
  const double redundancy = std::sqrt(equations / std::max(1.0, equations - static_cast<double>(active_.size())));
  std::array<double, 2> scale{sigma_[0], sigma_[1]};
  for (int g = 0; g < 2 && rescale; ++g) {
    if (d[static_cast<std::size_t>(g)] == 0) continue;
    scale[static_cast<std::size_t>(g)] =
        options_.sigma ? (g == 0 ? options_.sigma->position : options_.sigma->orientation)
                       : detail::robust_scale(current_.squares, g, d[static_cast<std::size_t>(g)], redundancy,
                                              kSigmaFloor, scratch_);
  }
  detail::huber_weights(current_.squares, d, scale, weights_);
  sigma_ = {scale[0], scale[1]};
}

/// One IRLS update: the weights at eta, then a damped Gauss-Newton step of the
/// cost they weight. The scale follows the residuals for the first steps only:
/// a median jumps between blocks, and with it frozen the IRLS converges.
bool Identifier::robust_step() {
  constexpr int kScaleSteps = 5;
  reweight(robust_steps_++ < kScaleSteps);
  run_pass(eta_, current_);
  std::vector<const StackedQr*> qr{&current_.acc[0].qr()};
  std::vector<std::size_t> groups{0};
  if (current_.acc.size() > 1) qr.push_back(&current_.acc[1].qr()), groups.push_back(1);
  const std::vector<double> sigma(sigma_.begin(), sigma_.begin() + static_cast<std::ptrdiff_t>(qr.size()));
  return descend_in(groups, sigma, solve_groups(qr, sigma, options_.rank_tolerance, false));
}

RobustWeights Identifier::robust_weights() const {
  RobustWeights r;
  r.threshold = detail::huber_threshold(detail::block_rows(rows_of(Method::robust))[0]);
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const double w = std::min(weights_[k][0], weights_[k][1]);
    if (w < 1) r.downweighted.push_back({k + 1, k < data_.lines.size() ? data_.lines[k] : 0, w});
  }
  std::stable_sort(r.downweighted.begin(), r.downweighted.end(), [](auto& a, auto& b) { return a.weight < b.weight; });
  return r;
}

/// The column-scaled indices and the covariance of the weighted factor R.
void Identifier::add_observability(Identifiability& id, const Eigen::MatrixXd& R, const std::vector<int>& columns) const {
  id.scaled = observability(R, static_cast<int>(data_.size()), options_.rank_tolerance);
  const ParameterCovariance covariance = parameter_covariance(R, options_.rank_tolerance);
  id.standard_deviations = covariance.standard_deviations;
  for (Correlation c : strong_correlations(covariance.correlation, kStrongCorrelation)) {
    c.i = columns[static_cast<std::size_t>(c.i)];
    c.j = columns[static_cast<std::size_t>(c.j)];
    id.correlations.push_back(c);
  }
}

/// `at_solution`: ML's rows at the final eta when the last pass made them, or null.
Identifiability Identifier::identifiability(std::vector<Accumulator>* at_solution) {
  // The ML rows of the data at the solution, weighted by their estimated sigmas.
  const Rows rows = rows_of(Method::ml);
  std::vector<Accumulator> own;
  if (!at_solution) {
    own.assign(rows == Rows::split ? 2 : 1, Accumulator(active_));
    rows_.run(eta_, rows, &own[0], rows == Rows::split ? &own[1] : nullptr);
  }
  std::vector<Accumulator>& acc = at_solution ? *at_solution : own;
  std::vector<const StackedQr*> groups{&acc[0].qr()};
  if (rows == Rows::split) groups.push_back(&acc[1].qr());
  std::vector<double> sigma(groups.size(), 1.0);
  if (options_.method == Method::robust)  // its scales, which the weights were made with
    sigma.assign(sigma_.begin(), sigma_.begin() + static_cast<std::ptrdiff_t>(groups.size()));
  else if (options_.sigma && rows == Rows::split) sigma = {options_.sigma->position, options_.sigma->orientation};
  else if (options_.sigma) sigma = {options_.sigma->position};
  else solve_variance_components(groups, sigma, options_.rank_tolerance);
  sigma_ = sigma;

  const int n = groups.front()->cols();
  Eigen::MatrixXd A(static_cast<Eigen::Index>(groups.size()) * n, n);
  for (std::size_t g = 0; g < groups.size(); ++g) A.middleRows(static_cast<Eigen::Index>(g) * n, n) = groups[g]->R() / sigma[g];
  // The same singular values and right vectors as A's, from its n x n factor.
  const Eigen::HouseholderQR<Eigen::MatrixXd> reduced(A);
  const Eigen::MatrixXd R = reduced.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullV);
  Identifiability id;
  id.singular_values = svd.singularValues();
  const double smax = id.singular_values.size() ? id.singular_values[0] : 0.0;
  const double smin = id.singular_values.size() ? id.singular_values[id.singular_values.size() - 1] : 0.0;
  id.rank = static_cast<int>((id.singular_values.array() > options_.rank_tolerance * smax).count());
  id.condition_number = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
  add_observability(id, R, acc[0].columns());
  // Parameters that carry at least this share of a null vector are named in it.
  constexpr double kNamedWeight = 0.1;
  for (int c = id.rank; c < n; ++c) {
    UnidentifiableCombination u;
    u.singular_value = id.singular_values[c];
    const Eigen::VectorXd v = svd.matrixV().col(c);
    for (int j = 0; j < n; ++j)
      if (std::abs(v[j]) >= kNamedWeight) u.terms.emplace_back(acc[0].columns()[static_cast<std::size_t>(j)], v[j]);
    std::sort(u.terms.begin(), u.terms.end(), [](auto& a, auto& b) { return std::abs(a.second) > std::abs(b.second); });
    u.hint = unidentifiable_hint(model_, u);
    id.unidentifiable.push_back(std::move(u));
  }
  return id;
}

IdentificationResult Identifier::describe(IdentificationResult r) {
  eta_ = r.eta;
  r.identifiability = identifiability(nullptr);
  r.identified = active_;
  r.sigma_position = sigma_[0];
  if (rows_of(Method::ml) == Rows::split) r.sigma_orientation = sigma_[1];
  r.sigma_estimated = !options_.sigma.has_value();
  return r;
}

/// Steps with `method` until the stopping rule holds or after
/// options.max_iterations steps, recording each iterate.
void Identifier::iterate(Method method, IdentificationResult& result) {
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

}  // namespace

IdentificationResult identify(const MinimalModel& model, const MeasurementSet& data,
                              const IdentificationOptions& options) {
  Identifier identifier(model, data, options);
  if (!is_baseline(options.method)) return identifier.run();
  identifier.check();
  return identifier.describe(detail::identify_baseline(model, data, options));
}

}  // namespace poecal
