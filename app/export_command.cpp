#include "export_command.hpp"
#include "output.hpp"

#include "poecal/calib/model_export.hpp"
#include "poecal/calib/model_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace poecal::app {

namespace {

/// Random configurations the written file is compared on.
constexpr int kCheckConfigurations = 1000;

}  // namespace

void add_export_command(CLI::App& app, ExportCommandOptions& o) {
  CLI::App* c = app.add_subcommand("export", "Write a model (calibrated.json) as a DH or MDH table or as POE screw axes");
  c->add_option("--model", o.model, "Model file (calibrated.json) or built-in robot")->required();
  const auto& names = export_format_names();
  c->add_option("--format", o.format, "dh, mdh (nearest table; what it cannot represent is reported) or poe")
      ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())))
      ->capture_default_str();
  c->add_option("--out", o.out, "Model file (JSON) to write")->required();
}

int run_export(const ExportCommandOptions& o) {
  const Model model = load_robot(o.model);
  const ModelExport e = export_model(model, *parse_export_format(o.format));
  // The check reads what is written, not the table in memory.
  const ExportResidual r = compare_models(model, parse_model_json(e.text, o.out), kCheckConfigurations, 1);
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
