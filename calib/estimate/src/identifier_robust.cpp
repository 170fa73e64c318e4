// The robust method's iteration: Huber weights from ML's residual blocks,
// then damped Gauss-Newton steps of the cost they weight (IRLS).
#include "identifier.hpp"

#include "robust_weights.hpp"

#include <algorithm>

namespace poecal::detail {

/// Robust: Huber's weights from the current pass's residual blocks, and with
/// `rescale` the scale of each unit group: robust (MAD of the blocks) unless given.
void Identifier::reweight(bool rescale) {
  const std::array<int, 2> d = detail::block_rows(rows_of(Method::robust));
  const auto equations = static_cast<double>((d[0] + d[1]) * static_cast<int>(data_.size()));
  const double redundancy = std::sqrt(equations / std::max(1.0, equations - static_cast<double>(active_.size())));
  std::array<double, 2> scale{sigma_[0], sigma_[1]};
  for (int g = 0; g < 2 && rescale; ++g) {
    if (d[static_cast<std::size_t>(g)] == 0) continue;
    scale[static_cast<std::size_t>(g)] = options_.sigma
                                             ? (g == 0 ? options_.sigma->position : options_.sigma->orientation)
                                             : detail::robust_scale(current_.squares, g, d[static_cast<std::size_t>(g)],
                                                                    redundancy, kSigmaFloor, scratch_);
  }
  detail::huber_weights(current_.squares, d, scale, weights_);
  sigma_ = {scale[0], scale[1]};
}

/// One IRLS update: the weights at eta, then a damped Gauss-Newton step of the
/// cost they weight. The scale follows the residuals for the first steps only:
/// a median jumps between blocks, and with it frozen the IRLS converges.
bool Identifier::robust_step() {
  constexpr int kScaleSteps = 5;
  reweight(robust_steps_++ < kScaleSteps);
  run_pass(eta_, current_);
  std::vector<const StackedQr*> qr{&current_.acc[0].qr()};
  std::vector<std::size_t> groups{0};
  if (current_.acc.size() > 1) qr.push_back(&current_.acc[1].qr()), groups.push_back(1);
  const std::vector<double> sigma(sigma_.begin(), sigma_.begin() + static_cast<std::ptrdiff_t>(qr.size()));
  return descend_in(groups, sigma, solve_groups(qr, sigma, options_.rank_tolerance, false));
}

RobustWeights Identifier::robust_weights() const {
  RobustWeights r;
  r.threshold = detail::huber_threshold(detail::block_rows(rows_of(Method::robust))[0]);
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const double w = std::min(weights_[k][0], weights_[k][1]);
    if (w < 1) r.downweighted.push_back({k + 1, k < data_.lines.size() ? data_.lines[k] : 0, w});
  }
  std::stable_sort(r.downweighted.begin(), r.downweighted.end(), [](auto& a, auto& b) { return a.weight < b.weight; });
  return r;
}

}  // namespace poecal::detail
