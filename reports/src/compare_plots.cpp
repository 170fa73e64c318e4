#include "compare_plots.hpp"

#include "theme.hpp"

#include <algorithm>
#include <map>

namespace poecal::reports {

Color method_color(const std::string& method) {
  static const std::map<std::string, Color> colors{
      {"tim", {0.835, 0.369, 0.000}},     // vermillion
      {"mim", {0.902, 0.624, 0.000}},     // orange
      {"ml", {0.000, 0.447, 0.698}},      // blue
      {"robust", {0.000, 0.620, 0.451}},  // bluish green
      {"cm2", {0.337, 0.706, 0.914}},     // sky blue
      {"cm3", {0.800, 0.475, 0.655}},     // reddish purple
      {"cm4", {0.941, 0.894, 0.259}},     // yellow
      {"dh", {0.25, 0.25, 0.25}},         // near black
  };
  const auto it = colors.find(method);
  return it == colors.end() ? theme::kNeutral : it->second;
}

void draw_box(Canvas& canvas, const Axes& axes, double x, double width, const SpreadData& s, const Color& color) {
  const double x0 = axes.px(x - width / 2), x1 = axes.px(x + width / 2), xc = axes.px(x);
  const double cap = (x1 - x0) / 4;
  const LineStyle whisker{theme::kAxis, 0.7, {}};
  canvas.save();
  canvas.clip(axes.plot());
  canvas.line({xc, axes.py(s.min)}, {xc, axes.py(s.q1)}, whisker);
  canvas.line({xc, axes.py(s.q3)}, {xc, axes.py(s.max)}, whisker);
  canvas.line({xc - cap, axes.py(s.min)}, {xc + cap, axes.py(s.min)}, whisker);
  canvas.line({xc - cap, axes.py(s.max)}, {xc + cap, axes.py(s.max)}, whisker);
  const double top = axes.py(s.q3), bottom = axes.py(s.q1);
  const Rect box{x0, top, x1 - x0, std::max(bottom - top, 0.8)};
  canvas.fill_rect(box, {color.r, color.g, color.b, 0.55});
  canvas.stroke_rect(box, {theme::kAxis, 0.7, {}});
  canvas.line({x0, axes.py(s.median)}, {x1, axes.py(s.median)}, {theme::kAxis, 1.6, {}});
  canvas.restore();
}

void draw_band(Canvas& canvas, const Axes& axes, const std::vector<double>& x, const std::vector<double>& lo,
               const std::vector<double>& hi, const Color& color) {
  if (x.empty()) return;
  cairo_t* cr = canvas.cr();
  canvas.save();
  canvas.clip(axes.plot());
  cairo_move_to(cr, axes.px(x[0]), axes.py(hi[0]));
  for (std::size_t i = 1; i < x.size(); ++i) cairo_line_to(cr, axes.px(x[i]), axes.py(hi[i]));
  for (std::size_t i = x.size(); i-- > 0;) cairo_line_to(cr, axes.px(x[i]), axes.py(lo[i]));
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, color.r, color.g, color.b, 0.16);
  cairo_fill(cr);
  canvas.restore();
}

std::vector<Tick> name_ticks(const std::vector<std::string>& names) {
  std::vector<Tick> ticks;
  for (std::size_t i = 0; i < names.size(); ++i) ticks.push_back({static_cast<double>(i), names[i]});
  return ticks;
}

Scale spread_scale(const std::vector<double>& values) {
  std::vector<double> positive;
  for (double v : values)
    if (v > 0) positive.push_back(v);
  if (positive.empty()) return Scale::nice_linear(0, 1);
  const auto [lo, hi] = std::minmax_element(positive.begin(), positive.end());
  constexpr double kLogRatio = 30;
  if (*hi / *lo > kLogRatio) return Scale::nice_log(*lo, *hi);
  return Scale::nice_linear(0, *hi * 1.05);
}

}  // namespace poecal::reports
