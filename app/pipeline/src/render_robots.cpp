#include "poecal/pipeline/render_robots.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/magnify.hpp"
#include "poecal/image/png.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/comparison.hpp"

#include <fmt/format.h>

#include <array>

namespace poecal::pipeline {

namespace {

Eigen::VectorXd joint_values(const std::optional<std::vector<double>>& joints, const Model& nominal) {
  if (!joints) return Eigen::VectorXd::Zero(nominal.dof());
  if (static_cast<int>(joints->size()) != nominal.dof())
    throw InputError(fmt::format("--joints: robot '{}' has {} joints, but {} values were given", nominal.name,
                                 nominal.dof(), joints->size()));
  return Eigen::Map<const Eigen::VectorXd>(joints->data(), nominal.dof());
}

}  // namespace

RenderRun run_render(const RenderCommandOptions& o, const Log& log) {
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
  write_file_atomically(o.out, image::encode_png(renderer.render(scene, o.render)));
  return {k, comparison_caption(nominal, comparison, q, k)};
}

}  // namespace poecal::pipeline
