#include "poecal/io/model_export.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_export.hpp"

#include <algorithm>
#include <cmath>

namespace poecal {

namespace {

/// Below this |z_i x z_{i+1}| (or a normal shorter than this, in m) the
/// direction of the common normal is taken from elsewhere.
constexpr double kDegenerate = 1e-12;

/// A joint axis line at q = 0 in {S}.
struct Line {
  Vec3 point, z;
};

/// A unit vector perpendicular to z: `preferred` with its z part removed, or e_x / e_y.
Vec3 perpendicular(const Vec3& z, const Vec3& preferred) {
  for (const Vec3& c : {preferred, Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY())}) {
    const Vec3 x = c - c.dot(z) * z;
    if (x.norm() > 1e-6) return x.normalized();
  }
  return Vec3::UnitX();
}

/// Signed angle from a to b about the unit axis n (a, b perpendicular to n).
double angle_about(const Vec3& a, const Vec3& b, const Vec3& n) { return std::atan2(a.cross(b).dot(n), a.dot(b)); }

/// The common normal of consecutive axes: its feet on both, its unit direction
/// x (from the first to the second), and the (possibly tilted) second axis.
struct Normal {
  Vec3 foot_first, foot_second, x;
  Line second;
  double unrepresented = 0;
};

Normal common_normal(const Line& a, const Vec3& entry, Line b, const Vec3& previous_x, double max_offset) {
  Normal n;
  const Vec3 c = a.z.cross(b.z);
  const Vec3 r = b.point - entry;
  double t = 0;  // foot on a, from the entry point
  bool parallel = c.norm() < kDegenerate;
  if (!parallel) {
    t = r.cross(b.z).dot(c) / c.squaredNorm();
    parallel = std::abs(t) > max_offset;
  }
  if (parallel) t = 0;
  n.foot_first = entry + t * a.z;
  // The foot on b: the point of b nearest to foot_first.
  Vec3 foot_b = b.point + (n.foot_first - b.point).dot(b.z) * b.z;
  Vec3 x = foot_b - n.foot_first;
  x -= x.dot(a.z) * a.z;  // exactly perpendicular to a (exact already unless parallel)
  n.x = x.norm() > kDegenerate ? Vec3(x.normalized())
                               : (c.norm() > kDegenerate ? Vec3(c.normalized()) : perpendicular(a.z, previous_x));
  if (parallel) {
    // DH turns b only about x: its part along x cannot be expressed.
    const Vec3 tilted = (b.z - b.z.dot(n.x) * n.x).normalized();
    n.unrepresented = std::atan2(b.z.dot(n.x), b.z.dot(tilted));
    b.z = tilted;
    foot_b = n.foot_first + x.dot(n.x) * n.x;
  }
  n.foot_second = foot_b;
  b.point = foot_b;
  n.second = b;
  return n;
}

std::vector<Line> axis_lines(const Model& model) {
  std::vector<Line> lines;
  for (const Joint& j : model.joints)
    lines.push_back(j.type == JointType::revolute ? Line{joint_axis_point(j), j.twist.head<3>().normalized()}
                                                  : Line{Vec3::Zero(), j.twist.tail<3>().normalized()});
  return lines;
}

SE3 frame(const Vec3& x, const Vec3& z, const Vec3& origin) {
  SE3 g;
  g.R.col(0) = x;
  g.R.col(1) = z.cross(x);
  g.R.col(2) = z;
  g.p = origin;
  return g;
}

double robot_size(const Model& model) {
  double size = model.home.p.norm();
  for (const Joint& j : model.joints) size = std::max(size, joint_axis_point(j).norm());
  return std::max(size, 1.0);
}

}  // namespace

/// In the order of ExportFormat.
const std::vector<std::string_view>& export_format_names() {
  static const std::vector<std::string_view> names{"dh", "mdh", "poe", "urdf", "ur-kinematics"};
  return names;
}

std::optional<ExportFormat> parse_export_format(std::string_view name) {
  const auto& names = export_format_names();
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) return std::nullopt;
  return static_cast<ExportFormat>(found - names.begin());
}

DhFit nearest_dh(const Model& model, DhConvention convention) {
  const int n = model.dof();
  std::vector<Line> lines = axis_lines(model);
  const double max_offset = kParallelOffsetRatio * robot_size(model);
  // Sweep the chain: entry[i] is where the previous normal meets axis i, exit[i]
  // where the next one leaves it, x[i] the next normal's direction.
  std::vector<Vec3> entry(static_cast<std::size_t>(n)), exit(static_cast<std::size_t>(n)),
      x(static_cast<std::size_t>(n));
  DhFit fit;
  entry[0] = lines[0].point;
  Vec3 previous_x = perpendicular(lines[0].z, Vec3::UnitX());
  for (int i = 0; i + 1 < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // A prismatic axis has no line of its own: it is taken through the entry point.
    if (model.joints[k + 1].type == JointType::prismatic) lines[k + 1].point = entry[k];
    const Normal nm = common_normal(lines[k], entry[k], lines[k + 1], previous_x, max_offset);
    exit[k] = nm.foot_first;
    x[k] = nm.x;
    lines[k + 1] = nm.second;
    entry[k + 1] = nm.foot_second;
    fit.unrepresented_angle.push_back(nm.unrepresented);
    previous_x = nm.x;
  }
  const auto last = static_cast<std::size_t>(n - 1);
  exit[last] = entry[last];
  x[last] = n > 1 ? perpendicular(lines[last].z, x[last - 1]) : previous_x;

  DhTable& t = fit.table;
  t.convention = convention;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    DhJoint j;
    j.type = model.joints[k].type;
    j.limits = model.joints[k].limits;
    const Vec3 x_before = i == 0 ? x[0] : x[k - 1];
    j.offset = angle_about(x_before, x[k], lines[k].z);
    j.d = (exit[k] - entry[k]).dot(lines[k].z);
    if (convention == DhConvention::standard && i + 1 < n) {
      j.a = (entry[k + 1] - exit[k]).dot(x[k]);
      j.alpha = angle_about(lines[k].z, lines[k + 1].z, x[k]);
    } else if (convention == DhConvention::modified && i > 0) {
      j.a = (entry[k] - exit[k - 1]).dot(x[k - 1]);
      j.alpha = angle_about(lines[k - 1].z, lines[k].z, x[k - 1]);
    }
    t.joints.push_back(j);
  }
  // Frame 0 sits on axis 1 with x along the first normal (the modified table's
  // frame 0 is frame 1 at q = 0); the last frame on axis n, x along the last normal.
  t.base = frame(x[0], lines[0].z, entry[0]);
  t.tool = frame(x[last], lines[last].z, exit[last]).inverse() * model.home;
  return fit;
}

ExportResidual compare_models(const Model& original, const Model& exported, int configurations, std::uint64_t seed) {
  Random rng(seed);
  const Eigen::MatrixXd q = random_joints(original, configurations, rng);
  ExportResidual r;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    const SE3 a = forward_kinematics(original, q.col(k)), b = forward_kinematics(exported, q.col(k));
    r.position = std::max(r.position, (a.p - b.p).norm());
    r.orientation = std::max(r.orientation, rotation_angle_between(a.R, b.R));
  }
  return r;
}

ModelExport export_model(const Model& model, ExportFormat format) {
  ModelExport out;
  Model written = model;
  switch (format) {
    case ExportFormat::urdf: out.text = model_to_urdf(model); return out;
    case ExportFormat::ur_kinematics: throw UsageError("the ur-kinematics file is written against the robot's URDF");
    case ExportFormat::poe: written.dh.reset(); break;
    case ExportFormat::dh:
    case ExportFormat::mdh: {
      DhFit fit = nearest_dh(model, format == ExportFormat::dh ? DhConvention::standard : DhConvention::modified);
      written = model_from_dh(model.name, fit.table);
      written.visuals = model.visuals;
      written.masses = model.masses;
      written.compliance = model.compliance;
      out.unrepresented_angle = std::move(fit.unrepresented_angle);
      break;
    }
  }
  out.text = model_to_json(written);
  return out;
}

}  // namespace poecal
