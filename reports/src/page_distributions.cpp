// Page 5: the distribution of the errors before and after calibration, as
// empirical CDFs (a log axis keeps both visible: they differ by 100x).
#include "figures.hpp"
#include "plots.hpp"
#include "theme.hpp"

namespace poecal::reports {

namespace {

constexpr double kDistributionPanelHeight = 270;

using Member = std::vector<double> PoseErrors::*;

void draw_cdf_panel(Canvas& canvas, const Rect& panel, const ResultRecord& r, Member member, const std::string& title,
                    const std::string& axis_title) {
  draw_panel_title(canvas, panel, title);
  std::vector<const SetResult*> sets{&r.calibration};
  if (r.verification) sets.push_back(&*r.verification);
  std::vector<double> all;
  for (const SetResult* s : sets)
    for (const PoseErrors* e : {&s->per_pose_before, &s->per_pose_after})
      for (double v : e->*member) all.push_back(v * kToMilli);
  const Rect plot = plot_area(panel);
  const Axes axes(plot, {Scale::for_values(all), axis_title, std::nullopt, true},
                  {Scale::nice_linear(0, 1), "fraction of poses", std::nullopt, true});
  axes.draw_grid(canvas);
  std::vector<LegendEntry> legend;
  for (const SetResult* s : sets) {
    const bool verification = s != &r.calibration;
    const std::vector<double> dash = verification ? std::vector<double>{4, 2} : std::vector<double>{};
    const LineStyle before{theme::kBefore, 1.3, dash}, after{theme::kAfter, 1.3, dash};
    draw_ecdf(canvas, axes, scaled(s->per_pose_before.*member, kToMilli), before);
    draw_ecdf(canvas, axes, scaled(s->per_pose_after.*member, kToMilli), after);
    const std::string name = verification ? "verification" : "calibration";
    legend.push_back({name + ", before", before});
    legend.push_back({name + ", after", after});
  }
  axes.draw_frame(canvas);
  draw_legend(canvas, plot, Corner::top_left, legend);  // CDFs leave the top left empty
}

}  // namespace

Figure distributions_figure(const ResultRecord& r) {
  Figure f{"distributions", "Error distributions", "", 2 * kDistributionPanelHeight + 10, {}, true};
  f.caption = "Empirical cumulative distribution of the pose errors before and after calibration: the fraction of "
              "poses whose error is at most the value on the horizontal axis.";
  f.draw = [&r](Canvas& canvas) {
    const Rect top = panel_rect(0, kDistributionPanelHeight),
               bottom = panel_rect(kDistributionPanelHeight + 10, kDistributionPanelHeight);
    draw_cdf_panel(canvas, top, r, &PoseErrors::position_m, "(a) Position", "position error (mm)");
    if (r.calibration.has_orientation() && !r.calibration.per_pose_before.orientation_rad.empty())
      draw_cdf_panel(canvas, bottom, r, &PoseErrors::orientation_rad, "(b) Orientation", "orientation error (mrad)");
    else draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
  };
  return f;
}

}  // namespace poecal::reports
