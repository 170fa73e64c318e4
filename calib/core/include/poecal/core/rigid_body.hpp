// The rigid body of smr3 and points data: its points in {T}, estimated from
// the measurements, and how far each pose's points are from that shape.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/measurement.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace poecal {

/// The body's points c_1..c_k in {T} (docs/method.md, Identification): c_1 = 0, c_3 on x, c_2
/// in the x-y plane from the mean distances between points 1-3 over all poses
/// (smr3's layout); every further point c_j the mean over poses of
/// F_k^-1 P_j,k, its least-squares position in the frame F_k that points 1-3
/// give at pose k. Empty for pose and point data.
std::vector<Vec3> body_layout(const MeasurementSet& data);

/// The rigid transform g minimising sum |measured_i - g body_i|^2 (Kabsch).
SE3 fit_rigid(std::span<const Vec3> body, std::span<const Vec3> measured);

/// Per pose, the rigidity residual: the RMS distance of its measured points
/// from the body `layout` fitted to them (fit_rigid). Empty without body points.
std::vector<double> rigidity_residuals(const MeasurementSet& data, const std::vector<Vec3>& layout);

/// A pose is a bad pose when its rigidity residual r is far above the others':
/// r > 3 median, r > median + 5 sigma with sigma = 1.4826 MAD (robust to the bad
/// poses themselves), and r > 10 um (the resolution of laser trackers: below it
/// any body is rigid to the instrument).
inline constexpr double kBadPoseMedianFactor = 3;
inline constexpr double kBadPoseSigmas = 5;
inline constexpr double kBadPoseFloor = 1e-5;
/// The rigidity residual above which a pose is bad: the largest of the three bounds.
double bad_pose_threshold(const std::vector<double>& residuals);
std::vector<std::size_t> bad_rigidity_poses(const std::vector<double>& residuals);

}  // namespace poecal
