#include "poecal/estimate/simulation.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace poecal {

namespace {

Vec3 normal3(Random& rng, double sigma) { return {rng.normal(sigma), rng.normal(sigma), rng.normal(sigma)}; }

Vec3 uniform3(Random& rng, double half_width) {
  return {rng.uniform(-half_width, half_width), rng.uniform(-half_width, half_width),
          rng.uniform(-half_width, half_width)};
}

Vec3 position_noise(const NoiseModel& noise, Random& rng) {
  switch (noise.type) {
    case NoiseModel::Type::none: return Vec3::Zero();
    case NoiseModel::Type::uniform: return uniform3(rng, noise.position);
    case NoiseModel::Type::gauss:
    case NoiseModel::Type::smr: return normal3(rng, noise.position);
  }
  return Vec3::Zero();
}

Vec3 orientation_noise(const NoiseModel& noise, Random& rng) {
  switch (noise.type) {
    case NoiseModel::Type::uniform: return uniform3(rng, noise.orientation);
    case NoiseModel::Type::gauss: return normal3(rng, noise.orientation);
    default: return Vec3::Zero();
  }
}

/// A random rigid transform with rotation and translation errors of the given sizes.
SE3 random_error(Random& rng, const KinematicErrors& e) {
  Vec6 xi;
  xi << normal3(rng, e.angle), normal3(rng, e.length);
  return exp_se3(xi);
}

Model perturbed_dh(const Model& nominal, Random& rng, const KinematicErrors& e) {
  DhTable t = *nominal.dh;
  for (DhJoint& j : t.joints) {
    j.a += rng.normal(e.length);
    j.alpha += rng.normal(e.angle);
    j.d += rng.normal(e.length);
    j.offset += rng.normal(e.angle);
  }
  t.base = random_error(rng, e) * t.base;
  t.tool = t.tool * random_error(rng, e);
  Model m = model_from_dh(nominal.name + "-actual", t);
  m.visuals = nominal.visuals;  // drawn with the nominal's meshes
  return m;
}

Model perturbed_poe(const Model& nominal, Random& rng, const KinematicErrors& e) {
  Model m = nominal;
  m.name = nominal.name + "-actual";
  const SE3 base = random_error(rng, e);
  for (Joint& j : m.joints) {
    const bool revolute = j.type == JointType::revolute;
    const Vec3 w = revolute ? Vec3(j.twist.head<3>()) : Vec3(j.twist.tail<3>());
    const Mat3 frame = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), w).toRotationMatrix();
    const Vec3 u1 = frame.col(0), u2 = frame.col(1);  // perpendicular to the axis
    const Vec3 turned = exp_so3(rng.normal(e.angle) * u1 + rng.normal(e.angle) * u2) * w;
    if (revolute) {
      const Vec3 moved = joint_axis_point(j) + rng.normal(e.length) * u1 + rng.normal(e.length) * u2;
      j = revolute_joint(base.R * turned, base * moved, j.limits);
    } else {
      j = prismatic_joint(base.R * turned, j.limits);
    }
  }
  m.home = base * nominal.home * random_error(rng, e);
  return m;
}

}  // namespace

Model perturbed_robot(const Model& nominal, std::uint64_t seed, const KinematicErrors& errors) {
  Random rng(seed);
  Model actual = nominal.dh ? perturbed_dh(nominal, rng, errors) : perturbed_poe(nominal, rng, errors);
  actual.masses = nominal.masses;  // where the nominal puts them at q = 0, as the minimal model does
  return actual;
}

Eigen::MatrixXd random_joints(const Model& model, int poses, Random& rng) {
  Eigen::MatrixXd q(model.dof(), poses);
  for (int k = 0; k < poses; ++k)
    for (int i = 0; i < model.dof(); ++i) {
      const JointLimits& l = model.joints[static_cast<std::size_t>(i)].limits;
      q(i, k) = rng.uniform(l.lower, l.upper);
    }
  return q;
}

const std::array<Vec3, 3>& simulated_smr_layout() {
  static const std::array<Vec3, 3> layout{Vec3::Zero(), Vec3(0.05, 0.05 * std::sqrt(3.0), 0), Vec3(0.1, 0, 0)};
  return layout;
}

std::vector<Vec3> simulated_body_layout(std::size_t k) {
  const auto& smr = simulated_smr_layout();
  std::vector<Vec3> layout(smr.begin(), smr.end());
  for (std::size_t j = 3; j < k; ++j) {
    const double angle = 2 * M_PI * static_cast<double>(j - 3) / static_cast<double>(k - 3) + 0.3;
    layout.emplace_back(0.05 + 0.04 * std::cos(angle), 0.03 + 0.04 * std::sin(angle), j % 2 ? 0.02 : -0.02);
  }
  layout.resize(std::min(k, layout.size()));
  return layout;
}

MeasurementSet simulate_measurements(const Model& actual, const Eigen::MatrixXd& joints, MeasurementKind kind,
                                     const NoiseModel& noise, Random& rng, std::string source,
                                     std::size_t points_per_pose) {
  MeasurementSet set;
  set.source = std::move(source);
  set.kind = kind;
  set.joints = joints;
  const auto& layout = simulated_smr_layout();
  const std::vector<Vec3> body = kind == MeasurementKind::points ? simulated_body_layout(points_per_pose)
                                                                 : std::vector<Vec3>{};
  if (kind == MeasurementKind::points) set.points_per_pose = points_per_pose;
  for (Eigen::Index k = 0; k < joints.cols(); ++k) {
    const SE3 f = forward_kinematics(actual, joints.col(k));
    const std::size_t line = static_cast<std::size_t>(k) + 2;  // as written below a header row
    SmrPoints smr;
    const bool from_smr = kind == MeasurementKind::smr3 ||
                          (kind == MeasurementKind::pose && noise.type == NoiseModel::Type::smr);
    if (from_smr)
      for (std::size_t i = 0; i < 3; ++i) smr[i] = f * layout[i] + position_noise(noise, rng);
    switch (kind) {
      case MeasurementKind::pose:
        if (from_smr) {
          set.poses.push_back(smr_frame(smr, set.source, line));
        } else {
          const Vec3 dp = position_noise(noise, rng);
          set.poses.push_back({exp_so3(orientation_noise(noise, rng)) * f.R, f.p + dp});
        }
        break;
      case MeasurementKind::smr3:
        set.smr.push_back(smr);
        set.poses.push_back(smr_frame(smr, set.source, line));
        break;
      case MeasurementKind::point: set.poses.push_back({Mat3::Identity(), f.p + position_noise(noise, rng)}); break;
      case MeasurementKind::points: {
        const std::size_t first = set.points.size();
        for (const Vec3& c : body) set.points.push_back(f * c + position_noise(noise, rng));
        const SmrPoints t{set.points[first], set.points[first + 1], set.points[first + 2]};
        set.poses.push_back(smr_frame(t, set.source, line));
        break;
      }
    }
    set.lines.push_back(line);
  }
  return set;
}

}  // namespace poecal
