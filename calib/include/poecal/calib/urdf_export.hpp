// A model as a URDF file (the inverse of urdf_model.hpp's reader).
#pragma once

#include "poecal/calib/model.hpp"

#include <string>

namespace poecal {

/// The model as URDF text: link_0 (= {S}) ... link_n and `tool` (= {T}),
/// joint i with its frame g_i at q = 0 (auxiliary_frame: z along the axis), so
/// origin_i = g_{i-1}^-1 g_i, axis (0, 0, 1) and f(q) = prod exp(hat(xi_i) q_i) f(0)
/// exactly; tool_joint's origin is g_n^-1 f(0). Limits are kept; visuals go to
/// the link they move with, absolute mesh paths as file:// URIs. `parse_urdf`
/// with base link_0 and tip `tool` reads it back.
std::string model_to_urdf(const Model& model);

}  // namespace poecal
