#include "poecal/estimate/registration.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <fmt/format.h>

#include <cmath>

namespace poecal {

namespace {

constexpr int kMaxIterations = 50;
constexpr double kStepTolerance = 1e-12;
/// Below this ratio of the smallest to the largest eigenvalue of a normal
/// matrix the data do not determine the unknowns (poses too few or too alike).
constexpr double kRankRatio = 1e-12;

Mat3 nearest_rotation(const Mat3& M) {
  const Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

[[noreturn]] void not_determined(const MeasurementSet& data, std::string_view what) {
  throw NotIdentifiableError(fmt::format(
      "{}: registration: the {} poses do not determine {} (too few, or too alike); give poses that turn the tool "
      "about at least two axes",
      data.source, data.size(), what));
}

template <int N>
void check_rank(const Eigen::Matrix<double, N, N>& normal, int nullity, const MeasurementSet& data,
                std::string_view what) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(normal, Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues();  // ascending
  if (!(ev[nullity] > kRankRatio * ev[N - 1])) not_determined(data, what);
}

SE3 joint_pose(const Model& nominal, const MeasurementSet& data, std::size_t k) {
  return forward_kinematics(nominal, data.joints.col(static_cast<Eigen::Index>(k)));
}

/// (vec(B^T (x) I), -(I (x) A)) of R_X B - A R_Y^T = 0, column-major vec.
Eigen::Matrix<double, 9, 18> rotation_rows(const Mat3& B, const Mat3& A) {
  Eigen::Matrix<double, 9, 18> rows = Eigen::Matrix<double, 9, 18>::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      rows.block<3, 3>(3 * i, 3 * j).diagonal().setConstant(B(j, i));
      if (i == j) rows.block<3, 3>(3 * i, 9 + 3 * j) = -A;
    }
  return rows;
}

/// p_meas = R_X (R_B t + p_B) + p_X, linear in (p_X, t) once R_X is known.
std::pair<Vec3, Vec3> translations(const Model& nominal, const MeasurementSet& data, const Mat3& RX) {
  Mat6 normal = Mat6::Zero();
  Vec6 rhs = Vec6::Zero();
  for (std::size_t k = 0; k < data.size(); ++k) {
    const SE3 B = joint_pose(nominal, data, k);
    Eigen::Matrix<double, 3, 6> rows;
    rows << Mat3::Identity(), RX * B.R;
    normal += rows.transpose() * rows;
    rhs += rows.transpose() * (data.poses[k].p - RX * B.p);
  }
  check_rank(normal, 0, data, "the frame origins");
  const Vec6 x = normal.ldlt().solve(rhs);
  return {x.head<3>(), x.tail<3>()};
}

Registration frames_start(const Model& nominal, const MeasurementSet& data) {
  Eigen::Matrix<double, 18, 18> normal = Eigen::Matrix<double, 18, 18>::Zero();
  for (std::size_t k = 0; k < data.size(); ++k) {
    const auto rows = rotation_rows(joint_pose(nominal, data, k).R, data.poses[k].R);
    normal += rows.transpose() * rows;
  }
  check_rank(normal, 1, data, "the frame orientations");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 18, 18>> eig(normal);
  Eigen::Matrix<double, 18, 1> v = eig.eigenvectors().col(0);
  Mat3 M = Eigen::Map<const Mat3>(v.data()), Z = Eigen::Map<const Mat3>(v.data() + 9);
  if (M.determinant() < 0) M = -M, Z = -Z;
  Registration r;
  r.base.R = nearest_rotation(M);
  r.tool.R = nearest_rotation(Z).transpose();
  Vec3 tool_in_flange;
  std::tie(r.base.p, tool_in_flange) = translations(nominal, data, r.base.R);
  r.tool.p = tool_in_flange;
  return r;
}

Registration point_start(const Model& nominal, const MeasurementSet& data) {
  using Mat39 = Eigen::Matrix<double, 39, 39>;
  Mat39 normal = Mat39::Zero();
  for (std::size_t k = 0; k < data.size(); ++k) {
    const SE3 B = joint_pose(nominal, data, k);
    Eigen::Matrix<double, 3, 39> rows = Eigen::Matrix<double, 3, 39>::Zero();
    for (int a = 0; a < 3; ++a) {
      rows.block<1, 3>(a, 3 * a) = B.p.transpose();
      for (int b = 0; b < 3; ++b) rows.block<1, 3>(a, 9 + 9 * a + 3 * b) = B.R.row(b);
      rows(a, 36 + a) = 1;
    }
    normal += rows.transpose() * rows;
  }
  check_rank(normal, 0, data, "the measurement frame");
  Eigen::Matrix<double, 39, 1> rhs = Eigen::Matrix<double, 39, 1>::Zero();
  for (std::size_t k = 0; k < data.size(); ++k) {
    const SE3 B = joint_pose(nominal, data, k);
    for (int a = 0; a < 3; ++a) {
      const double y = data.poses[k].p[a];
      rhs.segment<3>(3 * a) += y * B.p;
      for (int b = 0; b < 3; ++b) rhs.segment<3>(9 + 9 * a + 3 * b) += y * B.R.row(b).transpose();
      rhs[36 + a] += y;
    }
  }
  const Eigen::Matrix<double, 39, 1> x = normal.ldlt().solve(rhs);
  const Mat3 M = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(x.data());
  Registration r;
  r.base.R = nearest_rotation(M);
  std::tie(r.base.p, r.tool.p) = translations(nominal, data, r.base.R);
  return r;
}

/// Residuals of one pose and their derivatives by the left perturbation
/// exp(dx) X of the base and the right perturbation Y exp(dy) of the tool
/// (point data: t + dt). Frames: 6 rows, parameters (dx, dy); points: 3 rows,
/// parameters (dx, dt).
struct PoseTerm {
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 6, 12> J;
  int rows = 6;
};

PoseTerm pose_term(const Registration& reg, const SE3& B, const SE3& measured, bool point) {
  PoseTerm t;
  if (point) {
    t.rows = 3;
    const Vec3 p = reg.base * (B * reg.tool.p);
    t.r.head<3>() = measured.p - p;
    t.J.setZero();
    t.J.block<3, 3>(0, 0) = hat(p);
    t.J.block<3, 3>(0, 3) = -Mat3::Identity();
    t.J.block<3, 3>(0, 6) = -reg.base.R * B.R;
    return t;
  }
  const SE3 P = reg.base * B * reg.tool;
  Mat3 Jr_inv;  // d e / d d at d = 0 for e = log(R_measured P.R^T exp(hat(d))): Jr(e)^-1
  const Vec3 e = log_so3(measured.R * P.R.transpose(), &Jr_inv);
  t.r << measured.p - P.p, kRegistrationLever * e;
  Mat6 D = Mat6::Zero();  // d r / d eps, eps the left perturbation of P
  D.block<3, 3>(0, 0) = hat(P.p);
  D.block<3, 3>(0, 3) = -Mat3::Identity();
  D.block<3, 3>(3, 0) = -kRegistrationLever * Jr_inv;  // P.R^T exp(-hat(eps)): d = -eps
  t.J.leftCols<6>() = D;
  t.J.rightCols<6>() = D * Ad(P);  // eps = dx + Ad(P) dy
  return t;
}

bool is_point(const MeasurementSet& data) { return data.kind == MeasurementKind::point; }

/// J^T J and J^T r over the set; `cost` the sum of squares.
struct Normal {
  Eigen::Matrix<double, 12, 12> JtJ = Eigen::Matrix<double, 12, 12>::Zero();
  Eigen::Matrix<double, 12, 1> Jtr = Eigen::Matrix<double, 12, 1>::Zero();
  double cost = 0;
};

Normal accumulate(const Model& nominal, const MeasurementSet& data, const Registration& reg) {
  Normal n;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const PoseTerm t = pose_term(reg, joint_pose(nominal, data, k), data.poses[k], is_point(data));
    const auto r = t.r.head(t.rows);
    const auto J = t.J.topRows(t.rows);
    n.JtJ.noalias() += J.transpose() * J;
    n.Jtr.noalias() += J.transpose() * r;
    n.cost += r.squaredNorm();
  }
  return n;
}

Registration updated(const Registration& reg, const Eigen::Matrix<double, 12, 1>& step, bool point) {
  Registration next = reg;
  next.base = exp_se3(Vec6(step.head<6>())) * reg.base;
  if (point) next.tool.p += step.segment<3>(6);
  else next.tool = reg.tool * exp_se3(Vec6(step.tail<6>()));
  return next;
}

}  // namespace

bool needs_registration(const SetStatistics& e) {
  return e.position.rms > kRegistrationPositionRms ||
         (e.orientation && e.orientation->rms > kRegistrationOrientationRms);
}

double registration_cost(const Model& nominal, const MeasurementSet& data, const Registration& r) {
  double cost = 0;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const PoseTerm t = pose_term(r, joint_pose(nominal, data, k), data.poses[k], is_point(data));
    cost += t.r.head(t.rows).squaredNorm();
  }
  return cost;
}

Registration registration_start(const Model& nominal, const MeasurementSet& data) {
  check_joint_count(data, nominal);
  return is_point(data) ? point_start(nominal, data) : frames_start(nominal, data);
}

Registration register_frames(const Model& nominal, const MeasurementSet& data) {
  const bool point = is_point(data);
  const int n = point ? 9 : 12;
  Registration reg = registration_start(nominal, data);
  for (reg.iterations = 1; reg.iterations <= kMaxIterations; ++reg.iterations) {
    const Normal normal = accumulate(nominal, data, reg);
    const auto JtJ = normal.JtJ.topLeftCorner(n, n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(JtJ, Eigen::EigenvaluesOnly);
    if (!(eig.eigenvalues()[0] > kRankRatio * eig.eigenvalues()[n - 1])) not_determined(data, "both transforms");
    Eigen::Matrix<double, 12, 1> step = Eigen::Matrix<double, 12, 1>::Zero();
    step.head(n) = -JtJ.ldlt().solve(normal.Jtr.head(n));
    // Gauss-Newton from a closed-form start rarely overshoots; halve when it does.
    Registration next = updated(reg, step, point);
    for (int halving = 0; halving < 30 && registration_cost(nominal, data, next) > normal.cost; ++halving)
      next = updated(reg, step *= 0.5, point);
    reg = next;
    if (step.lpNorm<Eigen::Infinity>() < kStepTolerance ||
        registration_cost(nominal, data, reg) >= normal.cost * (1 - 1e-14)) {
      reg.converged = true;
      return reg;
    }
  }
  throw NotIdentifiableError(fmt::format("{}: registration did not converge in {} Gauss-Newton iterations", data.source,
                                         kMaxIterations));
}

Loading registered_loading(Loading loading, const Registration& r) {
  loading.gravity = r.base.R * loading.gravity;
  if (loading.payload) loading.payload->centre = r.tool.inverse() * loading.payload->centre;
  return loading;
}

Model registered_model(const Model& nominal, const Registration& r) {
  Model m = nominal;
  for (Joint& j : m.joints) j.twist = Ad_apply(r.base, j.twist);
  m.home = r.base * nominal.home * r.tool;
  for (LinkVisual& v : m.visuals) v.origin = r.base * v.origin;
  for (PointMass& b : m.masses) b.centre = r.base * b.centre;
  if (m.compliance) m.compliance->loading = registered_loading(m.compliance->loading, r);
  if (m.urdf)
    for (UrdfJointName& j : m.urdf->joints) j.frame = r.base * j.frame;
  if (m.dh) {
    m.dh->base = r.base * m.dh->base;
    m.dh->tool = m.dh->tool * r.tool;
  }
  return m;
}

}  // namespace poecal
