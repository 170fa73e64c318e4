#include "poecal/pipeline/calibrate.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/joint_limits.hpp"
#include "poecal/estimate/registration.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/pipeline/error_field.hpp"
#include "poecal/pipeline/figures.hpp"
#include "poecal/pipeline/read_options.hpp"
#include "poecal/pipeline/report.hpp"
#include "poecal/pipeline/result_record.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <future>
#include <optional>

namespace poecal::pipeline {

namespace {

using PreparedRenderer = std::future<std::unique_ptr<render::Renderer>>;

reports::ReportImage report_image(RenderedFigure& f, const std::vector<record::ColorKey>& legend) {
  reports::ReportImage image;
  image.title = f.title;
  image.caption = f.caption;
  image.png.assign(f.png.begin(), f.png.end());
  image.legend = legend;
  image.argb = std::move(f.image.pixels);  // the report draws these instead of decoding the PNG
  image.width = f.image.width;
  image.height = f.image.height;
  return image;
}

/// The error field's panels, drawn before the robots' renders so that its
/// layout and PNG run beside them; no future if drawing failed (warned).
std::future<ErrorFieldFigure> start_error_field(const CalibrationResult& result, const CalibrationInput& in,
                                                render::Renderer& renderer, std::optional<double> arrows,
                                                const Log& log) {
  try {
    ErrorFieldOptions field;
    field.renderer = &renderer;
    field.arrows = arrows;
    ErrorFieldDrawing drawing = draw_error_field(error_field_data(result, in.calibration, in.verification), field);
    return std::async(std::launch::async,
                      [d = std::move(drawing)]() mutable { return finish_error_field(std::move(d)); });
  } catch (const std::exception& e) {
    log.warn(fmt::format("no error field: {}", e.what()));
    return {};
  }
}

/// The error field, after the robots' renders; if it fails, they stay.
void write_error_field(OutputDir& dir, std::future<ErrorFieldFigure>& field, std::vector<record::RenderRecord>& records,
                       std::vector<reports::ReportImage>& images, const Log& log) {
  if (!field.valid()) return;
  try {
    RenderedFigure f = field.get().figure;
    dir.write("figures/error_field.png", f.png);
    records.push_back({"figures/error_field.png", f.title, f.caption, f.magnification, {}});
    images.push_back(report_image(f, {}));
  } catch (const std::exception& e) {
    log.warn(fmt::format("no error field: {}", e.what()));
  }
}

/// Renders into `dir` and into `records`; returns them for the report.
std::vector<reports::ReportImage> write_renders(OutputDir& dir, const CalibrationResult& result,
                                                const CalibrationInput& in, PreparedRenderer& prepared,
                                                std::optional<double> arrows,
                                                std::vector<record::RenderRecord>& records, const Log& log) {
  std::vector<reports::ReportImage> images;
  std::future<ErrorFieldFigure> field;
  try {
    const MeasurementSet& shown = in.verification ? *in.verification : in.calibration;
    const SetReport& errors = in.verification ? *result.verification : result.calibration;
    const std::unique_ptr<render::Renderer> renderer = prepared.get();
    field = start_error_field(result, in, *renderer, arrows, log);
    for (RenderedFigure& f : render_result_figures(result, shown, errors, in.actual, renderer.get())) {
      const std::string file = "figures/" + f.name + ".png";
      dir.write(file, f.png);
      const std::vector<record::ColorKey> legend = color_keys(f.legend);
      records.push_back({file, f.title, f.caption, f.magnification, legend});
      images.push_back(report_image(f, legend));
    }
    write_error_field(dir, field, records, images, log);
  } catch (const std::exception& e) {
    log.warn(fmt::format("no renders: {}", e.what()));
    records.clear();
    images.clear();
  }
  return images;
}

record::SetUnits units_record(const FileUnits& u) { return {u.length, u.angle, u.columns}; }

void warn_joint_limits(const MeasurementSet& set, const Model& nominal, const Log& log) {
  for (const std::string& w : joint_limit_warnings(set, nominal)) log.warn(w);
}

/// --cross-validate: the run's options scored on held-out folds; none without.
std::optional<CrossValidation> cross_validation(const CalibrationInput& in, const IdentificationOptions& identification,
                                                RegistrationMode registration, const CrossValidationRequest& request,
                                                const Log& log) {
  if (request.folds == 0) return std::nullopt;
  return run_cross_validation(request, in.nominal, in.calibration, identification, registration, log);
}

/// Into the record, its warnings too, as the calibration's are.
void add_cross_validation(record::ResultRecord& record, const std::optional<CrossValidation>& cv) {
  if (!cv) return;
  record.cross_validation = cross_validation_record(*cv);
  for (const std::string& w : cv->warnings()) record.warnings.push_back(w);
}

}  // namespace

CalibrationRun calibrate_and_write(const CalibrationInput& in, const IdentificationOptions& identification,
                                   RegistrationMode registration, const OutputOptions& output,
                                   const std::filesystem::path& out, const Log& log) {
  PreparedRenderer renderer;
  if (output.render) renderer = prepare_renderer(in.nominal);
  CalibrationRun run;
  check_cross_validation(output.cross_validation, in.calibration);
  // After the data check, which names joint values in degrees as such, not as
  // a page of joint-limit warnings; before any other failure, which they may explain.
  const auto warn_limits = [&] {
    warn_joint_limits(in.calibration, in.nominal, log);
    if (in.verification) warn_joint_limits(*in.verification, in.nominal, log);
  };
  try {
    run.result = calibrate_registered(in.nominal, in.calibration, in.verification, identification, registration);
  } catch (const NotIdentifiableError&) {
    warn_limits();
    throw;
  }
  warn_limits();
  if (in.compliance)
    run.result.compliance = compliance_report(run.result, in.calibration, identification, in.compliance->left_out);
  const std::optional<CrossValidation> cv =
      cross_validation(in, identification, registration, output.cross_validation, log);
  const CalibrationResult& result = run.result;
  OutputDir dir(out, output.force);
  std::vector<reports::ReportImage> images;
  std::vector<record::RenderRecord> renders;
  if (output.render) images = write_renders(dir, result, in, renderer, output.error_arrows, renders, log);
  run.record = result_record(result, renders, output.references);
  add_error_field_data(run.record, in.calibration, in.verification);
  add_cross_validation(run.record, cv);
  if (in.calibration_units) run.record.calibration.units = units_record(*in.calibration_units);
  if (in.verification_units && run.record.verification)
    run.record.verification->units = units_record(*in.verification_units);
  dir.write("result.json", record::to_json(run.record));
  const auto model_file = [&](const Model& m, const char* name) {
    dir.write(name, model_to_json(with_meshes_relative_to(m, dir.target() / name)));
  };
  model_file(result.calibrated, "calibrated.json");
  // calibrated.json is in the measurement frame; this one in the robot's own base frame
  if (result.registration)
    model_file(registered_model(result.calibrated, {result.registration->transforms.base.inverse(), {}}),
               "calibrated_base_frame.json");
  if (output.report) write_report(dir, run.record, images);
  dir.commit();
  for (const std::string& w : result.warnings()) log.warn(w);
  run.folder = dir.target();
  run.report = output.report;
  return run;
}

CalibrationRun run_calibration(const CalibrateOptions& o, const Log& log) {
  const Model nominal = load_robot(o.robot, log);
  const ReadOptions read = read_options_for(o.read, nominal);
  ReadNotes calibration_notes, verification_notes;
  const MeasurementSet calibration = read_measurements(o.calibration, read, &calibration_notes);
  warn_all(calibration_notes, log);
  std::optional<MeasurementSet> verification;
  if (!o.verification.empty()) {
    verification = read_measurements(o.verification, read, &verification_notes);
    warn_all(verification_notes, log);
  }
  std::optional<Model> actual;
  if (!o.actual.empty()) actual = load_model_file(o.actual);
  IdentificationOptions identification = o.identification;
  const std::optional<ComplianceChoice> compliance =
      resolve_compliance(o.compliance, nominal, calibration, identification);
  const CalibrationInput input{nominal,
                               calibration,
                               verification ? &*verification : nullptr,
                               actual ? &*actual : nullptr,
                               &calibration_notes.units,
                               verification ? &verification_notes.units : nullptr,
                               compliance ? &*compliance : nullptr};
  return calibrate_and_write(input, identification, o.registration, o.output, o.out, log);
}

}  // namespace poecal::pipeline
