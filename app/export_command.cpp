#include "export_command.hpp"

#include "output.hpp"

#include "poecal/calib/urdf_export.hpp"

#include <fmt/format.h>

namespace poecal::app {

void add_export_command(CLI::App& app, ExportCommandOptions& o) {
  CLI::App* c = app.add_subcommand("export", "Write a robot model (e.g. calibrate's calibrated.json) in another format");
  c->add_option("--robot", o.robot, "Built-in robot, model file (JSON, e.g. calibrated.json) or URDF")->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--format", o.format, "urdf: joint origins and axes that reproduce the model's kinematics")
      ->check(CLI::IsMember({"urdf"}))
      ->capture_default_str();
  c->add_option("--out", o.out, "File to write")->required();
}

int run_export(const ExportCommandOptions& o) {
  const Model model = load_robot(o.robot, o.urdf);
  write_file_atomically(o.out, model_to_urdf(model));
  fmt::print("wrote {} ({}, {} joints; base link link_0, tip link tool)\n", o.out, model.name, model.dof());
  return 0;
}

}  // namespace poecal::app
