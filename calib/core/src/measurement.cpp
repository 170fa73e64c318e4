#include "poecal/core/measurement.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/model.hpp"

#include <array>
#include <cmath>

namespace poecal {

namespace {

/// SMR points closer than this are one point measured twice: laser trackers
/// resolve about 1e-5 m.
constexpr double kSmrMinDistance = 1e-6;

/// Below this sine of the angle between T1T3 and T1T2 the normal z of the SMR
/// plane, and so the frame's orientation, is dominated by measurement noise.
constexpr double kSmrMinSine = 1e-3;

void check_smr_points_apart(const SmrPoints& t, std::string_view source, std::size_t line) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!t[i].allFinite()) throw_input_error(source, line, "", "SMR point T{} is not finite", i + 1);
  constexpr std::array<std::array<std::size_t, 2>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};
  for (const auto& [i, j] : kPairs) {
    const double distance = (t[j] - t[i]).norm();
    if (distance < kSmrMinDistance)
      throw_input_error(source, line, "", "SMR points T{} and T{} coincide: expected at least {} m apart, got {:.3g} m",
                        i + 1, j + 1, kSmrMinDistance, distance);
  }
}

}  // namespace

std::string_view kind_name(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::pose: return "pose";
    case MeasurementKind::smr3: return "smr3";
    case MeasurementKind::point: return "point";
    case MeasurementKind::points: return "points";
  }
  return "?";
}

std::span<const Vec3> MeasurementSet::body_points(std::size_t k) const {
  if (kind == MeasurementKind::smr3) return smr[k];
  if (kind == MeasurementKind::points)
    return std::span<const Vec3>(points).subspan(k * points_per_pose, points_per_pose);
  return {};
}
std::size_t MeasurementSet::body_point_count() const {
  if (kind == MeasurementKind::smr3) return 3;
  return kind == MeasurementKind::points ? points_per_pose : 0;
}

SE3 smr_frame(const SmrPoints& t, std::string_view source, std::size_t line) {
  check_smr_points_apart(t, source, line);
  const Vec3 t13 = t[2] - t[0];
  const Vec3 t12 = t[1] - t[0];
  const Vec3 normal = t13.cross(t12);
  const double sine = normal.norm() / (t13.norm() * t12.norm());
  if (!(sine >= kSmrMinSine))  // also NaN, from overflowing coordinates
    throw_input_error(source, line, "",
                      "SMR points T1, T2, T3 are nearly collinear: expected the sine of the angle "
                      "between T1T3 and T1T2 to be at least {}, got {:.3g}",
                      kSmrMinSine, sine);
  const Vec3 x = t13.normalized();
  const Vec3 z = normal.normalized();
  SE3 g;
  g.R.col(0) = x;
  g.R.col(1) = z.cross(x);
  g.R.col(2) = z;
  g.p = t[0];
  return g;
}

void check_joint_count(const MeasurementSet& set, const Model& model) {
  if (set.dof() == model.dof()) return;
  throw_input_error(set.source, set.header_line, "",
                    "header: expected {} joint columns q1..q{} for robot '{}', found {}", model.dof(), model.dof(),
                    model.name, set.dof());
}

MeasurementSet pose_subset(const MeasurementSet& set, const std::vector<std::size_t>& poses) {
  MeasurementSet out;
  out.source = set.source;
  out.kind = set.kind;
  out.points_per_pose = set.points_per_pose;
  out.header_line = set.header_line;
  out.joints.resize(set.joints.rows(), static_cast<Eigen::Index>(poses.size()));
  for (std::size_t m = 0; m < poses.size(); ++m) {
    const std::size_t k = poses[m];
    out.joints.col(static_cast<Eigen::Index>(m)) = set.joints.col(static_cast<Eigen::Index>(k));
    out.poses.push_back(set.poses[k]);
    out.lines.push_back(set.lines[k]);
    if (!set.smr.empty()) out.smr.push_back(set.smr[k]);
    const std::span<const Vec3> body = set.body_points(k);
    if (set.kind == MeasurementKind::points) out.points.insert(out.points.end(), body.begin(), body.end());
  }
  return out;
}

}  // namespace poecal
