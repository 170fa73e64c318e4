#include "figures.hpp"

#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal::reports {

std::vector<Figure> report_figures(const ResultData& r, const std::vector<ReportImage>& images) {
  return {summary_figure(r, images),   convergence_figure(r),   per_pose_figure(r, false),
          per_pose_figure(r, true),    distributions_figure(r), parameters_figure(r),
          identifiability_figure(r),   renders_figure(images)};
}

std::vector<double> scaled(const std::vector<double>& values, double factor) {
  std::vector<double> out(values.size());
  std::transform(values.begin(), values.end(), out.begin(), [factor](double v) { return v * factor; });
  return out;
}

Rect panel_rect(double top, double height) { return {0, top, theme::kFigureWidth, height}; }

void draw_panel_title(Canvas& canvas, const Rect& panel, const std::string& text) {
  const TextStyle style{.size = theme::kPanelTitleFont, .bold = true, .color = theme::kText};
  canvas.text({panel.x + 50, panel.y + 3}, text, style);
}

std::vector<Tick> integer_ticks(int first, int last, int offset_label) {
  const int span = std::max(1, last - first);
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}) {
    step = s;
    if (span / s <= 10) break;
  }
  std::vector<Tick> ticks;
  for (int i = first; i <= last; ++i)
    if ((i + offset_label) % step == 0 || step == 1) ticks.push_back({double(i), fmt::format("{}", i + offset_label)});
  return ticks;
}

}  // namespace poecal::reports
