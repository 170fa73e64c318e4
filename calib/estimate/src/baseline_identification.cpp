#include "baseline_identification.hpp"

#include "baseline_models.hpp"
#include "iteration_control.hpp"
#include "residual_rows.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/least_squares.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace poecal::detail {

namespace {

/// The stacked rows of one baseline at its current geometry: the twist
/// residual of docs/method.md for pose and smr3 data (their frames), the position
/// residual for point data. Holds its buffers, so a pass does not allocate.
class BaselinePass {
 public:
  BaselinePass(const MeasurementSet& data, int parameters)
      : data_(data), J_(6, parameters), Jp_(3, parameters), qr_(parameters) {}

  void run(const BaselineModel& m) {
    qr_.reset();
    errors_ = {};
    for (std::size_t k = 0; k < data_.size(); ++k) {
      const SE3 f = m.jacobian(data_.joints.col(static_cast<Eigen::Index>(k)), J_);
      const SE3& meas = data_.poses[k];
      errors_.position += (meas.p - f.p).squaredNorm();
      ++errors_.poses;
      if (!data_.has_orientation()) {
        Jp_ = J_.bottomRows<3>();
        Jp_.noalias() -= hat(f.p) * J_.topRows<3>();
        const Vec3 y = meas.p - f.p;
        for (int r = 0; r < 3; ++r) qr_.add_row(Jp_.row(r), y[r]);
        continue;
      }
      errors_.orientation += std::pow(rotation_angle_between(f.R, meas.R), 2);
      const Vec6 y = log_se3(meas * f.inverse());
      for (int r = 0; r < 6; ++r) qr_.add_row(J_.row(r), y[r]);
    }
    qr_.finish();
  }

  const StackedQr& qr() const { return qr_; }
  double cost() const { return qr_.sum_of_squares(); }

  IterationRecord record(int index) const {
    IterationRecord r;
    r.index = index;
    const auto n = static_cast<double>(std::max<std::size_t>(errors_.poses, 1));
    r.position_rms = std::sqrt(errors_.position / n);
    if (data_.has_orientation()) r.orientation_rms = std::sqrt(errors_.orientation / n);
    r.cost = cost();
    return r;
  }

 private:
  const MeasurementSet& data_;
  PoseJacobian J_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp_;
  StackedQr qr_;
  ErrorSums errors_;
};

/// The Gauss-Newton step of R x = z: minimum norm, or a basic solution that
/// leaves the redundant columns of a column-pivoted QR at zero.
Eigen::VectorXd gauss_newton(const Eigen::MatrixXd& R, const Eigen::VectorXd& z, bool minimum_norm,
                             double rank_tolerance) {
  if (minimum_norm) return damped_solution(R, z, 0, rank_tolerance);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(R.rows(), R.cols());
  qr.setThreshold(rank_tolerance);
  qr.compute(R);
  return qr.solve(z);
}

ModelJacobian own_jacobian(const StackedQr& qr, double rank_tolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(qr.R()));
  const Eigen::VectorXd s = svd.singularValues();
  ModelJacobian j;
  j.parameters = qr.cols();
  j.rank = static_cast<int>((s.array() > rank_tolerance * s[0]).count());
  j.condition_number = s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
  return j;
}

}  // namespace

IdentificationResult identify_baseline(const MinimalModel& model, const MeasurementSet& data,
                                       const IdentificationOptions& options) {
  std::unique_ptr<BaselineModel> current = make_baseline(options.method, model);
  std::unique_ptr<BaselineModel> trial;
  const int n = current->parameter_count();
  BaselinePass first(data, n), second(data, n);
  BaselinePass* now = &first;
  BaselinePass* next = &second;
  IdentificationResult result;
  result.method = options.method;
  now->run(*current);
  result.iterations.push_back(now->record(0));
  double last_damping = 0;
  for (int it = 1;; ++it) {
    if (it > options.max_iterations) {
      result.stop_reason = StopReason::max_iterations;
      break;
    }
    const Eigen::MatrixXd R = now->qr().R();
    const Eigen::VectorXd z = now->qr().z();
    double step = 0;
    const auto solve = [&](double lambda) {
      return lambda == 0 ? gauss_newton(R, z, current->minimum_norm(), options.rank_tolerance)
                         : damped_solution(R, z, lambda, options.rank_tolerance);
    };
    const auto try_step = [&](const Eigen::VectorXd& x) {
      trial = current->clone();
      trial->update(x);
      step = x.lpNorm<Eigen::Infinity>();
      next->run(*trial);
      return std::isfinite(next->cost()) ? next->cost() : std::numeric_limits<double>::infinity();
    };
    if (!descend(now->cost(), options.damping, solve, try_step, last_damping)) {
      result.converged = true;
      result.stop_reason = StopReason::no_descent;
      break;
    }
    std::swap(current, trial);
    std::swap(now, next);
    result.iterations.push_back(now->record(it));
    if (step < options.step_tolerance) {
      result.converged = true;
      result.stop_reason = StopReason::step_below_tolerance;
      break;
    }
    if (rms_settled(result.iterations[result.iterations.size() - 2], result.iterations.back(), options.rms_tolerance)) {
      result.converged = true;
      result.stop_reason = StopReason::rms_settled;
      break;
    }
  }
  result.own_jacobian = own_jacobian(now->qr(), options.rank_tolerance);
  const std::optional<Eigen::VectorXd> eta = model.eta_of(current->poe_model());
  if (!eta)
    throw NotIdentifiableError(fmt::format("{}: the {} identification turned a joint axis by more than 90 degrees",
                                           data.source, method_name(options.method)));
  result.eta = *eta;
  return result;
}

}  // namespace poecal::detail
