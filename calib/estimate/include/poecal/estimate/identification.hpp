// Identification of eta from measurements (docs/method.md, Identification): the
// paper's traditional (TIM) and modified (MIM) methods, maximum likelihood
// (ML, the default), Huber's robust reweighting of ML, and the baselines of docs/method.md (cm2, cm3, cm4, dh), whose
// results are carried over into eta.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/method.hpp"
#include "poecal/estimate/observability.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// Standard deviations of the measurement noise: per position coordinate (m)
/// and per rotation axis (rad).
struct NoiseSigma {
  double position = 0;
  double orientation = 0;
};

struct IdentificationOptions {
  Method method = Method::ml;
  /// Real data settle in a few to a few tens (docs/method.md, Stopping).
  int max_iterations = 100;
  double step_tolerance = 1e-12;  // |delta eta|_inf
  double rms_tolerance = 1e-9;    // relative change of both RMS errors
  /// Two updates in a row that each lower the cost by less than this in
  /// chi-square units (a parameter moved by one standard deviation is worth
  /// 1): what is left is noise, however far an update goes along a direction
  /// the data barely determine.
  double noise_cost_tolerance = 1e-2;
  /// Singular values below this fraction of the largest count as zero.
  double rank_tolerance = 1e-10;
  /// ML with these weights instead of weights estimated from the residuals.
  std::optional<NoiseSigma> sigma;
  /// Joint compliance under gravity beside the geometry (docs/compliance.md):
  /// POE methods only.
  std::optional<ComplianceSpec> compliance;
  /// Levenberg-Marquardt: damp any step that would raise the cost (off only to
  /// show what plain Gauss-Newton does).
  bool damping = true;

  /// The most updates anyone may ask for (the command line's bound too).
  static constexpr int kMaxIterations = 1000;
  /// UsageError naming the member unless max_iterations is 1..kMaxIterations,
  /// the tolerances are positive and finite and a given sigma's position is
  /// positive (its orientation may be 0 for point data); identify() checks.
  void validate() const;
};

/// RMS errors of the calibration set at one iterate (index 0 = nominal).
struct IterationRecord {
  int index = 0;
  double position_rms = 0;
  std::optional<double> orientation_rms;
  /// The method's own cost: its sum of squared (weighted) residuals; for MIM
  /// the sum of its two halves'.
  double cost = 0;
};

/// A direction in parameter space that the data does not determine: the
/// parameters (indices into eta) with their weights in the unit null vector.
struct UnidentifiableCombination {
  double singular_value = 0;
  std::vector<std::pair<int, double>> terms;
  std::string hint;  // which joints to move more
};

/// Of the stacked identification Jacobian at the solution, rows scaled by the
/// noise sigmas (ML's, estimated from the final residuals for TIM and MIM too),
/// columns of the identified parameters.
struct Identifiability {
  int rank = 0;
  double condition_number = 0;  // largest / smallest singular value; inf if singular
  Eigen::VectorXd singular_values;
  std::vector<UnidentifiableCombination> unidentifiable;
  /// Of the same Jacobian with unit-norm columns (observability.hpp).
  Observability scaled;
  /// sqrt(C_jj) per identified parameter (order of IdentificationResult::identified),
  /// C = (A^T A)^+ with the rows weighted by the sigmas estimated per unit block
  /// (robust: by its scales and Huber weights).
  Eigen::VectorXd standard_deviations;
  /// Pairs of identified parameters (indices into eta) with |rho| > kStrongCorrelation.
  std::vector<Correlation> correlations;
};

/// Of a baseline's stacked Jacobian in its own parameters at the solution
/// (cm3 is redundant by design; dh drops its redundant columns by pivoting).
struct ModelJacobian {
  int parameters = 0;
  int rank = 0;
  double condition_number = 0;  // largest / smallest singular value; inf if singular
};

inline constexpr double kStrongCorrelation = 0.95;

/// What a hint checks against the geometry it blames.
struct HintGeometry {
  /// Per joint, the lowest and highest value in the data.
  std::vector<std::pair<double, double>> joint_span;
  /// Point data: the measured point's distance from the last joint's axis (m).
  std::optional<double> point_axis_distance;
};

/// A measured point nearer than this to the last axis counts as on it (m).
inline constexpr double kPointOnAxis = 1e-3;
/// A revolute joint that spans less than this in the data moves too little (rad).
inline constexpr double kNarrowSpan = 1.5;

/// What would determine a combination, checked against the geometry: a
/// measured point on the last axis hides where that axis points (measure a
/// point off it); a joint that spans little of its range is asked to move more
/// (its columns scale with q_i), one that already spans widely to move with
/// the others; tool parameters ask for more varied tool orientations.
std::string unidentifiable_hint(const MinimalModel& model, const UnidentifiableCombination& combination,
                                const HintGeometry& geometry);

/// The robust method's Huber weights at the solution: a pose's weight is the
/// smaller of its blocks' (position-unit rows; rotation rows of pose data).
struct RobustWeights {
  double threshold = 0;  // Huber's c on a block's residual norm over its (robust) scale
  struct Pose {
    std::size_t pose = 0;  // 1 = the file's first pose
    std::size_t line = 0;  // in the measurement file
    double weight = 1;
  };
  std::vector<Pose> downweighted;  // weight below 1, lowest first
};

struct IdentificationResult {
  Method method = Method::ml;
  Eigen::VectorXd eta;          // all 4r + 2p + 6 entries
  std::vector<int> identified;  // entries of eta the data can move (point data: not phi)
  bool converged = false;
  StopReason stop_reason = StopReason::max_iterations;
  std::vector<IterationRecord> iterations;
  Identifiability identifiability;
  /// Noise sigmas, estimated from the final residuals or as given; no
  /// orientation sigma where the residual has no rotation rows (smr3, point).
  double sigma_position = 0;
  std::optional<double> sigma_orientation;
  bool sigma_estimated = true;
  /// Baselines only.
  std::optional<ModelJacobian> own_jacobian;
  /// Robust only.
  std::optional<RobustWeights> robust;
};

/// Iterates from eta = 0 until converged or options.max_iterations. Throws
/// NotIdentifiableError with fewer equations than parameters, or when the
/// iteration leaves the model's domain (diverged).
IdentificationResult identify(const MinimalModel& model, const MeasurementSet& data,
                              const IdentificationOptions& options);

/// The SMR points in {T} (docs/method.md, Identification): c_1 = 0, c_3 on x, c_2 in the x-y
/// plane, from the mean distances between the points over all poses.
std::array<Vec3, 3> smr_layout(const MeasurementSet& data);

}  // namespace poecal
