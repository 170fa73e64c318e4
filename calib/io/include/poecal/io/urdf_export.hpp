// A model as a URDF file (the inverse of urdf_model.hpp's reader).
#pragma once

#include "poecal/core/model.hpp"
#include "poecal/io/urdf_model.hpp"

#include <string>

namespace poecal {

/// The model as URDF text: link_0 (= {S}) ... link_n and `tool` (= {T}),
/// joint i with its frame g_i at q = 0 (auxiliary_frame: z along the axis), so
/// origin_i = g_{i-1}^-1 g_i, axis (0, 0, 1) and f(q) = prod exp(hat(xi_i) q_i) f(0)
/// exactly; tool_joint's origin is g_n^-1 f(0). Limits are kept; visuals go to
/// the link they move with, absolute mesh paths as file:// URIs. `parse_urdf`
/// with base link_0 and tip `tool` reads it back.
/// A model read from a URDF (model.urdf) keeps that URDF's names instead: its
/// base and tip links, each joint's name and child link, and the child link's
/// frame, moved onto the joint's axis (the axis is then written in that frame);
/// mesh references are written as the URDF wrote them (package://...).
std::string model_to_urdf(const Model& model);

/// The base and tip links `parse_urdf` reads model_to_urdf(model) back with.
UrdfOptions exported_urdf_chain(const Model& model);

}  // namespace poecal
