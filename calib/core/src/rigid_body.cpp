#include "poecal/core/rigid_body.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace poecal {

namespace {

double median(std::vector<double> x) {
  if (x.empty()) return 0;
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  if (x.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(x.begin(), mid));
}

}  // namespace

std::vector<Vec3> body_layout(const MeasurementSet& data) {
  const std::size_t k = data.body_point_count();
  if (k == 0) return {};
  double d12 = 0, d13 = 0, d23 = 0;
  for (std::size_t pose = 0; pose < data.size(); ++pose) {
    const auto t = data.body_points(pose);
    d12 += (t[1] - t[0]).norm();
    d13 += (t[2] - t[0]).norm();
    d23 += (t[2] - t[1]).norm();
  }
  const auto n = static_cast<double>(std::max<std::size_t>(data.size(), 1));
  d12 /= n, d13 /= n, d23 /= n;
  const double x = (d12 * d12 + d13 * d13 - d23 * d23) / (2 * d13);
  std::vector<Vec3> layout{Vec3::Zero(), Vec3(x, std::sqrt(std::max(0.0, d12 * d12 - x * x)), 0), Vec3(d13, 0, 0)};
  for (std::size_t j = 3; j < k; ++j) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t pose = 0; pose < data.size(); ++pose)
      sum += data.poses[pose].inverse() * data.body_points(pose)[j];
    layout.push_back(sum / n);
  }
  return layout;
}

SE3 fit_rigid(std::span<const Vec3> body, std::span<const Vec3> measured) {
  Vec3 cb = Vec3::Zero(), cm = Vec3::Zero();
  for (std::size_t i = 0; i < body.size(); ++i) cb += body[i], cm += measured[i];
  const auto n = static_cast<double>(body.size());
  cb /= n, cm /= n;
  Mat3 H = Mat3::Zero();
  for (std::size_t i = 0; i < body.size(); ++i) H += (body[i] - cb) * (measured[i] - cm).transpose();
  const Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;  // a rotation, not a mirror
  SE3 g;
  g.R = svd.matrixV() * D * svd.matrixU().transpose();
  g.p = cm - g.R * cb;
  return g;
}

std::vector<double> rigidity_residuals(const MeasurementSet& data, const std::vector<Vec3>& layout) {
  std::vector<double> r;
  if (layout.empty()) return r;
  r.reserve(data.size());
  for (std::size_t pose = 0; pose < data.size(); ++pose) {
    const auto measured = data.body_points(pose);
    const SE3 g = fit_rigid(layout, measured);
    double sum = 0;
    for (std::size_t i = 0; i < layout.size(); ++i) sum += (measured[i] - g * layout[i]).squaredNorm();
    r.push_back(std::sqrt(sum / static_cast<double>(layout.size())));
  }
  return r;
}

double bad_pose_threshold(const std::vector<double>& residuals) {
  const double m = median(residuals);
  std::vector<double> deviation;
  deviation.reserve(residuals.size());
  for (double r : residuals) deviation.push_back(std::abs(r - m));
  const double sigma = 1.4826 * median(deviation);  // the MAD as a Gaussian's sigma
  return std::max({kBadPoseMedianFactor * m, m + kBadPoseSigmas * sigma, kBadPoseFloor});
}

std::vector<std::size_t> bad_rigidity_poses(const std::vector<double>& residuals) {
  const double threshold = bad_pose_threshold(residuals);
  std::vector<std::size_t> bad;
  for (std::size_t k = 0; k < residuals.size(); ++k)
    if (residuals[k] > threshold) bad.push_back(k);
  return bad;
}

}  // namespace poecal
