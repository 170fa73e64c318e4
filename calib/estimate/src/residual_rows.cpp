#include "residual_rows.hpp"

#include "poecal/core/rigid_body.hpp"
#include "poecal/estimate/identification.hpp"

#include <cmath>

namespace poecal::detail {

Rows ml_rows(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::pose: return Rows::split;
    case MeasurementKind::smr3: return Rows::smr_points;
    case MeasurementKind::point: return Rows::position;
    case MeasurementKind::points: return Rows::smr_points;
  }
  return Rows::none;
}

int rows_per_pose(Rows rows) {
  switch (rows) {
    case Rows::none: return 0;
    case Rows::rotation:
    case Rows::position: return 3;
    case Rows::twist:
    case Rows::split: return 6;
    case Rows::smr_points: return 9;
  }
  return 0;
}

Accumulator::Accumulator(std::vector<int> columns)
    : columns_(std::move(columns)), qr_(static_cast<int>(columns_.size())), row_(columns_.size()) {}

RowPass::RowPass(const MinimalModel& model, const MeasurementSet& data)
    : model_(model), data_(data), J_(6, model.parameter_count()), Jp_(3, model.parameter_count()) {
  layout_ = body_layout(data);
  for (int k = 0; k < model.parameter_count(); ++k) {
    const Parameter& p = model.parameters()[static_cast<std::size_t>(k)];
    const bool is_phi = p.joint == model.dof() && p.orientation;
    if (data.kind == MeasurementKind::point && is_phi) continue;  // unobservable from points
    active_.push_back(k);
    (p.orientation ? orientation_ : position_).push_back(k);
  }
}

double RowPass::add_point_rows(Accumulator& acc, const Vec3& model_point, const Vec3& measured, double scale) {
  // d(f c) = dv + dw x (f c): rows J_v - hat(x) J_w.
  Jp_ = J_.bottomRows<3>();
  Jp_.noalias() -= hat(model_point) * J_.topRows<3>();  // in place: no temporary per pose
  const Vec3 y = measured - model_point;
  for (int r = 0; r < 3; ++r) acc.add(Jp_.row(r), y[r], scale);
  return y.squaredNorm();
}

ErrorSums RowPass::run(const Eigen::VectorXd& eta, Rows rows, Accumulator* first, Accumulator* second,
                       const PerBlock* weights, PerBlock* squares) {
  if (first) first->reset();
  if (second) second->reset();
  ErrorSums e;
  for (std::size_t k = 0; k < data_.size(); ++k) {
    const auto q = data_.joints.col(static_cast<Eigen::Index>(k));
    const SE3 f = rows == Rows::none ? model_.forward_kinematics(q, eta) : model_.identification_jacobian(q, eta, J_);
    const SE3& meas = data_.poses[k];
    e.position += (meas.p - f.p).squaredNorm();
    if (data_.has_orientation()) e.orientation += std::pow(rotation_angle_between(f.R, meas.R), 2);
    ++e.poses;
    const double sp = weights ? std::sqrt((*weights)[k][0]) : 1.0;
    const double sr = weights ? std::sqrt((*weights)[k][1]) : 1.0;
    std::array<double, 2> y2{0, 0};
    switch (rows) {
      case Rows::none: break;
      case Rows::twist: {
        const Vec6 y = log_se3(meas * f.inverse());
        for (int r = 0; r < 6; ++r) first->add(J_.row(r), y[r], sp);
        y2[0] = y.squaredNorm();
        break;
      }
      case Rows::split: y2[0] = add_point_rows(*first, f.p, meas.p, sp); [[fallthrough]];
      case Rows::rotation: {
        Accumulator& rot = rows == Rows::split ? *second : *first;
        const Vec3 y = log_so3(meas.R * f.R.transpose());
        for (int r = 0; r < 3; ++r) rot.add(J_.row(r), y[r], sr);
        y2[1] = y.squaredNorm();
        break;
      }
      case Rows::position: y2[0] = add_point_rows(*first, f.p, meas.p, sp); break;
      case Rows::smr_points: {
        const auto measured = data_.body_points(k);
        for (std::size_t i = 0; i < layout_.size(); ++i)
          y2[0] += add_point_rows(*first, f * layout_[i], measured[i], sp);
        break;
      }
    }
    if (squares) (*squares)[k] = y2;
  }
  if (first) first->finish();
  if (second) second->finish();
  return e;
}

}  // namespace poecal::detail
