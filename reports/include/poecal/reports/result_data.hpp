// The content of result.json (schema poecal.result/1, DESIGN.md) as the report
// reads it. Values stay in the file's units (metres, radians); the pages
// convert them for display through format.hpp only.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace poecal::reports {

/// result.json is not valid JSON or lacks a key the report needs.
class ResultFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ErrorSummary {
  double mean = 0, max = 0, rms = 0;
};

struct SetStatistics {
  ErrorSummary position_m;
  std::optional<ErrorSummary> orientation_rad;  // absent for point data
};

struct PoseErrors {
  std::vector<double> position_m;
  std::vector<double> orientation_rad;  // empty for point data
};

/// A pose whose points are far from the rigid body's shape ("rigidity").
struct BadPose {
  int index = 0, line = 0;  // 0-based in the set; 1-based in its file
  double rigidity_m = 0;
};

struct SetResult {
  std::string file, kind;
  int poses = 0;
  SetStatistics before, after;
  PoseErrors per_pose_before, per_pose_after;
  std::optional<SetStatistics> before_unregistered;  // when the frames were registered
  std::vector<double> rigidity_m;  // per pose, smr3 and points data; else empty
  double rigidity_threshold_m = 0;  // above it a pose is bad
  std::vector<BadPose> bad_poses;
  bool has_orientation() const { return before.orientation_rad.has_value(); }
};

struct IterationRecord {
  int index = 0;
  double position_rms_m = 0;
  std::optional<double> orientation_rms_rad;
};

struct UnidentifiableCombination {
  double singular_value = 0;
  std::vector<std::pair<std::string, double>> terms;  // parameter name, weight
  std::string hint;                                   // which joints to move more; may be empty
};

/// Of the Jacobian with unit-norm columns: observability indices.
struct ColumnScaled {
  std::optional<double> condition_number;
  double o1 = 0, o5 = 0;
};

struct ParameterCorrelation {
  std::string first, second;
  double rho = 0;
};

struct Identifiability {
  int rank = 0;
  std::optional<double> condition_number;  // null in the file when singular
  std::vector<double> singular_values;
  std::vector<UnidentifiableCombination> unidentifiable;
  std::optional<ColumnScaled> column_scaled;          // newer than the rest: may be absent
  std::vector<ParameterCorrelation> correlations;     // |rho| above the threshold, strongest first
  double correlation_threshold = 0.95;
};

struct Parameters {
  std::vector<double> eta;
  std::vector<std::string> names;
  std::vector<bool> identified;
};

struct JointAxisPair {
  int joint = 0;
  std::string type;  // "revolute" or "prismatic"
  std::array<double, 3> nominal_direction{}, calibrated_direction{};
  std::optional<std::array<double, 3>> nominal_point, calibrated_point;  // revolute only
  double angle_rad = 0;
  std::optional<double> distance_m;  // revolute only
};

struct Noise {
  bool estimated = false;
  std::optional<double> position_m, orientation_rad;
};

/// result.json's "registration": {S} in the measurement frame (base) and the
/// measured frame or point in the model's {T} (tool; no quaternion for points).
struct RegistrationInfo {
  bool requested = false;
  std::array<double, 3> base_position{}, tool_position{};
  std::array<double, 4> base_quaternion{};
  std::optional<std::array<double, 4>> tool_quaternion;
};

struct RobotInfo {
  std::string name;
  int dof = 0, revolute = 0, prismatic = 0;
};

/// A colour of a render and what it shows ("calibrated", "#0072b2").
struct ColorKey {
  std::string label;
  std::string color;  // sRGB, "#rrggbb"
};

/// A render the run wrote beside result.json (its "renders" list).
struct RenderRecord {
  std::string file;  // relative to result.json's folder
  std::string title, caption;
  double magnification = 1;
  std::vector<ColorKey> legend;
};

/// result.json's "floor": the statistical floor (Cramer-Rao) of the data, the
/// RMS model error predicted at `configurations` ("verification" or "calibration").
struct FloorInfo {
  std::string configurations;
  int poses = 0;
  double position_rms_m = 0;
  std::optional<double> orientation_rms_rad;  // absent for point data
  /// What measurement noise adds to measured errors there ("measurement_noise";
  /// absent in older files).
  std::optional<double> noise_position_rms_m, noise_orientation_rms_rad;
};

/// result.json's "robust": Huber's threshold and the poses the robust method
/// down-weighted, lowest weight first.
struct RobustInfo {
  struct Pose {
    int pose = 0, line = 0;
    double weight = 1;
  };
  double threshold = 0;
  std::vector<Pose> downweighted;
};

/// A published figure to compare with (calibrate --reference LABEL=RMS_MM).
struct Reference {
  std::string label;
  double position_rms_m = 0;
};

struct ResultData {
  RobotInfo robot;
  std::string method;
  int parameter_count = 0;
  bool converged = false;
  std::string stop_reason;
  std::vector<IterationRecord> iterations;  // index 0: the nominal model
  SetResult calibration;
  std::optional<SetResult> verification;
  Identifiability identifiability;
  Noise noise;
  Parameters parameters;
  std::vector<JointAxisPair> axes;
  std::vector<RenderRecord> renders;
  std::optional<RegistrationInfo> registration;
  std::optional<FloorInfo> floor;    // newer than the rest: may be absent
  std::optional<RobustInfo> robust;  // robust method only
  std::vector<Reference> references;
};

/// Parses result.json text; throws ResultFormatError naming the missing or
/// malformed key. `source` names the file in messages.
ResultData parse_result(std::string_view json_text, std::string_view source = "result.json");

}  // namespace poecal::reports
