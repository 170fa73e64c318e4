#include "poecal/estimate/outliers.hpp"

#include "robust_weights.hpp"

#include <algorithm>
#include <cmath>

namespace poecal {

namespace {

/// sqrt(median(e^2) / median of chi-square(3)): the noise sigma per component
/// that the typical pose's error implies.
double robust_scale(std::vector<double> e) {
  if (e.empty()) return kOutlierScaleFloor;
  for (double& v : e) v *= v;
  return std::max(kOutlierScaleFloor, std::sqrt(detail::median_in_place(e) / detail::chi_square_median(3)));
}

}  // namespace

double outlier_weight() { return detail::huber_weight(kOutlierScales, detail::huber_threshold(3)); }

std::vector<Outlier> find_outliers(const PoseErrors& errors, const std::vector<std::size_t>& lines) {
  const double sp = robust_scale(errors.position);
  const double so = robust_scale(errors.orientation);
  const double c = detail::huber_threshold(3);
  std::vector<Outlier> out;
  for (std::size_t k = 0; k < errors.position.size(); ++k) {
    Outlier o;
    o.index = k;
    o.line = k < lines.size() ? lines[k] : 0;
    o.position = errors.position[k];
    o.orientation = k < errors.orientation.size() ? errors.orientation[k] : 0.0;
    o.scales = std::max(o.position / sp, o.orientation / so);
    o.weight = detail::huber_weight(o.scales, c);
    if (o.scales > kOutlierScales) out.push_back(o);
  }
  std::stable_sort(out.begin(), out.end(), [](const Outlier& a, const Outlier& b) { return a.scales > b.scales; });
  return out;
}

}  // namespace poecal
