// What a result reports of the solution: the identifiability of ML's
// weighted rows there, and the sigmas they were weighted with.
#include "identifier.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poecal::detail {

/// The column-scaled indices and the covariance of the weighted factor R.
void Identifier::add_observability(Identifiability& id, const Eigen::MatrixXd& R,
                                   const std::vector<int>& columns) const {
  id.scaled = observability(R, static_cast<int>(data_.size()), options_.rank_tolerance);
  const ParameterCovariance covariance = parameter_covariance(R, options_.rank_tolerance);
  id.standard_deviations = covariance.standard_deviations;
  for (Correlation c : strong_correlations(covariance.correlation, kStrongCorrelation)) {
    c.i = columns[static_cast<std::size_t>(c.i)];
    c.j = columns[static_cast<std::size_t>(c.j)];
    id.correlations.push_back(c);
  }
}

/// What the hints check: the joints' spans in the data, and for point data
/// how far the measured point is from the last axis at the solution.
HintGeometry Identifier::hint_geometry() const {
  HintGeometry g;
  for (Eigen::Index i = 0; i < data_.joints.rows(); ++i)
    g.joint_span.emplace_back(data_.joints.row(i).minCoeff(), data_.joints.row(i).maxCoeff());
  if (data_.kind == MeasurementKind::point) {
    const Model actual = model_.actual_model(eta_, "solution");
    const Joint& last = actual.joints.back();
    if (last.type == JointType::revolute) {
      const Vec3 w = last.twist.head<3>();
      g.point_axis_distance = (actual.home.p - joint_axis_point(last)).cross(w).norm();
    }
  }
  return g;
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
  for (std::size_t g = 0; g < groups.size(); ++g)
    A.middleRows(static_cast<Eigen::Index>(g) * n, n) = groups[g]->R() / sigma[g];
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
  const HintGeometry geometry = id.rank < n ? hint_geometry() : HintGeometry{};
  for (int c = id.rank; c < n; ++c) {
    UnidentifiableCombination u;
    u.singular_value = id.singular_values[c];
    const Eigen::VectorXd v = svd.matrixV().col(c);
    for (int j = 0; j < n; ++j)
      if (std::abs(v[j]) >= kNamedWeight) u.terms.emplace_back(acc[0].columns()[static_cast<std::size_t>(j)], v[j]);
    std::sort(u.terms.begin(), u.terms.end(), [](auto& a, auto& b) { return std::abs(a.second) > std::abs(b.second); });
    u.hint = unidentifiable_hint(model_, u, geometry);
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

}  // namespace poecal::detail
