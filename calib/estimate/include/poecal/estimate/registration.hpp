// Registration of the measurement frame and the tool frame: the rigid
// transforms that put a nominal model's f(q) where a tracker or motion-capture
// system sees the tool, before any kinematic parameter is identified.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/statistics.hpp"

namespace poecal {

/// Measured = X_MS f(q) X_TM': `base` is the pose of the robot's {S} in the
/// measurement frame, `tool` the pose of the measured frame in the model's
/// {T} (point data: only tool.p, the measured point in {T}, is meaningful).
struct Registration {
  SE3 base;
  SE3 tool;
  int iterations = 0;
  bool converged = false;
};

/// Orientation residuals count as position residuals of this lever (m): a
/// rotation of 1 mrad weighs like 0.1 mm, the size of a marker or SMR layout.
inline constexpr double kRegistrationLever = 0.1;

/// When a nominal model is far enough from the data to need registration
/// first: position RMS above 10 mm or orientation RMS above 10 mrad.
inline constexpr double kRegistrationPositionRms = 10e-3;
inline constexpr double kRegistrationOrientationRms = 10e-3;
bool needs_registration(const SetStatistics& nominal_errors);

/// Closed-form start, then Gauss-Newton on
///   pose and smr3 data: sum |p_meas - p|^2 + L^2 |log(R_meas R^T)|^2, (R, p) = X f(q) Y,
///   point data:         sum |p_meas - X f(q) t|^2,
/// with X = base, Y = tool (t = tool.p) and L = kRegistrationLever. The start:
/// for frames, the null vector of R_X R_B,k - R_A,k R_Y^T = 0 (both projected
/// onto SO(3)) and then the positions by linear least squares; for points, the
/// lifted linear model p_meas = M p_B + K vec(R_B) + p_X (M = R_X, K = R_X (x) t^T),
/// M projected onto SO(3), then t and p_X by linear least squares.
/// NotIdentifiableError when the data do not determine the transforms
/// (too few or too alike poses) or the iteration does not converge.
Registration register_frames(const Model& nominal, const MeasurementSet& data);

/// The closed-form start of `register_frames` alone: a few linear solves, for
/// ranking many readings of the data (data_check.hpp).
Registration registration_start(const Model& nominal, const MeasurementSet& data);

/// The sum of squares `register_frames` minimises, for checks.
double registration_cost(const Model& nominal, const MeasurementSet& data, const Registration& r);

/// The nominal model seen from the measurement frame with the registered tool:
/// twists Ad(X) xi_i, f(0) = X f(0) Y, visuals and masses moved by X; so that
/// its f(q) = X f_nominal(q) Y exactly.
Model registered_model(const Model& nominal, const Registration& r);

/// A loading seen from the measurement frame: gravity turned by X, the payload's
/// centre in the registered tool frame.
Loading registered_loading(Loading loading, const Registration& r);

}  // namespace poecal
