#include "poecal/estimate/pose_plan.hpp"

#include "poecal/estimate/simulation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace poecal {

namespace {

/// Added to the information matrix while it is still singular (fewer than
/// n / r poses chosen), so its log determinant is finite; the column scaling
/// makes every parameter's information about 1 per pose.
constexpr double kRegularisation = 1e-6;
/// An exchange must raise the criterion by this much, so rounding cannot make
/// the refinement cycle.
constexpr double kExchangeGain = 1e-9;
constexpr double kRankTolerance = 1e-10;

/// The points in {T} whose rows a pose adds: the SMR layout (smr3), the
/// body's markers (points), the tool origin (point); none for pose data.
std::vector<Vec3> measured_points(const PlanOptions& options) {
  switch (options.kind) {
    case MeasurementKind::pose: return {};
    case MeasurementKind::smr3: {
      const auto& smr = simulated_smr_layout();
      return {smr.begin(), smr.end()};
    }
    case MeasurementKind::point: return {Vec3::Zero()};
    case MeasurementKind::points: return simulated_body_layout(options.points);
  }
  return {};
}

/// The columns identify() uses: all of eta but phi for point data.
std::vector<int> active_columns(const MinimalModel& model, MeasurementKind kind) {
  std::vector<int> active;
  for (int k = 0; k < model.parameter_count(); ++k) {
    const Parameter& p = model.parameters()[static_cast<std::size_t>(k)];
    if (kind == MeasurementKind::point && p.joint == model.dof() && p.orientation) continue;
    active.push_back(k);
  }
  return active;
}

/// The information matrix of the chosen candidates and d's gain of adding each other one.
class Information {
 public:
  Information(const CandidateSet& c) : c_(c), n_(c.parameters()), r_(c.rows_per_pose()) {
    M_ = kRegularisation * Eigen::MatrixXd::Identity(n_, n_);
  }

  void add(int k, double sign) {
    const auto B = c_.transposed_rows().middleCols(static_cast<Eigen::Index>(k) * r_, r_);
    M_.noalias() += sign * (B * B.transpose());
  }

  /// log det(I + B_k M^-1 B_k^T) = log det(M + B_k^T B_k) - log det(M), for every candidate.
  const Eigen::VectorXd& d_gains() {
    llt_.compute(M_);
    W_ = c_.transposed_rows();
    llt_.matrixL().solveInPlace(W_);
    gains_.resize(c_.size());
    G_.resize(r_, r_);  // up to 3 x 80 rows of points data: the buffers are reused
    for (int k = 0; k < c_.size(); ++k) {
      const auto Wk = W_.middleCols(static_cast<Eigen::Index>(k) * r_, r_);
      G_.noalias() = Wk.transpose() * Wk;
      G_.diagonal().array() += 1;
      small_llt_.compute(G_);
      gains_[k] = 2 * small_llt_.matrixLLT().diagonal().array().log().sum();
    }
    return gains_;
  }

  /// O5 = lambda_min / sqrt(lambda_max) of M + B_k^T B_k.
  double o5_with(int k) {
    add(k, 1);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M_, Eigen::EigenvaluesOnly);
    add(k, -1);
    const auto& l = eig.eigenvalues();
    return l[0] / std::sqrt(l[l.size() - 1]);
  }

 private:
  const CandidateSet& c_;
  int n_, r_;
  Eigen::MatrixXd M_, W_, G_;
  Eigen::LLT<Eigen::MatrixXd> llt_, small_llt_;
  Eigen::VectorXd gains_;
};

/// The score of adding candidate k under the criterion: d's gain (o1 ranks
/// alike), or O5 computed exactly.
double score(Information& info, const Eigen::VectorXd& gains, int k, const PlanOptions& options) {
  return options.criterion == PlanCriterion::o5 ? info.o5_with(k) : gains[k];
}

/// The candidate to add among those `allowed`, and its score.
std::pair<int, double> best_candidate(Information& info, const Eigen::VectorXd& gains, const std::vector<char>& allowed,
                                      const PlanOptions& options) {
  std::vector<int> order;
  for (int k = 0; k < static_cast<int>(allowed.size()); ++k)
    if (allowed[static_cast<std::size_t>(k)]) order.push_back(k);
  const auto by_gain = [&](int a, int b) { return gains[a] > gains[b]; };
  if (options.criterion != PlanCriterion::o5) {
    const int best = *std::min_element(order.begin(), order.end(), by_gain);
    return {best, gains[best]};
  }
  const auto shortlist =
      std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(options.o5_shortlist, 1)));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shortlist), order.end(), by_gain);
  std::pair<int, double> best{order[0], -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < shortlist; ++i) {
    const double o5 = score(info, gains, order[i], options);
    if (o5 > best.second) best = {order[i], o5};
  }
  return best;
}

/// One pass of exchanges; returns the swaps made.
int exchange_pass(Information& info, std::vector<int>& selected, std::vector<char>& free, const PlanOptions& options) {
  int swaps = 0;
  for (int& s : selected) {
    info.add(s, -1);
    free[static_cast<std::size_t>(s)] = 1;
    const Eigen::VectorXd& gains = info.d_gains();
    const double current = score(info, gains, s, options);
    const auto [best, best_score] = best_candidate(info, gains, free, options);
    if (best != s && best_score > current + kExchangeGain * std::max(1.0, std::abs(current))) {
      s = best;
      ++swaps;
    }
    free[static_cast<std::size_t>(s)] = 0;
    info.add(s, 1);
  }
  return swaps;
}

}  // namespace

std::optional<PlanCriterion> parse_plan_criterion(std::string_view name) {
  for (PlanCriterion c : {PlanCriterion::d, PlanCriterion::o1, PlanCriterion::o5})
    if (plan_criterion_name(c) == name) return c;
  return std::nullopt;
}

std::string_view plan_criterion_name(PlanCriterion criterion) {
  switch (criterion) {
    case PlanCriterion::d: return "d";
    case PlanCriterion::o1: return "o1";
    case PlanCriterion::o5: return "o5";
  }
  return "?";
}

double criterion_value(const Observability& o, PlanCriterion criterion) {
  switch (criterion) {
    case PlanCriterion::d: return o.log_det;
    case PlanCriterion::o1: return o.o1;
    case PlanCriterion::o5: return o.o5;
  }
  return 0;
}

CandidateSet::CandidateSet(const MinimalModel& model, const Eigen::MatrixXd& candidates, const PlanOptions& options)
    : joints_(candidates) {
  const std::vector<Vec3> points = measured_points(options);
  rows_per_pose_ = points.empty() ? 6 : 3 * static_cast<int>(points.size());
  const std::vector<int> active = active_columns(model, options.kind);
  const auto n = static_cast<Eigen::Index>(active.size());
  const int r = rows_per_pose_;
  rows_.resize(n, candidates.cols() * r);
  const Eigen::VectorXd eta = Eigen::VectorXd::Zero(model.parameter_count());
  PoseJacobian J(6, model.parameter_count()), Ja(6, n);
  for (Eigen::Index k = 0; k < candidates.cols(); ++k) {
    const SE3 f = model.identification_jacobian(candidates.col(k), eta, J);
    for (Eigen::Index j = 0; j < n; ++j) Ja.col(j) = J.col(active[static_cast<std::size_t>(j)]);
    auto block = rows_.middleCols(k * r, r);
    // Point rows J_v - hat(x) J_w (d(f c) = dv + dw x f c), as identify() weights them.
    const auto point_rows = [&](int first, const Vec3& x) {
      block.middleCols(first, 3) = (Ja.bottomRows(3) - hat(x) * Ja.topRows(3)).transpose() / options.sigma.position;
    };
    if (points.empty()) {
      point_rows(0, f.p);
      block.middleCols(3, 3) = Ja.topRows(3).transpose() / options.sigma.orientation;
    }
    for (std::size_t i = 0; i < points.size(); ++i) point_rows(3 * static_cast<int>(i), f * points[i]);
  }
  const double poses = static_cast<double>(std::max<Eigen::Index>(candidates.cols(), 1));
  for (Eigen::Index j = 0; j < n; ++j) {
    const double rms = std::sqrt(rows_.row(j).squaredNorm() / poses);
    if (rms > 0) rows_.row(j) /= rms;
  }
}

Observability CandidateSet::observability(const std::vector<int>& selection) const {
  const int r = rows_per_pose_;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(selection.size()) * r, rows_.rows());
  for (std::size_t i = 0; i < selection.size(); ++i)
    A.middleRows(static_cast<Eigen::Index>(i) * r, r) =
        rows_.middleCols(static_cast<Eigen::Index>(selection[i]) * r, r).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  return observability_from_singular_values(svd.singularValues(), static_cast<int>(selection.size()), kRankTolerance);
}

PoseSelection select_poses(const CandidateSet& candidates, int count, const PlanOptions& options) {
  PoseSelection s;
  Information info(candidates);
  std::vector<char> free(static_cast<std::size_t>(candidates.size()), 1);
  count = std::min(count, candidates.size());
  for (int i = 0; i < count; ++i) {
    const int k = best_candidate(info, info.d_gains(), free, options).first;
    s.selected.push_back(k);
    free[static_cast<std::size_t>(k)] = 0;
    info.add(k, 1);
  }
  for (int pass = 0; pass < options.exchange_passes; ++pass) {
    const int swaps = exchange_pass(info, s.selected, free, options);
    s.exchanges += swaps;
    if (swaps == 0) break;
  }
  s.observability = candidates.observability(s.selected);
  return s;
}

std::vector<int> random_selection(int size, int count, Random& rng) {
  std::vector<int> all(static_cast<std::size_t>(size));
  std::iota(all.begin(), all.end(), 0);
  count = std::min(count, size);
  for (int i = 0; i < count; ++i) {  // partial Fisher-Yates
    const auto j = i + std::min(size - i - 1, static_cast<int>(rng.uniform() * (size - i)));
    std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(j)]);
  }
  all.resize(static_cast<std::size_t>(count));
  return all;
}

}  // namespace poecal
