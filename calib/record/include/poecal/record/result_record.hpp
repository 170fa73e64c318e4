// The content of result.json (schema poecal.result/1, docs/workflow.md) as plain
// structs: what `poecal calibrate` writes and what the report draws from. It
// holds every key of the file, in the file's units (metres, radians); where
// a key may be missing from older files, the comment says what a reader gets.
// Reading and writing are in result_json.hpp.
#pragma once

#include "poecal/record/error_statistics.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace poecal::record {

struct PoseErrors {
  std::vector<double> position_m;
  std::vector<double> orientation_rad;  // empty for point data (the key is then absent)
  /// "position_vector_m": each pose's measured minus model position in the
  /// measurement frame (the error field's arrows); empty when absent (older files).
  std::vector<std::array<double, 3>> position_vector_m = {};
  friend bool operator==(const PoseErrors&, const PoseErrors&) = default;
};

/// A pose whose points are far from the rigid body's shape.
struct BadPose {
  int index = 0, line = 0;  // 0-based in the set; 1-based in its file
  double rigidity_m = 0;
  friend bool operator==(const BadPose&, const BadPose&) = default;
};

/// The bad-pose rule: r > median_factor * median, r > median + sigmas * 1.4826 MAD
/// and r > floor_m; threshold_m is the largest bound. The first three are 0
/// when absent (older readers did not read them).
struct BadPoseRule {
  double median_factor = 0, sigmas = 0, floor_m = 0, threshold_m = 0;
  friend bool operator==(const BadPoseRule&, const BadPoseRule&) = default;
};

/// smr3 and points data: each pose's rigidity residual and the bad poses.
struct Rigidity {
  std::vector<double> per_pose_m;
  BadPoseRule rule;
  std::vector<BadPose> bad_poses;
  friend bool operator==(const Rigidity&, const Rigidity&) = default;
};

/// A pose whose error after calibration stands out from its set's (outliers.hpp).
struct Outlier {
  int pose = 0, line = 0;  // 1 = the file's first pose; 1-based in its file
  double position_m = 0;
  std::optional<double> orientation_rad;  // absent for point data
  double scales = 0;                      // the larger error over its robust scale
  double weight = 1;                      // Huber's weight there
  friend bool operator==(const Outlier&, const Outlier&) = default;
};

/// "outliers": the rule (an error beyond `scales` robust sigmas, Huber's
/// weight below `weight`) and the poses it finds, largest first.
struct Outliers {
  double scales = 0, weight = 0;
  std::vector<Outlier> poses;
  friend bool operator==(const Outliers&, const Outliers&) = default;
};

/// The units a measurement file was read in ("units"): of its length and
/// angle columns, and the columns whose header gave them another unit.
struct SetUnits {
  std::string length, angle;                                 // "m", "mm", "um", "in"; "rad", "deg"
  std::vector<std::pair<std::string, std::string>> columns;  // an object in the file; absent when empty
  friend bool operator==(const SetUnits&, const SetUnits&) = default;
};

/// "representative_pose": the pose the renders show (median error before
/// calibration, pipeline/figures.hpp) and its joint values.
struct RepresentativePose {
  int pose = 0;                // 1 = the file's first pose
  std::vector<double> joints;  // rad, m for prismatic joints
  friend bool operator==(const RepresentativePose&, const RepresentativePose&) = default;
};

struct SetResult {
  std::string file, kind;  // "" when absent
  int poses = 0;
  SetStatistics before, after;
  PoseErrors per_pose_before, per_pose_after;        // "per_pose": {"before", "after"}
  std::optional<Rigidity> rigidity;                  // smr3 and points data only
  std::optional<SetStatistics> before_unregistered;  // when the frames were registered
  std::optional<SetUnits> units;                     // read from a file (not the demo's data); absent in older files
  std::optional<Outliers> outliers;                  // absent when there are none
  // Newer than the rest, last so that older aggregate initialisations still fit.
  /// "per_pose": {"measured_position_m"}: each pose's measured tool position
  /// (the measurement frame); empty when absent (older files).
  std::vector<std::array<double, 3>> measured_position_m = {};
  std::optional<RepresentativePose> representative_pose = {};  // absent in older files

  bool has_orientation() const { return before.orientation_rad.has_value(); }
  /// Empty, 0 and empty without rigidity (pose and point data).
  const std::vector<double>& rigidity_m() const;
  double rigidity_threshold_m() const;
  const std::vector<BadPose>& bad_poses() const;
  friend bool operator==(const SetResult&, const SetResult&) = default;
};

/// A parameter of an unidentifiable combination and its weight in the unit null vector.
struct Term {
  std::string parameter;
  double weight = 0;
  friend bool operator==(const Term&, const Term&) = default;
};

struct UnidentifiableCombination {
  double singular_value = 0;
  std::vector<Term> terms;
  std::string hint;  // which joints to move more; "" when absent
  friend bool operator==(const UnidentifiableCombination&, const UnidentifiableCombination&) = default;
};

/// Of the Jacobian with unit-norm columns: observability indices. The file
/// has null for a non-finite condition number or log det (a singular Jacobian).
struct ColumnScaled {
  std::vector<double> singular_values;  // empty when absent
  int rank = 0;                         // 0 when absent
  std::optional<double> condition_number;
  double o1 = 0, o5 = 0;
  std::optional<double> log_det;
  friend bool operator==(const ColumnScaled&, const ColumnScaled&) = default;
};

struct ParameterCorrelation {
  std::string first, second;
  double rho = 0;
  friend bool operator==(const ParameterCorrelation&, const ParameterCorrelation&) = default;
};

struct Identifiability {
  int rank = 0;
  std::optional<double> condition_number;  // null in the file when singular
  std::vector<double> singular_values;
  std::vector<UnidentifiableCombination> unidentifiable;
  std::optional<ColumnScaled> column_scaled;  // newer than the rest: may be absent
  /// sqrt(C_jj) by parameter name, in the file's order (an object in the file).
  std::vector<std::pair<std::string, double>> standard_deviations;
  double correlation_threshold = 0.95;
  std::vector<ParameterCorrelation> correlations;  // |rho| above the threshold, strongest first
  friend bool operator==(const Identifiability&, const Identifiability&) = default;
};

/// Names and flags are newer than eta: a reader derives the missing ones
/// ("eta K", identified).
struct Parameters {
  std::vector<double> eta;
  std::vector<std::string> names;
  std::vector<bool> identified;
  friend bool operator==(const Parameters&, const Parameters&) = default;
};

/// A joint's axis in both models ("nominal": {"direction", "point"}, "calibrated": ...).
struct JointAxisPair {
  int joint = 0;     // 1-based
  std::string type;  // "revolute" or "prismatic"
  std::array<double, 3> nominal_direction{}, calibrated_direction{};
  std::optional<std::array<double, 3>> nominal_point, calibrated_point;  // revolute only
  double angle_rad = 0;
  std::optional<double> distance_m;  // revolute only
  friend bool operator==(const JointAxisPair&, const JointAxisPair&) = default;
};

/// The noise sigmas the identification estimated or was given.
struct Noise {
  bool estimated = false;
  std::optional<double> position_m, orientation_rad;
  friend bool operator==(const Noise&, const Noise&) = default;
};

/// "registration": {S} in the measurement frame (base) and the measured frame
/// or point in the model's {T} (tool; no quaternion for point data).
struct RegistrationInfo {
  bool requested = false;  // --register; false when absent
  int iterations = 0;      // Gauss-Newton's; 0 when absent
  std::array<double, 3> base_position{}, tool_position{};
  std::array<double, 4> base_quaternion{};  // w, x, y, z
  std::optional<std::array<double, 4>> tool_quaternion;
  friend bool operator==(const RegistrationInfo&, const RegistrationInfo&) = default;
};

struct RobotInfo {
  std::string name;
  int dof = 0, revolute = 0, prismatic = 0;  // revolute, prismatic: 0 when absent
  friend bool operator==(const RobotInfo&, const RobotInfo&) = default;
};

/// A colour of a render and what it shows ("calibrated", "#0072b2").
struct ColorKey {
  std::string label;
  std::string color;  // sRGB, "#rrggbb"
  friend bool operator==(const ColorKey&, const ColorKey&) = default;
};

/// A render the run wrote beside result.json.
struct RenderRecord {
  std::string file;  // relative to result.json's folder
  std::string title, caption;
  double magnification = 1;
  std::vector<ColorKey> legend;
  friend bool operator==(const RenderRecord&, const RenderRecord&) = default;
};

/// "floor": the statistical floor (Cramer-Rao) of the data, the RMS model
/// error predicted at `configurations` ("verification" or "calibration").
struct FloorInfo {
  std::string configurations;
  int poses = 0;  // 0 when absent
  double position_rms_m = 0;
  std::optional<double> orientation_rms_rad;  // absent for point data
  /// What measurement noise adds to measured errors there (absent in older files).
  std::optional<RmsPair> measurement_noise;
  /// The larger of after/(+ noise) in position and orientation, where it
  /// judges the model (CalibrationResult::excess), and the ratio above which
  /// the run warns; absent otherwise.
  struct Excess {
    double ratio = 0, threshold = 0;
    friend bool operator==(const Excess&, const Excess&) = default;
  };
  std::optional<Excess> excess;

  std::optional<double> noise_position_rms_m() const;
  std::optional<double> noise_orientation_rms_rad() const;
  friend bool operator==(const FloorInfo&, const FloorInfo&) = default;
};

/// "compliance": the joint compliances identified beside the geometry
/// (docs/compliance.md), with what loads them.
struct ComplianceInfo {
  struct Joint {
    int joint = 0;  // from 1
    std::string name;
    std::string unit;  // "rad/Nm" or "m/N"
    double k = 0, standard_deviation = 0, jackknife_deviation = 0;
    bool significant = false;
    std::array<double, 2> load_range{};        // Nm or N
    std::array<double, 2> deflection_range{};  // rad or m
    double correlation_before = 0, correlation_after = 0;
    friend bool operator==(const Joint&, const Joint&) = default;
  };
  /// The payload's mass when the calibration identified it.
  struct MassEstimate {
    double standard_deviation_kg = 0, jackknife_deviation_kg = 0;
    bool significant = false;
    friend bool operator==(const MassEstimate&, const MassEstimate&) = default;
  };
  struct Payload {
    double mass_kg = 0;
    std::array<double, 3> centre_m{};
    std::optional<MassEstimate> estimate;
    friend bool operator==(const Payload&, const Payload&) = default;
  };
  std::array<double, 3> gravity_m_s2{};
  std::optional<Payload> payload;
  int jackknife_blocks = 0;
  std::vector<Joint> joints;
  std::vector<int> left_out;  // joints from 1 whose load hardly varies
  friend bool operator==(const ComplianceInfo&, const ComplianceInfo&) = default;
};

/// "robust": Huber's threshold and the poses the robust method
/// down-weighted, lowest weight first.
struct RobustInfo {
  struct Pose {
    int pose = 0, line = 0;  // 1 = the file's first pose; line 0 when absent
    double weight = 1;
    friend bool operator==(const Pose&, const Pose&) = default;
  };
  double threshold = 0;
  std::vector<Pose> downweighted;
  friend bool operator==(const RobustInfo&, const RobustInfo&) = default;
};

/// A published figure to compare with (calibrate --reference LABEL=RMS_MM).
struct Reference {
  std::string label;
  double position_rms_m = 0;
  friend bool operator==(const Reference&, const Reference&) = default;
};

/// "cross_validation" (calibrate --cross-validate K): each variant's held-out
/// errors over K folds of the calibration set's poses (docs/cross-validation.md).
struct CrossValidationInfo {
  struct Variant {
    std::string label;
    double position_rms_m = 0;                  // pooled over the held-out poses of the folds that identified
    std::optional<double> orientation_rms_rad;  // absent for point data
    std::vector<std::optional<double>> fold_position_rms_m;  // null where the fold failed
    int failed_folds = 0;
    friend bool operator==(const Variant&, const Variant&) = default;
  };
  int folds = 0;
  std::uint64_t seed = 0;
  int poses = 0;
  std::vector<Variant> variants;
  friend bool operator==(const CrossValidationInfo&, const CrossValidationInfo&) = default;
};

/// result.json, members in the file's key order.
struct ResultRecord {
  RobotInfo robot;
  std::string method;
  int parameter_count = 0;
  bool converged = false;
  std::string stop_reason;                  // "" when absent
  std::vector<IterationRecord> iterations;  // index 0: the nominal model
  SetResult calibration;
  std::optional<SetResult> verification;
  Identifiability identifiability;
  Noise noise;                       // Noise{} when absent
  std::optional<RobustInfo> robust;  // robust method only
  std::optional<FloorInfo> floor;    // newer than the rest: may be absent
  std::optional<ComplianceInfo> compliance;
  Parameters parameters;
  std::vector<JointAxisPair> axes;
  std::optional<RegistrationInfo> registration;
  std::vector<Reference> references;                         // the key is absent when empty
  std::vector<RenderRecord> renders;                         // the key is absent when empty
  std::vector<std::string> warnings;                         // the calibration's warnings; the key is absent when empty
  std::optional<CrossValidationInfo> cross_validation = {};  // --cross-validate only; newest, last
  friend bool operator==(const ResultRecord&, const ResultRecord&) = default;
};

}  // namespace poecal::record
