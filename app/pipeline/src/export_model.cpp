#include "poecal/pipeline/export_model.hpp"

#include "poecal/io/input_guard.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/io/urdf_export.hpp"
#include "poecal/io/urdf_model.hpp"

namespace poecal::pipeline {

namespace {

/// The written text read back as the model it describes.
Model read_back(const std::string& text, ExportFormat format, const std::string& out, const Model& model) {
  if (format != ExportFormat::urdf) return parse_model_json(text, out);
  return parse_urdf(text, out, exported_urdf_chain(model)).model;
}

}  // namespace

ExportRun run_export(const ExportCommandOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.model.robot}});
  const Model model = load_robot(o.model, log);
  const ModelExport e = export_model(model, o.format);
  ExportRun run;
  run.robot = model.name;
  run.unrepresented_angle = e.unrepresented_angle;
  // The check reads what is written, not the table in memory.
  run.residual = compare_models(model, read_back(e.text, o.format, o.out, model), kExportCheckConfigurations, 1);
  write_file_atomically(o.out, e.text);
  return run;
}

}  // namespace poecal::pipeline
