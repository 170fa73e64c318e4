// Export of a (calibrated) model: the nearest DH or MDH table, or the POE
// screw axes, as a JSON model file that load_model_file reads back.
#pragma once

#include "poecal/core/model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// The formats of `poecal export`. export_model writes the first four from the
/// model alone; ur_kinematics needs the robot's URDF (ur_kinematics.hpp).
enum class ExportFormat { dh, mdh, poe, urdf, ur_kinematics };
std::optional<ExportFormat> parse_export_format(std::string_view name);
const std::vector<std::string_view>& export_format_names();

/// Consecutive axes whose common normal meets the first axis farther than
/// this many times the robot's size (at least 1 m) count as parallel: DH
/// would need an offset d that grows without bound as they become parallel.
inline constexpr double kParallelOffsetRatio = 10;

/// The DH (or MDH) table nearest to a model: along the common normal of every
/// pair of consecutive axes, which describes the pair exactly unless they are
/// (nearly) parallel. There the normal is taken through the previous frame's
/// origin (d = 0) and the next axis is tilted into the plane DH can express:
/// `unrepresented_angle[i]` is that tilt (Hayati's beta) for the pair (i, i+1).
struct DhFit {
  DhTable table;
  std::vector<double> unrepresented_angle;  // dof - 1 entries, rad
};

DhFit nearest_dh(const Model& model, DhConvention convention);

/// How far an exported model is from the original over random configurations
/// within the limits: the largest tool position and orientation differences.
struct ExportResidual {
  double position = 0;     // m
  double orientation = 0;  // rad
};

ExportResidual compare_models(const Model& original, const Model& exported, int configurations, std::uint64_t seed);

/// The model as a JSON model file of the format (docs/workflow.md, Model files), or as a
/// URDF (urdf_export.hpp).
struct ModelExport {
  std::string text;
  std::vector<double> unrepresented_angle;  // dh, mdh: as in DhFit; empty for poe
};

/// dh, mdh, poe or urdf; a UsageError for ur_kinematics.
ModelExport export_model(const Model& model, ExportFormat format);

}  // namespace poecal
