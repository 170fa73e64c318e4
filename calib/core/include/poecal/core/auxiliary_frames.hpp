// The auxiliary frames g_i of the minimal model (docs/method.md, Auxiliary frames).
#pragma once

#include "poecal/core/model.hpp"

namespace poecal {

/// Distance from the origin of {S} below which a revolute axis counts as
/// passing through it, so that its frame is built like a prismatic joint's.
inline constexpr double kAxisThroughOrigin = 1e-9;

/// The rotation that turns z onto the unit vector w about z x w: identity for
/// w = z, Rx(pi) for w = -z.
Mat3 rotation_z_onto(const Vec3& w);

/// g_i = (R_i, o_i) of one joint, z along the joint axis, so that
/// xi_i = Ad(g_i) zeta_i with zeta_i = [e_z; 0] (revolute) or [0; e_z] (prismatic).
/// Revolute: o_i is the foot of the perpendicular from the origin, y_i points
/// along o_i; through the origin and for prismatic joints, o_i = 0 and R_i is
/// rotation_z_onto(axis).
SE3 auxiliary_frame(const Joint& joint);

}  // namespace poecal
