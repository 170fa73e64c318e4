#include "poecal/estimate/identification.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <set>

namespace poecal {

namespace {

std::string joint_list(const std::set<int>& joints) {
  return fmt::format("joint{} {}", joints.size() > 1 ? "s" : "", fmt::join(joints, ", "));
}

/// Joint i (from 1) spans little of what a revolute joint can: its columns, which scale with q_i, stay alike.
bool narrow(const MinimalModel& model, const HintGeometry& geometry, int joint) {
  const auto i = static_cast<std::size_t>(joint - 1);
  if (i >= geometry.joint_span.size()) return true;
  const double span = geometry.joint_span[i].second - geometry.joint_span[i].first;
  if (model.nominal().joints[i].type == JointType::revolute) return span < kNarrowSpan;
  const JointLimits& l = model.nominal().joints[i].limits;
  return span < 0.5 * (l.upper - l.lower);
}

void append(std::string& hint, const std::string& part) { hint += (hint.empty() ? "" : "; ") + part; }

}  // namespace

std::string unidentifiable_hint(const MinimalModel& model, const UnidentifiableCombination& combination,
                                const HintGeometry& geometry) {
  std::set<int> joints;
  bool tool = false;
  for (const auto& [k, weight] : combination.terms) {
    const int joint = model.parameters()[static_cast<std::size_t>(k)].joint;
    if (joint == model.dof()) tool = true;
    else joints.insert(joint + 1);
  }
  std::string hint;
  const bool on_axis = geometry.point_axis_distance && *geometry.point_axis_distance < kPointOnAxis;
  if (on_axis && (joints.count(model.dof()) || tool)) {
    append(hint, fmt::format("the measured point lies on joint {}'s axis ({:.3g} mm from it), so where that axis "
                             "points cannot be seen: measure a point off the axis (tens of millimetres)",
                             model.dof(), *geometry.point_axis_distance * 1e3));
    joints.erase(model.dof());
    tool = false;
  }
  std::set<int> narrow_joints, wide_joints;
  for (int j : joints) (narrow(model, geometry, j) ? narrow_joints : wide_joints).insert(j);
  if (!narrow_joints.empty())
    append(hint, fmt::format("move {} over a wider range, independently of the others", joint_list(narrow_joints)));
  if (!wide_joints.empty())
    append(hint, fmt::format("{} already span{} a wide range: vary the other joints together with {}, or add poses",
                             joint_list(wide_joints), wide_joints.size() > 1 ? "" : "s",
                             wide_joints.size() > 1 ? "them" : "it"));
  if (tool)
    append(hint, "vary the tool orientation more (the wrist joints), or measure a tool point off the last axis");
  return hint;
}

}  // namespace poecal
