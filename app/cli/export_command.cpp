// `poecal export`: a model as a DH or MDH table, POE screw axes, a URDF or UR's
// kinematics file.
#include "commands.hpp"

#include "poecal/pipeline/export_model.hpp"

#include <fmt/format.h>

#include "poecal/core/lie.hpp"

#include <cmath>

namespace poecal::cli {

namespace {

struct ExportArgs {
  RobotArgs model;
  pipeline::ExportCommandOptions options;
  std::string format = "poe";  // as given, for the summary line
};

int run(ExportArgs& a) {
  pipeline::ExportCommandOptions& o = a.options;
  o.model = robot_source(a.model);
  const pipeline::ExportRun run = pipeline::run_export(o, console_log());
  for (std::size_t i = 0; i < run.unrepresented_angle.size(); ++i)
    if (std::abs(run.unrepresented_angle[i]) > 0)
      fmt::print("joints {} and {}: nearly parallel; {} cannot represent a tilt of {:.4g} mrad\n", i + 1, i + 2,
                 a.format, run.unrepresented_angle[i] * 1e3);
  if (!run.changed_joints.empty())
    fmt::print("{} into {}: changed the joints {}; kept {} joints, each with its transform\n", o.out, o.into,
               fmt::join(run.changed_joints, ", "), run.kept_joints);
  if (!run.tool_link.empty())
    fmt::print("{}: added the link '{}' for the calibrated tool frame\n", o.out, run.tool_link);
  if (run.tcp) {
    const Vec3 r = log_so3(run.tcp->R);
    fmt::print("the tool frame in tool0, the TCP to set in the controller (mm; rotation vector, rad): "
               "[{:.4f}, {:.4f}, {:.4f}, {:.6f}, {:.6f}, {:.6f}]\n",
               run.tcp->p.x() * 1e3, run.tcp->p.y() * 1e3, run.tcp->p.z() * 1e3, r.x(), r.y(), r.z());
  }
  fmt::print(
      "wrote {} model of {} to {}; loaded back, largest difference over {} configurations: {:.3g} mm, {:.3g} mrad\n",
      a.format, run.robot, o.out, pipeline::kExportCheckConfigurations, run.residual.position * 1e3,
      run.residual.orientation * 1e3);
  return 0;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  ExportArgs& a = *args;
  CLI::App* c = app.add_subcommand(
      "export", "Write a model (calibrated.json) as a DH or MDH table, POE screw axes, a URDF (alone or written "
                "into the robot's own) or UR's kinematics file");
  add_robot_options(*c, a.model, "Model file (calibrated.json), URDF or built-in robot", "--model,--robot")->required();
  std::vector<std::pair<std::string, ExportFormat>> formats;
  for (std::string_view name : export_format_names())
    formats.emplace_back(std::string(name), *parse_export_format(name));
  add_named_option(*c, "--format", a.options.format, formats,
                   "dh, mdh (nearest table; what it cannot represent is reported), poe, urdf (joint origins and axes "
                   "that reproduce the model's kinematics; the link and joint names of the URDF the model came from, "
                   "else link_0 ... tool; with --into, the robot's whole URDF) or ur-kinematics (UR's "
                   "default_kinematics.yaml format, for a model calibrated from a UR URDF; needs --into)",
                   &a.format)
      ->default_str(a.format);
  c->add_option("--out", a.options.out, "File to write (JSON model, URDF or YAML)")->required();
  c->add_option("--into", a.options.into,
                "The robot's own URDF, the one the model was calibrated from: urdf writes it with the calibrated "
                "chain's joints changed and every other element kept; ur-kinematics takes UR's base frame from it")
      ->check(CLI::ExistingFile);
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
