#include "export_command.hpp"
#include "input_guard.hpp"
#include "output.hpp"

#include "poecal/io/model_export.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/urdf_export.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace poecal::app {

namespace {

/// Random configurations the written file is compared on.
constexpr int kCheckConfigurations = 1000;

/// The written text read back as the model it describes.
Model read_back(const std::string& text, ExportFormat format, const std::string& out, const Model& model) {
  if (format != ExportFormat::urdf) return parse_model_json(text, out);
  return parse_urdf(text, out, exported_urdf_chain(model)).model;
}

}  // namespace

void add_export_command(CLI::App& app, ExportCommandOptions& o) {
  CLI::App* c = app.add_subcommand("export", "Write a model (calibrated.json) as a DH or MDH table, POE screw axes or a URDF");
  c->add_option("--model,--robot", o.model, "Model file (calibrated.json), URDF or built-in robot")->required();
  add_urdf_options(*c, o.urdf);
  const auto& names = export_format_names();
  c->add_option("--format", o.format,
                "dh, mdh (nearest table; what it cannot represent is reported), poe, or urdf (joint origins and axes "
                "that reproduce the model's kinematics; the link and joint names of the URDF the model came from, else link_0 ... "
                "tool)")
      ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())))
      ->capture_default_str();
  c->add_option("--out", o.out, "File to write (JSON model, or URDF)")->required();
}

int run_export(const ExportCommandOptions& o) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.model}});
  const Model model = load_robot(o.model, o.urdf);
  const ExportFormat format = *parse_export_format(o.format);
  const ModelExport e = export_model(model, format);
  // The check reads what is written, not the table in memory.
  const ExportResidual r = compare_models(model, read_back(e.text, format, o.out, model), kCheckConfigurations, 1);
  for (std::size_t i = 0; i < e.unrepresented_angle.size(); ++i)
    if (std::abs(e.unrepresented_angle[i]) > 0)
      fmt::print("joints {} and {}: nearly parallel; {} cannot represent a tilt of {:.4g} mrad\n", i + 1, i + 2, o.format,
                 e.unrepresented_angle[i] * 1e3);
  write_file_atomically(o.out, e.text);
  fmt::print("wrote {} model of {} to {}; loaded back, largest difference over {} configurations: {:.3g} mm, {:.3g} mrad\n",
             o.format, model.name, o.out, kCheckConfigurations, r.position * 1e3, r.orientation * 1e3);
  return 0;
}

}  // namespace poecal::app
