// A calibration written into the robot's own URDF: the calibrated chain's
// joints changed, every other byte kept (docs/robot-software.md).
#pragma once

#include "poecal/core/model.hpp"
#include "poecal/io/model_export.hpp"

#include <string>
#include <vector>

namespace poecal {

struct UrdfUpdate {
  std::string text;
  std::vector<std::string> changed_joints;  // in chain order
  std::string tool_link;                    // added for {T}; empty when the URDF had it
  std::string base_link, tip_link;          // the chain parse_urdf reads the model from
  /// The movable joint whose <origin> moved most, and by how much (the larger
  /// of m and rad): far more than a calibration corrects says the model is not
  /// in the robot's base frame.
  std::string largest_change_joint;
  double largest_change = 0;
};

/// `urdf` (the text of `source`) with the joints of `calibrated`'s chain set
/// to its kinematics: each movable joint's <origin> and <axis> (the link
/// frames of calibrated_link_frame; the base correction lands on the first),
/// and the fixed joint into the tip link carries {T}. When the tip link is the
/// last movable joint's own link and {T} is elsewhere, a fixed child link
/// `<tip>_tool` is added for it. Only the values of those attributes change
/// (missing <origin>/<axis> are inserted). The model must come from a URDF
/// with the same chain: different names or joint counts are InputErrors that
/// name the difference.
UrdfUpdate update_urdf(const Model& calibrated, const std::string& urdf, const std::string& source);

/// What `check_urdf_update` measured of a written URDF.
struct UrdfUpdateCheck {
  ExportResidual chain;  // forward kinematics of the written chain against the model
  double off_chain = 0;  // largest change of a kept joint's transform (m or rad)
  std::size_t kept_joints = 0;
};

/// Reads `update.text` back with urdfdom and compares: the same links and
/// joints as `original` (plus the tool link), the chain's forward kinematics
/// against the model over `configurations`, and every joint not changed with
/// the transform it had. A std::runtime_error says what does not hold.
UrdfUpdateCheck check_urdf_update(const Model& calibrated, const std::string& original, const UrdfUpdate& update,
                                  const std::string& out, int configurations);

}  // namespace poecal
