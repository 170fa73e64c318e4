// Page 2: position and orientation RMS over the calibration set after each
// update of the parameters (the paper's Figs. 6, 8, 12).
#include "figures.hpp"
#include "plots.hpp"
#include "theme.hpp"

namespace poecal::reports {

namespace {

constexpr double kConvergencePanelHeight = 260;

void draw_rms_panel(Canvas& canvas, const Rect& panel, const std::string& title, const std::string& axis_title,
                    const std::vector<double>& x, const std::vector<double>& y) {
  draw_panel_title(canvas, panel, title);
  const int last = x.empty() ? 1 : static_cast<int>(x.back());
  const Axes axes(plot_area(panel),
                  {Scale::linear(-0.3, last + 0.3), "iteration (0: nominal model)", integer_ticks(0, last), false},
                  {Scale::for_values(y, 10), axis_title, std::nullopt, true});
  axes.draw_grid(canvas);
  draw_line_series(canvas, axes, {x, y, {theme::kAfter, 1.2, {}}, Marker::circle, 4.5});
  axes.draw_frame(canvas);
}

}  // namespace

Figure convergence_figure(const ResultRecord& r) {
  Figure f{"convergence", "Convergence", "", 2 * kConvergencePanelHeight + 10, {}, !r.iterations.empty()};
  f.caption = "RMS of the calibration set's position and orientation errors after each update of the minimal "
              "parameters; iteration 0 is the nominal model.";
  f.draw = [&r](Canvas& canvas) {
    std::vector<double> x, position, orientation;
    for (const IterationRecord& it : r.iterations) {
      x.push_back(it.index);
      position.push_back(it.position_rms_m * kToMilli);
      if (it.orientation_rms_rad) orientation.push_back(*it.orientation_rms_rad * kToMilli);
    }
    const Rect top = panel_rect(0, kConvergencePanelHeight),
               bottom = panel_rect(kConvergencePanelHeight + 10, kConvergencePanelHeight);
    if (x.empty()) {
      draw_note(canvas, plot_area(top), "No iterations were recorded.");
      return;
    }
    draw_rms_panel(canvas, top, "(a) Position", "position RMS (mm)", x, position);
    if (orientation.size() == x.size())
      draw_rms_panel(canvas, bottom, "(b) Orientation", "orientation RMS (mrad)", x, orientation);
    else draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
  };
  return f;
}

}  // namespace poecal::reports
