#include "poecal/pipeline/label.hpp"

#include "poecal/reports/image_label.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal::pipeline {

namespace {

constexpr double kLongestBar = 0.25;  // of the image width

}  // namespace

ScaleBar scale_bar(const render::Camera& c, int width, int height) {
  // a pinhole: at depth d one metre across the view axis spans f / d pixels
  const double depth = (c.target - c.eye).norm();
  const double focal_px = 0.5 * height / std::tan(0.5 * c.fov_y);
  const double px_per_m = focal_px / depth;
  const double longest = kLongestBar * width / px_per_m;
  double length = std::pow(10.0, std::floor(std::log10(longest)));
  for (const double m : {5.0, 2.0})
    if (m * length <= longest) {
      length *= m;
      break;
    }
  ScaleBar bar;
  bar.metres = length;
  bar.pixels = length * px_per_m;
  bar.text = length < 1 ? fmt::format("{:g} mm", std::round(length * 1e6) / 1e3) : fmt::format("{:g} m", length);
  return bar;
}

render::Image label_render(const render::Image& image, const std::string& title, const std::string& magnification,
                           const ScaleBar& bar) {
  reports::ImageLabel label;
  label.title = title;
  label.magnification = magnification;
  label.scale_bar_px = bar.pixels;
  label.scale_bar_text = bar.text;
  return reports::burn_label(image, label);
}

}  // namespace poecal::pipeline
