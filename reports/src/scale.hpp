// Data-to-axis mappings with readable ticks: linear scales on "nice" numbers
// (1, 2, 5 times a power of ten, Heckbert's rule) and log scales on decades.
#pragma once

#include <string>
#include <vector>

namespace poecal::reports {

struct Tick {
  double value = 0;
  std::string label;  // pango markup; empty: an unlabelled (minor) tick
};

class Scale {
 public:
  enum class Kind { linear, log };

  static Scale linear(double lo, double hi);
  static Scale log(double lo, double hi);
  /// Linear, widened to nice tick values around [min, max] (and 0 if asked).
  static Scale nice_linear(double min, double max, bool include_zero = true, int target_ticks = 5);
  /// Log, widened to whole decades around [min, max] (both > 0).
  static Scale nice_log(double min, double max);
  /// Log when the positive values span more than `log_ratio`, else linear from 0.
  static Scale for_values(const std::vector<double>& values, double log_ratio = 30);

  /// Where v lies between lo (0) and hi (1); log scales clamp v > 0 to lo.
  double fraction(double v) const;
  std::vector<Tick> ticks() const;

  Kind kind() const { return kind_; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  Scale(Kind kind, double lo, double hi, double step) : kind_(kind), lo_(lo), hi_(hi), step_(step) {}
  Kind kind_;
  double lo_, hi_, step_;
};

/// "0.01", "1", "100", or 10<sup>k</sup> beyond three decades from 1.
std::string decade_label(int exponent);

/// Ticks for categories 1..n at x = 0..n-1, labelled every k-th (k = 1, 2, 5,
/// 10, ...) so that labels `label_width` wide never touch within `axis_width`.
std::vector<Tick> category_ticks(int n, double axis_width, double label_width);

}  // namespace poecal::reports
