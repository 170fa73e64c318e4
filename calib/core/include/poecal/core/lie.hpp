// SO(3) and SE(3), the geometry of the kinematics: hat, vee, exp and log (exp
// gives its left Jacobian, log_so3 its right-perturbation Jacobian, as optional
// outputs), adjoints. Twist coordinates put rotation first, xi = [w; v]
// (docs/method.md, Notation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>

namespace poecal {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Below this rotation angle every coefficient is taken from its Taylor series,
/// so that log and the Jacobians stay accurate to machine precision near the
/// identity (docs/method.md, Notation: `acos` loses half the digits there).
inline constexpr double kSmallAngle = 1e-3;

/// A rigid transform g = (R, p). `X_AB` is the pose of frame B in frame A.
struct SE3 {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static SE3 identity() { return {}; }
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.p + p}; }
  Vec3 operator*(const Vec3& x) const { return R * x + p; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Mat4 matrix() const {
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() = R;
    m.topRightCorner<3, 1>() = p;
    return m;
  }
};

/// hat(w) w' = w x w'.
inline Mat3 hat(const Vec3& w) {
  Mat3 m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

/// vee of the skew part: vee(hat(w)) = w; for a general matrix, vee((M - M^T)/2).
inline Vec3 vee(const Mat3& m) { return 0.5 * Vec3(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)); }

/// hat(xi) = [[hat(w), v], [0, 0]].
inline Mat4 hat(const Vec6& xi) {
  Mat4 m = Mat4::Zero();
  m.topLeftCorner<3, 3>() = hat(Vec3(xi.head<3>()));
  m.topRightCorner<3, 1>() = xi.tail<3>();
  return m;
}

/// Below this angle the coefficients that are differences of nearly equal
/// terms (t - sin t, t^2/2 + cos t - 1, ...) come from their series: directly
/// they would lose up to 1e-4 of their digits at t = 0.5.
inline constexpr double kSeriesAngle = 0.5;

namespace detail {
/// sum_k c_k x^k by Horner's rule.
template <std::size_t N>
constexpr double horner(const double (&c)[N], double x) {
  double r = 0;
  for (std::size_t k = N; k-- > 0;) r = r * x + c[k];
  return r;
}
}  // namespace detail

/// Coefficients A = sin(t)/t, B = (1 - cos t)/t^2, C = (t - sin t)/t^3 of
/// Rodrigues' formula and of the SO(3) left Jacobian.
struct RotationCoefficients {
  double A, B, C;
  explicit RotationCoefficients(double t) {
    const double t2 = t * t;
    if (t < kSmallAngle) {
      A = 1 - t2 / 6 * (1 - t2 / 20);
      B = 0.5 * (1 - t2 / 12 * (1 - t2 / 30));
    } else {
      const double h = std::sin(0.5 * t);
      A = std::sin(t) / t;
      B = 2 * h * h / t2;  // 1 - cos t = 2 sin^2(t/2), without cancellation
    }
    if (t < kSeriesAngle) {
      constexpr double c[] = {1.0 / 6, -1.0 / 120, 1.0 / 5040, -1.0 / 362880, 1.0 / 39916800, -1.0 / 6227020800};
      C = detail::horner(c, t2);
    } else {
      C = (t - std::sin(t)) / (t2 * t);
    }
  }
};

namespace detail {
/// Jl(phi) = I + B W + C W^2, W = hat(phi), from the coefficients of t = |phi|.
inline Mat3 so3_left_jacobian(const RotationCoefficients& c, const Mat3& W) {
  return Mat3::Identity() + c.B * W + c.C * W * W;
}
}  // namespace detail

/// exp(hat(phi)) = I + A W + B W^2 (Rodrigues), W = hat(phi).
/// J_left, if given, receives the SO(3) left Jacobian Jl(phi) = I + B W + C W^2,
/// the derivative of exp in phi under left perturbation:
/// exp(hat(phi + e)) = exp(hat(Jl(phi) e)) exp(hat(phi)) to first order in e.
inline Mat3 exp_so3(const Vec3& phi, Mat3* J_left = nullptr) {
  const RotationCoefficients c(phi.norm());
  const Mat3 W = hat(phi);
  if (J_left) *J_left = detail::so3_left_jacobian(c, W);
  return Mat3::Identity() + c.A * W + c.B * W * W;
}

/// Jl(phi)^-1 = I - W/2 + D W^2, W = hat(phi), D = (1 - (t/2) cot(t/2)) / t^2 -> 1/12,
/// t = |phi|: the inverse of the left Jacobian exp_so3 gives.
inline Mat3 left_jacobian_so3_inverse(const Vec3& phi) {
  const double t = phi.norm();
  const double t2 = t * t;
  const double D = t < kSmallAngle ? (1 + t2 / 60 * (1 + t2 / 42)) / 12 : (1 - 0.5 * t / std::tan(0.5 * t)) / t2;
  const Mat3 W = hat(phi);
  return Mat3::Identity() - 0.5 * W + D * W * W;
}

namespace detail {
/// log of a rotation: the angle is atan2(|u|, (tr R - 1)/2), u = vee(R - R^T)/2,
/// with the axis taken from the symmetric part of R near a half turn.
inline Vec3 rotation_log(const Mat3& R) {
  const Vec3 u = vee(R);
  const double s = u.norm();
  const double c = 0.5 * (R.trace() - 1);
  const double t = std::atan2(s, c);
  if (t < kSmallAngle) return (1 + t * t / 6 * (1 + 7 * t * t / 60)) * u;  // t / sin t
  if (M_PI - t > kSmallAngle) return (t / s) * u;
  // Near pi, sin t is tiny: read the axis off R + R^T = 2 cos t I + 2 (1 - cos t) w w^T.
  const Mat3 S = (0.5 * (R + R.transpose()) - c * Mat3::Identity()) / (1 - c);
  int k = 0;
  S.diagonal().maxCoeff(&k);
  Vec3 w = S.col(k) / std::sqrt(S(k, k));
  if (w.dot(u) < 0) w = -w;
  return t * w.normalized();
}
}  // namespace detail

/// w = log(R), the rotation vector with exp(hat(w)) = R and |w| <= pi (angle
/// atan2(|u|, (tr R - 1)/2), u = vee(R - R^T)/2; axis from R + R^T near a half turn).
/// J_right_inverse, if given, receives Jr(w)^-1 = Jl(-w)^-1 = I + W/2 + D W^2
/// (W = hat(w), D as in left_jacobian_so3_inverse), the derivative of log under
/// right perturbation of R: log(R exp(hat(e))) = w + Jr(w)^-1 e to first order in e.
inline Vec3 log_so3(const Mat3& R, Mat3* J_right_inverse = nullptr) {
  const Vec3 w = detail::rotation_log(R);
  if (J_right_inverse) *J_right_inverse = left_jacobian_so3_inverse(-w);
  return w;
}

namespace detail {
/// The SE(3) left Jacobian [[Jl_SO3, 0], [Q, Jl_SO3]] of xi = [w; v], from the
/// coefficients of t = |w|, W = hat(w) and V = hat(v) (see exp_se3).
inline Mat6 se3_left_jacobian(const RotationCoefficients& rc, const Mat3& W, const Mat3& V, double t) {
  const double t2 = t * t;
  // Barfoot's coefficients: c1 = (t - sin t)/t^3, c2 = (t^2 + 2 cos t - 2)/(2 t^4),
  // c3 = (2 t - 3 sin t + t cos t)/(2 t^5).
  const double c1 = rc.C;
  double c2, c3;
  if (t < kSeriesAngle) {
    constexpr double s2[] = {1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200};
    constexpr double s3[] = {1.0 / 120,       -2.0 / 5040,      3.0 / 362880,
                             -4.0 / 39916800, 5.0 / 6227020800, -6.0 / 1307674368000};
    c2 = horner(s2, t2);
    c3 = horner(s3, t2);
  } else {
    const double s = std::sin(t), c = std::cos(t);
    c2 = (t2 + 2 * c - 2) / (2 * t2 * t2);
    c3 = (2 * t - 3 * s + t * c) / (2 * t2 * t2 * t);
  }
  const Mat3 WV = W * V, VW = V * W, WVW = WV * W, WW = W * W;
  const Mat3 Q = 0.5 * V + c1 * (WV + VW + WVW) + c2 * (WW * V + VW * W - 3 * WVW) + c3 * (WVW * W + W * WVW);
  Mat6 J;
  const Mat3 Jr = so3_left_jacobian(rc, W);
  J.topLeftCorner<3, 3>() = Jr;
  J.topRightCorner<3, 3>().setZero();
  J.bottomLeftCorner<3, 3>() = Q;
  J.bottomRightCorner<3, 3>() = Jr;
  return J;
}
}  // namespace detail

/// exp(hat(xi)) for any twist coordinates xi = [w; v]: R = exp(hat(w)) = I + A W + B W^2,
/// p = Jl_SO3(w) v = (I + B W + C W^2) v, W = hat(w).
/// J_left, if given, receives the SE(3) left Jacobian, the derivative of exp under
/// left perturbation: exp(hat(xi + e)) = exp(hat(Jl(xi) e)) exp(hat(xi)) to first
/// order in e. Jl(xi) = sum_k ad(xi)^k / (k+1)! = [[Jl_SO3(w), 0], [Q, Jl_SO3(w)]] with
/// Barfoot's closed form (rotation-first ordering), V = hat(v):
/// Q = V/2 + c1 (W V + V W + W V W) + c2 (W^2 V + V W^2 - 3 W V W) + c3 (W V W^2 + W^2 V W),
/// c1 = (t - sin t)/t^3, c2 = (t^2 + 2 cos t - 2)/(2 t^4), c3 = (2 t - 3 sin t + t cos t)/(2 t^5),
/// t = |w|, from their series below kSeriesAngle.
inline SE3 exp_se3(const Vec6& xi, Mat6* J_left = nullptr) {
  const Vec3 w = xi.head<3>();
  const RotationCoefficients c(w.norm());
  const Mat3 W = hat(w);
  const Mat3 W2 = W * W;
  if (J_left) *J_left = detail::se3_left_jacobian(c, W, hat(Vec3(xi.tail<3>())), w.norm());
  return {Mat3::Identity() + c.A * W + c.B * W2, (Mat3::Identity() + c.B * W + c.C * W2) * xi.tail<3>()};
}

/// log of a rigid transform: w = log_so3(R), v = Jl_SO3(w)^-1 p.
inline Vec6 log_se3(const SE3& g) {
  Vec6 xi;
  const Vec3 w = log_so3(g.R);
  xi.head<3>() = w;
  xi.tail<3>() = left_jacobian_so3_inverse(w) * g.p;
  return xi;
}

/// The twist [w; v].
inline Vec6 twist(const Vec3& w, const Vec3& v) {
  Vec6 x;
  x << w, v;
  return x;
}

/// Ad(g) = [[R, 0], [hat(p) R, R]], so that hat(Ad(g) xi) = g hat(xi) g^-1.
inline Mat6 Ad(const SE3& g) {
  Mat6 m;
  m.topLeftCorner<3, 3>() = g.R;
  m.topRightCorner<3, 3>().setZero();
  m.bottomLeftCorner<3, 3>() = hat(g.p) * g.R;
  m.bottomRightCorner<3, 3>() = g.R;
  return m;
}

/// Ad(g) xi without forming the 6x6 matrix.
inline Vec6 Ad_apply(const SE3& g, const Vec6& xi) {
  Vec6 out;
  const Vec3 Rw = g.R * xi.head<3>();
  out.head<3>() = Rw;
  out.tail<3>() = g.p.cross(Rw) + g.R * xi.tail<3>();
  return out;
}

/// ad(xi) = [[hat(w), 0], [hat(v), hat(w)]], the Lie bracket [xi, .].
inline Mat6 ad(const Vec6& xi) {
  Mat6 m;
  const Mat3 W = hat(Vec3(xi.head<3>()));
  m.topLeftCorner<3, 3>() = W;
  m.topRightCorner<3, 3>().setZero();
  m.bottomLeftCorner<3, 3>() = hat(Vec3(xi.tail<3>()));
  m.bottomRightCorner<3, 3>() = W;
  return m;
}

/// Rotation from a unit quaternion (w, x, y, z).
inline Mat3 rotation_from_quaternion(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

/// Unit quaternion (w, x, y, z) of a rotation, with w >= 0 (docs/measurement-files.md).
inline Vec4 quaternion_from_rotation(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {q.w(), q.x(), q.y(), q.z()};
}

/// Angle of the rotation R_a^T R_b, accurate for small angles.
inline double rotation_angle_between(const Mat3& Ra, const Mat3& Rb) {
  const Mat3 D = Ra.transpose() * Rb;
  return std::atan2(vee(D).norm(), 0.5 * (D.trace() - 1));
}

}  // namespace poecal
