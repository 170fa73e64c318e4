#include "calibration_figures.hpp"

#include <algorithm>
#include <numeric>

namespace poecal::app {

std::size_t representative_pose(const SetReport& set) {
  std::vector<std::size_t> order(set.before.position.size());
  std::iota(order.begin(), order.end(), 0);
  const auto middle = order.begin() + static_cast<std::ptrdiff_t>(order.size() / 2);
  std::nth_element(order.begin(), middle, order.end(),
                   [&](std::size_t a, std::size_t b) { return set.before.position[a] < set.before.position[b]; });
  return order.empty() ? 0 : *middle;
}

std::vector<render::RenderedFigure> render_result_figures(const CalibrationResult& result, const MeasurementSet& shown,
                                                          const SetReport& shown_errors, const Model* actual,
                                                          render::Renderer* renderer) {
  const std::size_t k = representative_pose(shown_errors);
  const Eigen::VectorXd q = shown.joints.col(static_cast<Eigen::Index>(k));
  render::FigureOptions options;
  options.calibrated_eta = &result.identification.eta;
  options.side_by_side = false;  // a frame less: the overlay already shows all three
  options.renderer = renderer;
  if (!actual) {
    options.measured_position = shown.poses[k].p;
    if (shown.has_orientation()) options.measured_orientation = shown.poses[k].R;
  }
  return render::render_calibration_figures(result.nominal, actual, result.calibrated, q, 0.0, options);
}

std::future<std::unique_ptr<render::Renderer>> prepare_renderer(Model nominal) {
  return std::async(std::launch::async, [nominal = std::move(nominal)] {
    auto renderer = std::make_unique<render::Renderer>();
    render::prepare_calibration_figures(*renderer, nominal);
    return renderer;
  });
}

}  // namespace poecal::app
