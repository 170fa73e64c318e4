#include "poecal/pipeline/render_robots.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/magnify.hpp"
#include "poecal/image/png.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/pipeline/error_field.hpp"
#include "poecal/pipeline/label.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace poecal::pipeline {

namespace {

Eigen::VectorXd joint_values(const std::optional<std::vector<double>>& joints, const Model& nominal) {
  if (!joints) return Eigen::VectorXd::Zero(nominal.dof());
  if (static_cast<int>(joints->size()) != nominal.dof())
    throw InputError(fmt::format("--joints: robot '{}' has {} joints, but {} values were given", nominal.name,
                                 nominal.dof(), joints->size()));
  return Eigen::Map<const Eigen::VectorXd>(joints->data(), nominal.dof());
}

std::string read_result_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(fmt::format("cannot read '{}'", path));
  return text.str();
}

/// calibrated.json read as calibrate drew it: its mesh paths as written
/// (calibrate wrote them relative to the folder it ran in); one that is not
/// found from here but beside the file is taken from there. The paths do not
/// change the pixels.
Model calibrated_model(const std::string& path) {
  // as calibrate parses it (error_field_data): paths relative to the working folder
  Model m = parse_model_json(read_result_text(path), "calibrated.json");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (LinkVisual& v : m.visuals) {
    const std::filesystem::path mesh(v.mesh);
    if (v.mesh.empty() || mesh.is_absolute() || v.mesh.find("://") != std::string::npos) continue;
    if (!std::filesystem::exists(mesh) && std::filesystem::exists(folder / mesh)) v.mesh = (folder / mesh).string();
  }
  return m;
}

/// "ur5: nominal, actual and calibrated"
std::string label_title(const Model& nominal, const Comparison& c) {
  const std::vector<render::Role> roles = comparison_roles(c);
  std::string who;
  for (std::size_t i = 0; i < roles.size(); ++i)
    who += fmt::format("{}{}", i == 0 ? "" : i + 1 == roles.size() ? " and " : ", ", render::role_name(roles[i]));
  return fmt::format("{}: {}", nominal.name, who);
}

render::Image labelled(const render::Image& image, const Model& nominal, const Comparison& c, double k,
                       render::Renderer& renderer, const render::Scene& scene, render::RenderOptions options) {
  // side by side: each panel is framed for its own width, as render() does
  if (options.layout == render::Layout::side_by_side && scene.robots.size() > 1)
    options.width /= static_cast<int>(scene.robots.size());
  const ScaleBar bar = scale_bar(renderer.camera(scene, options), options.width, options.height);
  const bool compared = comparison_roles(c).size() > 1 && (c.actual || c.calibrated);
  const std::string magnification = compared ? fmt::format("deviations drawn {:g}x", k) : "";
  return label_render(image, label_title(nominal, c), magnification, bar);
}

RenderRun run_error_field_render(const RenderCommandOptions& o) {
  const std::string calibrated = (std::filesystem::path(o.result).parent_path() / "calibrated.json").string();
  refuse_overwriting_inputs({"--out", o.out}, {{"--result", o.result}, {"calibrated.json", calibrated}});
  record::ResultRecord record;
  try {
    record = record::parse_result(read_result_text(o.result), o.result);
  } catch (const record::RecordFormatError& e) {
    throw InputError(e.what());  // a bad result.json is bad input (exit code 3)
  }
  ErrorFieldOptions options;
  options.arrows = o.error_arrows;
  const ErrorFieldFigure figure = render_error_field(error_field_data(record, calibrated_model(calibrated)), options);
  write_file_atomically(o.out, figure.figure.png);
  return {figure.figure.magnification, figure.figure.caption};
}

}  // namespace

RenderRun run_render(const RenderCommandOptions& o, const Log& log) {
  if (o.error_field != !o.result.empty())
    throw UsageError(o.error_field ? "--error-field draws from a result: give --result DIR/result.json"
                                   : "--result is for --error-field: give both");
  if (o.error_arrows && !o.error_field)
    throw UsageError("--error-arrows is for --error-field (and calibrate and demo): the robot renders have none");
  if (o.error_field && o.label)
    throw UsageError("--label is for robot renders: the error field carries its own titles");
  if (o.error_field) return run_error_field_render(o);
  if (o.robot.robot.empty()) throw UsageError("--robot is required (or --result with --error-field)");
  refuse_overwriting_inputs({"--out", o.out},
                            {{"--robot", o.robot.robot}, {"--actual", o.actual}, {"--calibrated", o.calibrated}});
  const Model nominal = load_robot(o.robot, log);
  std::optional<Model> actual, calibrated;
  if (!o.actual.empty()) actual = load_model_file(o.actual);
  if (!o.calibrated.empty()) calibrated = load_model_file(o.calibrated);
  const Eigen::VectorXd q = joint_values(o.joints, nominal);

  Comparison comparison;
  comparison.actual = actual ? &*actual : nullptr;
  comparison.calibrated = calibrated ? &*calibrated : nullptr;
  double k = o.magnify;
  if (k <= 0) {
    const std::array<const Model*, 2> compared{comparison.actual, comparison.calibrated};
    k = suggested_magnification(nominal, compared, q);
  }
  const render::Scene scene = comparison_scene(nominal, comparison, q, k);
  render::Renderer renderer;
  const std::string caption = comparison_caption(nominal, comparison, q, k);
  render::Image image = renderer.render(scene, o.render);
  if (o.label) image = labelled(image, nominal, comparison, k, renderer, scene, o.render);
  write_file_atomically(o.out, image::encode_png(image, {.text = {{"Description", caption}}}));
  return {k, caption};
}

}  // namespace poecal::pipeline
