// Internal: what URDF writers share: roll-pitch-yaw angles, and where a
// calibrated joint puts its link's frame.
#pragma once

#include "poecal/core/model.hpp"

#include <string>

namespace poecal::detail {

/// URDF rpy of R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 rpy(const Mat3& R);

/// The inverse of rpy.
Mat3 rotation_from_rpy(const Vec3& rpy);

/// "x y z" in the shortest text that reads back to the same doubles.
std::string xyz_text(const Vec3& v);

/// The frame of a joint's child link at q = 0 and the joint's axis in it.
struct JointFrame {
  SE3 frame;
  Vec3 axis;
};

/// A link frame of the URDF (`nominal`, in {S} at q = 0) carried to the
/// calibrated joint: its origin moved onto the calibrated axis (revolute; the
/// nearest point), its orientation kept, so links and their meshes stay where
/// the user's tools expect them; the axis is then written in that frame.
JointFrame calibrated_link_frame(const Joint& joint, const SE3& nominal);

}  // namespace poecal::detail
