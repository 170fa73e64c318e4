#include "scale.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poecal::reports {

namespace {

/// Heckbert's nice number: 1, 2, 5 or 10 times a power of ten near x.
double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, exponent);
  double nf;
  if (round) nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  else nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nf * std::pow(10.0, exponent);
}

std::string linear_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);
  if (s.front() == '-') s = "\u2212" + s.substr(1);  // a typographic minus
  return s;
}

}  // namespace

std::string decade_label(int k) {
  if (k >= 0 && k <= 3) return fmt::format("{:.0f}", std::pow(10.0, k));
  if (k < 0 && k >= -3) return fmt::format("{:.{}f}", std::pow(10.0, k), -k);
  return fmt::format("10<sup>{}{}</sup>", k < 0 ? "\u2212" : "", std::abs(k));
}

Scale Scale::linear(double lo, double hi) { return {Kind::linear, lo, hi, nice_number((hi - lo) / 5, true)}; }

Scale Scale::log(double lo, double hi) { return {Kind::log, lo, hi, 1}; }

Scale Scale::nice_linear(double min, double max, bool include_zero, int target_ticks) {
  if (include_zero) min = std::min(min, 0.0), max = std::max(max, 0.0);
  if (!(max > min)) max = min + (min == 0 ? 1 : std::abs(min));
  const double step = nice_number(nice_number(max - min, false) / (target_ticks - 1), true);
  return {Kind::linear, std::floor(min / step + 1e-9) * step, std::ceil(max / step - 1e-9) * step, step};
}

Scale Scale::nice_log(double min, double max) {
  if (!(min > 0)) min = max > 0 ? max / 10 : 1;
  if (!(max > min)) max = min * 10;
  double lo = std::floor(std::log10(min) + 1e-9), hi = std::ceil(std::log10(max) - 1e-9);
  if (hi <= lo) hi = lo + 1;
  return {Kind::log, std::pow(10.0, lo), std::pow(10.0, hi), 1};
}

Scale Scale::for_values(const std::vector<double>& values, double log_ratio) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double v : values)
    if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi > 0 && hi / lo > log_ratio) return nice_log(lo, hi);
  return nice_linear(0, hi > 0 ? hi : 1);
}

double Scale::fraction(double v) const {
  if (kind_ == Kind::linear) return (v - lo_) / (hi_ - lo_);
  if (!(v > 0)) return 0;
  return (std::log10(v) - std::log10(lo_)) / (std::log10(hi_) - std::log10(lo_));
}

std::vector<Tick> Scale::ticks() const {
  std::vector<Tick> ticks;
  if (kind_ == Kind::linear) {
    const long n = std::lround((hi_ - lo_) / step_);
    for (long i = 0; i <= n; ++i) {
      const double v = lo_ + static_cast<double>(i) * step_;
      if (v >= lo_ - step_ * 1e-6 && v <= hi_ + step_ * 1e-6) ticks.push_back({v, linear_label(v, step_)});
    }
    return ticks;
  }
  const int k0 = static_cast<int>(std::lround(std::log10(lo_))), k1 = static_cast<int>(std::lround(std::log10(hi_)));
  const int every = (k1 - k0) > 8 ? 2 : 1;  // wide ranges (singular values): every other decade
  for (int k = k0; k <= k1; ++k) {
    ticks.push_back({std::pow(10.0, k), (k - k0) % every == 0 ? decade_label(k) : ""});
    if (k < k1 && k1 - k0 <= 4)
      for (int m = 2; m <= 9; ++m) ticks.push_back({m * std::pow(10.0, k), ""});
  }
  return ticks;
}

std::vector<Tick> category_ticks(int n, double axis_width, double label_width) {
  const double per_category = axis_width / std::max(n, 1);
  int step = 1;
  for (int base = 1; step * per_category < label_width; base *= 10) {
    for (int m : {1, 2, 5}) {
      step = m * base;
      if (step * per_category >= label_width) break;
    }
  }
  std::vector<Tick> ticks;
  const bool minor = per_category >= 3;  // a tick per bar group only where they stay apart
  for (int i = 0; i < n; ++i) {
    const bool labelled = step == 1 || (i + 1) % step == 0 || (i == 0 && step * per_category >= 2 * label_width);
    if (labelled) ticks.push_back({static_cast<double>(i), fmt::format("{}", i + 1)});
    else if (minor) ticks.push_back({static_cast<double>(i), ""});
  }
  return ticks;
}

}  // namespace poecal::reports
