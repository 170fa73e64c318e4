#include "poecal/pipeline/figures.hpp"

#include "poecal/core/kinematics.hpp"
#include "poecal/core/magnify.hpp"
#include "poecal/image/png.hpp"
#include "poecal/pipeline/comparison.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace poecal::pipeline {

void prepare_calibration_figures(render::Renderer& renderer, const Model& nominal, const FigureOptions& options) {
  // the nominal, see-through, and a measured marker: every mesh, the triads,
  // the sphere and the overlay's state
  Comparison c;
  c.measured_position = forward_kinematics(nominal, Eigen::VectorXd::Zero(nominal.dof())).p;
  c.measured_orientation = Mat3::Identity();
  render::RenderOptions ro;
  ro.width = options.width;
  ro.height = options.height;
  ro.background = options.background;
  constexpr int kOverlayFrames = 2;  // iso and tool; side-by-side panels are narrower
  renderer.prepare(comparison_scene(nominal, c, Eigen::VectorXd::Zero(nominal.dof()), 1), ro, kOverlayFrames);
}

std::vector<RenderedFigure> render_calibration_figures(const Model& nominal, const Model* actual,
                                                       const Model& calibrated, const Eigen::VectorXd& q,
                                                       double magnify, const FigureOptions& options) {
  Comparison c;
  c.actual = actual;
  c.calibrated = &calibrated;
  c.calibrated_eta = options.calibrated_eta;
  c.measured_position = options.measured_position;
  c.measured_orientation = options.measured_orientation;
  const std::array<const Model*, 2> compared{actual, &calibrated};
  const double k = magnify > 0 ? magnify : suggested_magnification(nominal, compared, q);
  const render::Scene scene = comparison_scene(nominal, c, q, k);
  const std::string caption = comparison_caption(nominal, c, q, k);

  struct Spec {
    const char* name;
    const char* title;
    render::View view;
    render::Layout layout;
  };
  const std::array<Spec, 3> specs{
      {{"robot_overlay_iso", "Nominal, actual and calibrated robot", render::View::iso, render::Layout::overlay},
       {"robot_overlay_tool", "Tool close-up", render::View::tool, render::Layout::overlay},
       {"robot_side_by_side", "Side by side", render::View::iso, render::Layout::side_by_side}}};
  std::optional<render::Renderer> own;
  render::Renderer& renderer = options.renderer ? *options.renderer : own.emplace();
  std::vector<RenderedFigure> figures;
  figures.reserve(specs.size());  // the encoding threads hold references to the images
  // each frame is encoded on another thread while the next one is drawn
  std::vector<std::future<std::string>> pngs;
  for (const Spec& s : specs) {
    if (s.layout == render::Layout::side_by_side && !options.side_by_side) continue;
    render::RenderOptions ro;
    ro.width = options.width;
    ro.height = options.height;
    ro.view = s.view;
    ro.layout = s.layout;
    ro.background = options.background;
    RenderedFigure f;
    f.name = s.name;
    f.title = actual                                                           ? s.title
              : std::string(s.title) == "Nominal, actual and calibrated robot" ? "Nominal and calibrated robot"
                                                                               : s.title;
    f.caption = caption;
    f.magnification = k;
    f.legend = comparison_roles(c);
    f.width = ro.width;
    f.height = ro.height;
    f.image = renderer.render(scene, ro);
    const RenderedFigure& shown = figures.emplace_back(std::move(f));
    // the caption travels with the file (tEXt chunks), as the error field's does
    pngs.push_back(std::async(std::launch::async, [&shown] {
      return image::encode_png(shown.image, {.text = {{"Title", shown.title}, {"Description", shown.caption}}});
    }));
  }
  for (std::size_t i = 0; i < figures.size(); ++i) figures[i].png = pngs[i].get();
  return figures;
}

std::size_t representative_pose(const SetReport& set) { return median_error_pose(set.before.position); }

std::size_t median_error_pose(const std::vector<double>& errors_before) {
  std::vector<std::size_t> order(errors_before.size());
  std::iota(order.begin(), order.end(), 0);
  const auto middle = order.begin() + static_cast<std::ptrdiff_t>(order.size() / 2);
  std::nth_element(order.begin(), middle, order.end(),
                   [&](std::size_t a, std::size_t b) { return errors_before[a] < errors_before[b]; });
  return order.empty() ? 0 : *middle;
}

std::vector<RenderedFigure> render_result_figures(const CalibrationResult& result, const MeasurementSet& shown,
                                                  const SetReport& shown_errors, const Model* actual,
                                                  render::Renderer* renderer) {
  const std::size_t k = representative_pose(shown_errors);
  const Eigen::VectorXd q = shown.joints.col(static_cast<Eigen::Index>(k));
  FigureOptions options;
  options.calibrated_eta = &result.identification.eta;
  options.side_by_side = false;  // a frame less: the overlay already shows all three
  options.renderer = renderer;
  if (!actual) {
    options.measured_position = shown.poses[k].p;
    if (shown.has_orientation()) options.measured_orientation = shown.poses[k].R;
  }
  return render_calibration_figures(result.nominal, actual, result.calibrated, q, 0.0, options);
}

std::future<std::unique_ptr<render::Renderer>> prepare_renderer(Model nominal) {
  return std::async(std::launch::async, [nominal = std::move(nominal)] {
    auto renderer = std::make_unique<render::Renderer>();
    prepare_calibration_figures(*renderer, nominal);
    return renderer;
  });
}

}  // namespace poecal::pipeline
