// URDF robot descriptions (urdfdom): the serial chain between two links as a
// POE model, with its joint limits and its link meshes (docs/workflow.md, Model files).
#pragma once

#include "poecal/core/model.hpp"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// The most movable joints a chain may have (the --joints parser's bound).
inline constexpr int kMaxUrdfChainJoints = 64;

/// Which elements of the links are drawn.
enum class UrdfGeometry { visual, collision };

struct UrdfOptions {
  std::string base_link;  // {S}; empty: the URDF's root link
  std::string tip_link;   // {T}; empty: the end of the longest chain below the base
  /// Folders searched for `package://NAME/...` meshes, like ROS_PACKAGE_PATH: a
  /// package is a folder named NAME in one of them, or a folder whose
  /// package.xml names it. The URDF's own folder and its parents come last.
  std::vector<std::string> package_path;
  /// Meshes may be read from anywhere; otherwise only from the package path,
  /// the URDF's folder and ROS packages above it (a package.xml naming them).
  bool allow_any_path = false;
  /// Movable joints off the chain (a head, gripper fingers) at these values
  /// (rad, or m for prismatic joints) instead of zero; mimic joints follow
  /// their leader. Naming a joint that is unknown, fixed, a mimic or in the
  /// chain is an InputError.
  std::map<std::string, double> joint_values{};
  UrdfGeometry geometry = UrdfGeometry::visual;
};

/// A joint of the chain from the base's branch down to the tip, fixed or
/// movable, with its <origin> (parent link -> child link at q = 0).
struct UrdfChainJoint {
  std::string name, parent_link, child_link;
  bool movable = false;
  SE3 origin;
};

/// A link of the URDF: its frame in {S} with every joint at zero (joint_values
/// do not change it: this is the URDF's own geometry), and the
/// joint it hangs from (empty for the root).
struct UrdfLink {
  SE3 frame;
  std::string parent_link, parent_joint;
};

/// A model read from a URDF, and what the reader could not use but did not
/// need (missing meshes: the link is drawn without them); with the chain and
/// the whole tree, for writing a calibration back into the URDF.
struct UrdfModel {
  Model model;
  std::vector<std::string> warnings;
  std::vector<UrdfChainJoint> chain;
  std::map<std::string, UrdfLink> links;
};

/// The chain base -> tip: fixed joints are folded into the neighbouring
/// transforms; revolute, continuous and prismatic joints become POE joints,
/// xi = [w; -w x p] with w the joint axis and p the joint origin in {S} at
/// q = 0 (so f(q) = prod exp(hat(xi_i) q_i) f(0) equals the URDF's chain of
/// origin * motion(q_i)). The base may sit below the chain's top link only
/// through fixed joints. Mimic, floating and planar joints in the chain, and
/// links off the chain, are InputErrors naming the file and the joint or link;
/// so are joints that do not form one tree, non-finite transforms and more
/// than kMaxUrdfChainJoints movable joints in the chain. Every link's visuals
/// (UrdfOptions::geometry) and <inertial> masses become the model's, those off the chain placed with
/// UrdfOptions::joint_values; an entry there naming a joint that is unknown,
/// fixed, a mimic or in the chain is an InputError too.
UrdfModel load_urdf(const std::string& path, const UrdfOptions& options);
UrdfModel parse_urdf(const std::string& xml, const std::string& source, const UrdfOptions& options);

/// The text of a URDF file; InputError when it cannot be read.
std::string read_urdf_text(const std::string& path);

/// "A:B:C" -> {"A", "B", "C"}, empty entries dropped; each must be a folder.
std::vector<std::string> split_package_path(std::string_view text);

/// True for a path ending in ".urdf" (any case).
bool is_urdf_path(std::string_view path);

}  // namespace poecal
