#include "poecal/pipeline/export_model.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/io/ur_kinematics.hpp"
#include "poecal/io/urdf_export.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/io/urdf_update.hpp"
#include "poecal/render/assets.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

namespace poecal::pipeline {

namespace {

/// The read-back of the ur-kinematics file, as tight as the URDF's.
constexpr double kReadBackTolerance = 1e-9;
/// A joint origin moved further (m or rad) is no calibration of the URDF's robot.
constexpr double kLargeChange = 0.02;

/// The written text read back as the model it describes.
Model read_back(const std::string& text, ExportFormat format, const std::string& out, const Model& model) {
  if (format != ExportFormat::urdf) return parse_model_json(text, out);
  return parse_urdf(text, out, exported_urdf_chain(model)).model;
}

/// The built-in robots' meshes as files, so that the URDF names what a URDF reader can open.
void resolve_asset_meshes(Model& model) {
  for (LinkVisual& v : model.visuals)
    if (v.shape == VisualShape::mesh && v.uri.empty()) v.mesh = render::resolve_asset_path(v.mesh).string();
}

void export_into_urdf(const Model& model, const ExportCommandOptions& o, ExportRun& run, const Log& log) {
  const std::string original = read_urdf_text(o.into);
  const UrdfUpdate update = update_urdf(model, original, o.into);
  if (update.largest_change > kLargeChange)
    log.warn(fmt::format("{}: joint '{}' changes by {:.0f} mm or mrad (its origin's shift or turn) against {}: is the "
                         "model in the robot's base "
                         "frame? After registration calibrated.json is in the measurement frame; export "
                         "calibrated_base_frame.json",
                         o.out, update.largest_change_joint, update.largest_change * 1e3, o.into));
  const UrdfUpdateCheck check = check_urdf_update(model, original, update, o.out, kExportCheckConfigurations);
  run.residual = check.chain;
  run.changed_joints = update.changed_joints;
  run.tool_link = update.tool_link;
  run.kept_joints = check.kept_joints;
  write_file_atomically(o.out, update.text);
}

void export_ur_kinematics(const Model& model, const ExportCommandOptions& o, ExportRun& run, const Log& log) {
  if (o.into.empty())
    throw UsageError("--format ur-kinematics needs --into ROBOT.urdf, the UR description the model was calibrated "
                     "from (it gives UR's base frame)");
  const UrKinematics k = ur_kinematics(model, read_urdf_text(o.into), o.into);
  for (const std::string& w : k.warnings) log.warn(w);
  const std::string text = ur_kinematics_yaml(k, model.name);
  run.residual = compare_models(model, ur_kinematics_model(parse_ur_kinematics(text, o.out), k.base, k.tcp),
                                kExportCheckConfigurations, 1);
  if (run.residual.position > kReadBackTolerance || run.residual.orientation > kReadBackTolerance)
    throw std::runtime_error(
        fmt::format("{}: the UR kinematics read back differ from the model by {:.3g} m, {:.3g} rad "
                    "(a bug: please report it)",
                    o.out, run.residual.position, run.residual.orientation));
  run.tcp = k.tcp;
  write_file_atomically(o.out, text);
}

}  // namespace

/// The formats hold geometry only: an elastic model's compliances and masses go
/// into a model file beside the output, and the geometry is exported rigid.
void write_compliance_beside(Model& model, const std::string& out, const Log& log) {
  if (!model.compliance) return;
  const std::string beside = std::filesystem::path(out).replace_extension(".elastic.json").string();
  refuse_overwriting_inputs({"the elastic model beside --out", beside}, {{"--out", out}});
  write_file_atomically(beside, model_to_json(with_meshes_relative_to(model, beside)));
  log.warn(fmt::format("{} holds the geometry only; the joint compliances and masses of robot '{}' are in {} (a "
                       "model file of the whole elastic robot)",
                       out, model.name, beside));
  model.compliance.reset();
}

ExportRun run_export(const ExportCommandOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.model.robot}, {"--into", o.into}});
  if (!o.into.empty() && o.format != ExportFormat::urdf && o.format != ExportFormat::ur_kinematics)
    throw UsageError("--into is for --format urdf and ur-kinematics");
  Model model = load_robot(o.model, log);
  if (o.format == ExportFormat::urdf || o.format == ExportFormat::ur_kinematics)
    write_compliance_beside(model, o.out, log);
  ExportRun run;
  run.robot = model.name;
  if (o.format == ExportFormat::ur_kinematics) {
    export_ur_kinematics(model, o, run, log);
    return run;
  }
  if (!o.into.empty()) {
    export_into_urdf(model, o, run, log);
    return run;
  }
  if (o.format == ExportFormat::urdf) resolve_asset_meshes(model);
  const ModelExport e = export_model(with_meshes_relative_to(model, o.out), o.format);
  run.unrepresented_angle = e.unrepresented_angle;
  // The check reads what is written, not the table in memory.
  run.residual = compare_models(model, read_back(e.text, o.format, o.out, model), kExportCheckConfigurations, 1);
  write_file_atomically(o.out, e.text);
  return run;
}

}  // namespace poecal::pipeline
