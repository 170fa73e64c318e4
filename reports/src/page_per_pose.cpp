// Pages 3 and 4: the error of every pose before and after calibration, for
// the calibration and the verification set (the paper's Figs. 7, 9, 10, 13).
#include "figures.hpp"
#include "plots.hpp"
#include "theme.hpp"

#include <fmt/format.h>

namespace poecal::reports {

namespace {

constexpr double kPerPosePanelHeight = 270;
/// With a rigidity panel (smr3 and points data) the three share the height.
constexpr double kRigidPanelHeight = 176;

struct PerPosePanel {
  std::string title, axis_title;
  std::vector<double> before, after;  // display units
  double rms_before, rms_after;
};

void draw_per_pose_panel(Canvas& canvas, const Rect& panel, const PerPosePanel& p) {
  draw_panel_title(canvas, panel, p.title);
  const Rect plot = plot_area(panel);
  const int n = static_cast<int>(p.before.size());
  const TextStyle tick{.size = theme::kTickFont};
  const double label_width = canvas.measure(fmt::format("{}", n), tick).w + 6;
  std::vector<double> all = p.before;
  all.insert(all.end(), p.after.begin(), p.after.end());
  const Axes axes(plot, {Scale::linear(-0.5, n - 0.5), "pose", category_ticks(n, plot.w, label_width), false},
                  {Scale::for_values(all), p.axis_title, std::nullopt, true});
  axes.draw_grid(canvas);
  draw_grouped_bars(canvas, axes, {{"before", theme::kBefore, p.before}, {"after", theme::kAfter, p.after}});
  const LineStyle rms_before{theme::kBefore, 0.9, {4, 2}}, rms_after{theme::kAfter, 0.9, {4, 2}};
  draw_hline(canvas, axes, p.rms_before, rms_before);
  draw_hline(canvas, axes, p.rms_after, rms_after);
  axes.draw_frame(canvas);
  draw_legend(canvas, plot, Corner::above,
              {{"before calibration", {theme::kBefore, 1, {}}, Marker::none, true},
               {"after calibration", {theme::kAfter, 1, {}}, Marker::none, true},
               {"RMS before", rms_before},
               {"RMS after", rms_after}});
}

/// The rigidity residual of every pose, the bad poses in the "before" colour
/// above the dashed threshold.
void draw_rigidity_panel(Canvas& canvas, const Rect& panel, const SetResult& set) {
  draw_panel_title(canvas, panel, "(c) Rigidity residual");
  const Rect plot = plot_area(panel);
  const int n = static_cast<int>(set.rigidity_m().size());
  const TextStyle tick{.size = theme::kTickFont};
  const double label_width = canvas.measure(fmt::format("{}", n), tick).w + 6;
  const std::vector<double> all = scaled(set.rigidity_m(), kToMilli);
  std::vector<double> bad(all.size(), 0.0), range = all;
  for (const BadPose& b : set.bad_poses())
    if (b.index >= 0 && b.index < n) bad[static_cast<std::size_t>(b.index)] = all[static_cast<std::size_t>(b.index)];
  const double threshold = set.rigidity_threshold_m() * kToMilli;
  range.push_back(threshold);
  const Axes axes(plot, {Scale::linear(-0.5, n - 0.5), "pose", category_ticks(n, plot.w, label_width), false},
                  {Scale::for_values(range), "rigidity residual (mm)", std::nullopt, true});
  axes.draw_grid(canvas);
  draw_grouped_bars(canvas, axes, {{"rigidity", theme::kNeutral, all}});
  draw_grouped_bars(canvas, axes, {{"bad pose", theme::kBefore, bad}});
  const LineStyle limit{theme::kBefore, 0.9, {4, 2}};
  draw_hline(canvas, axes, threshold, limit);
  axes.draw_frame(canvas);
  draw_legend(canvas, plot, Corner::above,
              {{"rigidity residual", {theme::kNeutral, 1, {}}, Marker::none, true},
               {fmt::format("bad pose ({})", set.bad_poses().size()), {theme::kBefore, 1, {}}, Marker::none, true},
               {"bad-pose threshold", limit}});
}

/// "Bad poses (rigidity residual above ...): line 12 (pose 11, 2.31 mm), ...".
std::string bad_pose_text(const SetResult& set) {
  if (set.rigidity_m().empty()) return "";
  std::string s = fmt::format(" (c): the rigidity residual of each pose (the RMS distance of its points from the "
                              "body's shape); a pose is bad above {:.4f} mm (the largest of "
                              "3x the median, the median + 5 sigma (1.4826 MAD) and 10 \u00b5m): ",
                              set.rigidity_threshold_m() * kToMilli);
  if (set.bad_poses().empty()) return s + "none.";
  for (std::size_t i = 0; i < set.bad_poses().size(); ++i)
    s += fmt::format("{}line {} (pose {}, {:.4f} mm)", i ? ", " : "", set.bad_poses()[i].line,
                     set.bad_poses()[i].index + 1, set.bad_poses()[i].rigidity_m * kToMilli);
  return s + ".";
}

}  // namespace

Figure per_pose_figure(const ResultRecord& r, bool verification) {
  const SetResult* set = verification ? (r.verification ? &*r.verification : nullptr) : &r.calibration;
  const std::string which = verification ? "verification" : "calibration";
  Figure f{"per_pose_" + which, "Per-pose errors, " + which + " set", "", 2 * kPerPosePanelHeight + 10, {},
           set != nullptr};
  f.caption = fmt::format("Error of each pose of the {} set before (nominal model) and after calibration; dashed "
                          "lines: the RMS over the set.{}",
                          which, verification ? " These poses were not used to identify the parameters." : "");
  const bool rigid = set != nullptr && !set->rigidity_m().empty();
  if (rigid) f.caption += bad_pose_text(*set);
  f.draw = [set, rigid](Canvas& canvas) {
    const double h = rigid ? kRigidPanelHeight : kPerPosePanelHeight;
    const Rect top = panel_rect(0, h), bottom = panel_rect(h + 10, h);
    if (rigid) draw_rigidity_panel(canvas, panel_rect(2 * h + 20, h), *set);
    if (set == nullptr) {
      draw_note(canvas, plot_area(top), "No verification set was given (calibrate --verification CSV).");
      return;
    }
    draw_per_pose_panel(canvas, top,
                        {"(a) Position", "position error (mm)", scaled(set->per_pose_before.position_m, kToMilli),
                         scaled(set->per_pose_after.position_m, kToMilli), set->before.position_m.rms * kToMilli,
                         set->after.position_m.rms * kToMilli});
    if (set->has_orientation() && !set->per_pose_before.orientation_rad.empty())
      draw_per_pose_panel(canvas, bottom,
                          {"(b) Orientation", "orientation error (mrad)",
                           scaled(set->per_pose_before.orientation_rad, kToMilli),
                           scaled(set->per_pose_after.orientation_rad, kToMilli),
                           set->before.orientation_rad->rms * kToMilli, set->after.orientation_rad->rms * kToMilli});
    else draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
  };
  return f;
}

}  // namespace poecal::reports
