// Universal Robots' kinematics file, as UR's ROS description reads it (the
// format of its default_kinematics.yaml): per joint the x, y, z, roll, pitch,
// yaw of the joint's <origin>, and a hash (docs/robot-software.md).
#pragma once

#include "poecal/core/model.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// A UR arm's joints, and the file's entry for each.
inline constexpr std::array<std::string_view, 6> kUrJoints{"shoulder_pan_joint", "shoulder_lift_joint",
                                                           "elbow_joint",        "wrist_1_joint",
                                                           "wrist_2_joint",      "wrist_3_joint"};
inline constexpr std::array<std::string_view, 6> kUrKinematicsEntries{"shoulder", "upper_arm", "forearm",
                                                                      "wrist_1",  "wrist_2",   "wrist_3"};

/// A calibrated UR arm as UR's description builds it: every joint turns about
/// z of its link's frame, the shoulder's origin is in UR's base frame (the
/// links `base` and `base_link_inertia` of the description), and tool0 is
/// wrist_3_link's frame. The file holds the six origins; the tool frame {T}
/// it cannot hold is the tcp, {T} in tool0, which the controller takes.
struct UrKinematics {
  std::array<SE3, 6> origins;
  SE3 tcp;
  SE3 base;  // UR's base frame in {S}
  std::vector<std::string> warnings;
};

/// The model's joints in its URDF's link frames (calibrated_link_frame),
/// each turned the least that puts z on the calibrated axis. `urdf` (the text
/// of `source`) is the UR description the model was read from; it gives UR's
/// base frame. InputErrors: a model without the six UR joints, a URDF without
/// the link `base_link_inertia` or `base`. A URDF whose link frames are not
/// the description's (older ones turn about y) gets a warning.
UrKinematics ur_kinematics(const Model& calibrated, const std::string& urdf, const std::string& source);

/// The file's text: the six entries, `hash: poecal_` and 16 hexadecimal digits
/// of the entries' text (FNV-1a), and the tcp in a comment.
std::string ur_kinematics_yaml(const UrKinematics& kinematics, std::string_view robot);

/// The six origins of such a file. InputError at `source:line` for anything else.
std::array<SE3, 6> parse_ur_kinematics(const std::string& text, const std::string& source);

/// The chain UR's description builds from the six origins, links named as
/// there: base_link_inertia (UR's base frame) -> shoulder_link ... wrist_3_link
/// -> flange -> tool0, axes z, for reading a file back through urdfdom.
std::string ur_description_urdf(const std::array<SE3, 6>& origins);

/// The model a file's origins describe, read through ur_description_urdf by
/// urdfdom, in {S} (UR's base frame at `base`) with {T} at `tcp` in tool0.
Model ur_kinematics_model(const std::array<SE3, 6>& origins, const SE3& base, const SE3& tcp);

}  // namespace poecal
