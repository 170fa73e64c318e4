#include "robust_weights.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poecal::detail {

double chi_square_median(int d) {
  switch (d) {  // from the closed-form CDF of odd d (tests/estimate/test_robust.cpp checks them)
    case 1: return 0.4549364231195728;
    case 3: return 2.365973884375338;
    case 9: return 8.342832692252953;
    default: throw std::logic_error("chi_square_median: no constant for this block size");
  }
}

double huber_threshold(int d) {
  switch (d) {  // 95% efficiency of the radial Huber estimate (tests/estimate/test_robust.cpp integrates it)
    case 1: return 1.345;
    case 3: return 1.628;
    case 9: return 1.759;
    default: throw std::logic_error("huber_threshold: no constant for this block size");
  }
}

double huber_weight(double u, double k) { return u <= k ? 1.0 : k / u; }

std::array<int, 2> block_rows(Rows rows) {
  switch (rows) {
    case Rows::split: return {3, 3};
    case Rows::position: return {3, 0};
    case Rows::smr_points: return {9, 0};
    default: return {0, 0};  // not the rows of ML
  }
}

double median_in_place(std::vector<double>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  const double upper = *mid;
  return values.size() % 2 == 0 ? 0.5 * (upper + *std::max_element(values.begin(), mid)) : upper;
}

double robust_scale(const PerBlock& squares, int group, int d, double redundancy, double floor,
                    std::vector<double>& scratch) {
  scratch.resize(squares.size());
  for (std::size_t k = 0; k < squares.size(); ++k) scratch[k] = squares[k][static_cast<std::size_t>(group)];
  if (scratch.empty()) return floor;
  return std::max(floor, redundancy * std::sqrt(median_in_place(scratch) / chi_square_median(d)));
}

void huber_weights(const PerBlock& squares, const std::array<int, 2>& d, const std::array<double, 2>& scale,
                   PerBlock& weights) {
  weights.resize(squares.size());
  for (std::size_t k = 0; k < squares.size(); ++k)
    for (std::size_t g = 0; g < 2; ++g)
      weights[k][g] = d[g] == 0 ? 1.0 : huber_weight(std::sqrt(squares[k][g]) / scale[g], huber_threshold(d[g]));
}

}  // namespace poecal::detail
