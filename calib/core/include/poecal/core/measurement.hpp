// Measurement sets: what a tracker or camera measured at each pose, with the
// joint values (the files that hold them are poecal/io/measurement_csv.hpp).
#pragma once

#include "poecal/core/lie.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

struct Model;

/// pose: x,y,z,qw,qx,qy,qz of {T} in {S}; smr3: three SMR points per pose;
/// point: the tool point only; points: k >= 3 points of one rigid body per pose.
enum class MeasurementKind { pose, smr3, point, points };

std::string_view kind_name(MeasurementKind kind);

using SmrPoints = std::array<Vec3, 3>;

/// The measured data of one file, one column of `joints` per pose.
/// `poses` holds the measured frames (pose data, and the frames built from the
/// SMR points for smr3 data, from points 1-3 for points data); for point data
/// only `poses[k].p` is meaningful.
struct MeasurementSet {
  std::string source;  // file name, for messages
  MeasurementKind kind = MeasurementKind::pose;
  Eigen::MatrixXd joints;           // dof x m
  std::vector<SE3> poses;           // m
  std::vector<SmrPoints> smr;       // m for smr3 data, empty otherwise
  std::vector<Vec3> points;         // m * points_per_pose for points data, pose-major
  std::size_t points_per_pose = 0;  // k of points data
  std::vector<std::size_t> lines;   // source line of each pose
  std::size_t header_line = 1;

  std::size_t size() const { return poses.size(); }
  int dof() const { return static_cast<int>(joints.rows()); }
  bool has_orientation() const { return kind != MeasurementKind::point; }
  /// The points of one rigid body measured at pose `k`: smr3's three SMR
  /// points or the k points of points data; empty for pose and point data.
  std::span<const Vec3> body_points(std::size_t k) const;
  std::size_t body_point_count() const;
};

/// The tool frame of three SMR points (docs/method.md, Measurements): origin T1,
/// x along T1T3, z normal to the plane T1T2T3, y = z x x. Throws InputError at
/// `source:line` when the points are coincident or nearly collinear.
SE3 smr_frame(const SmrPoints& t, std::string_view source, std::size_t line);

/// The poses `poses` (indices into `set`) of a set, in that order, with their lines.
MeasurementSet pose_subset(const MeasurementSet& set, const std::vector<std::size_t>& poses);

/// InputError unless the set has one joint column per joint of `model`.
void check_joint_count(const MeasurementSet& set, const Model& model);

}  // namespace poecal
