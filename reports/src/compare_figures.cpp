// The comparison's figures: convergence (Fig. 8 of the paper), verification
// errors (Figs. 9-10), the ratio to the statistical floor, and the cost.
#include "compare_figures.hpp"

#include "compare_plots.hpp"
#include "plots.hpp"
#include "theme.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace poecal::reports {

namespace {

constexpr double kComparePanelHeight = 265;
constexpr double kBoxWidth = 0.55;

using SpreadOf = std::function<std::optional<SpreadData>(const MethodData&)>;

void add_range(std::vector<double>& values, const SpreadData& s) {
  values.push_back(s.min);
  values.push_back(s.max);
}

/// The iterations the convergence figure shows: up to the largest upper
/// quartile of the methods' iteration counts (a few slow trials would
/// otherwise stretch the axis with flat lines).
int shown_iterations(const CompareData& c) {
  double last = 1;
  for (const MethodData& m : c.methods) last = std::max(last, std::ceil(m.iterations.q3));
  return static_cast<int>(last);
}

/// Methods whose median histories agree to 1% at every shown iteration
/// draw one line, labelled "tim = cm2 = ...": the baselines reach TIM's minimum.
struct LineGroup {
  const MethodData* first;
  std::string label;
};

bool same_history(const std::vector<SpreadData>& a, const std::vector<SpreadData>& b, int last) {
  constexpr double kSame = 1e-2;  // a line width at the panel's scale
  for (int k = 0; k <= last; ++k) {
    const auto at = [k](const std::vector<SpreadData>& h) { return h[std::min<std::size_t>(k, h.size() - 1)].median; };
    if (a.empty() || b.empty() || std::abs(at(a) - at(b)) > kSame * std::abs(at(a))) return false;
  }
  return true;
}

std::vector<LineGroup> line_groups(const CompareData& c, int last) {
  std::vector<LineGroup> groups;
  for (const MethodData& m : c.methods) {
    if (m.convergence_position.empty()) continue;  // failed in every trial
    const auto same = [&](const LineGroup& g) {
      return same_history(g.first->convergence_position, m.convergence_position, last) &&
             (!c.has_orientation() || same_history(g.first->convergence_orientation, m.convergence_orientation, last));
    };
    const auto g = std::find_if(groups.begin(), groups.end(), same);
    if (g == groups.end()) groups.push_back({&m, m.name});
    else g->label += " = " + m.name;
  }
  return groups;
}

/// One line per group of methods: the median over the trials after each
/// iteration, its quartiles as a band.
void draw_convergence_panel(Canvas& canvas, const Rect& panel, const CompareData& c, bool orientation,
                            const std::string& title, const std::string& axis_title) {
  draw_panel_title(canvas, panel, title);
  const int last = shown_iterations(c);
  const std::vector<LineGroup> groups = line_groups(c, last);
  const auto history_of = [orientation](const MethodData& m) -> const std::vector<SpreadData>& {
    return orientation ? m.convergence_orientation : m.convergence_position;
  };
  if (groups.empty()) return draw_note(canvas, plot_area(panel), "Every method failed in every trial.");
  std::vector<double> all;
  for (const LineGroup& g : groups)
    for (const SpreadData& s : history_of(*g.first)) all.insert(all.end(), {s.q1 * kToMilli, s.q3 * kToMilli});
  const auto [lo, hi] = std::minmax_element(all.begin(), all.end());
  constexpr double kLogRatio = 10;
  const Scale y = *hi / *lo > kLogRatio ? Scale::nice_log(*lo, *hi) : Scale::nice_linear(*lo, *hi, false);
  const Axes axes(plot_area(panel),
                  {Scale::linear(-0.3, last + 0.3), "iteration (0: nominal model)", integer_ticks(0, last), false},
                  {y, axis_title, std::nullopt, true});
  axes.draw_grid(canvas);
  std::vector<LegendEntry> legend;
  for (const LineGroup& g : groups) {
    const std::vector<SpreadData>& history = history_of(*g.first);
    std::vector<double> x, q1, median, q3;
    for (int k = 0; k <= last; ++k) {
      const SpreadData& s = history[std::min<std::size_t>(static_cast<std::size_t>(k), history.size() - 1)];
      x.push_back(k);
      q1.push_back(s.q1 * kToMilli);
      median.push_back(s.median * kToMilli);
      q3.push_back(s.q3 * kToMilli);
    }
    const Color color = method_color(g.first->name);
    draw_band(canvas, axes, x, q1, q3, color);
    draw_line_series(canvas, axes, {x, median, {color, 1.3, {}}, Marker::circle, 3.5});
    legend.push_back({g.label, {color, 1.3, {}}, Marker::circle});
  }
  axes.draw_frame(canvas);
  if (!orientation) draw_legend(canvas, axes.plot(), Corner::top_right, legend);
}

/// Box plots per category; `reference` is drawn as a dashed line with its label.
struct BoxPanel {
  std::vector<std::string> names;
  std::vector<SpreadData> boxes;
  std::vector<Color> colors;
  std::optional<double> reference;
  std::string reference_label;
  bool from_zero = false;  // a linear scale from zero (counts)
};

void draw_box_panel(Canvas& canvas, const Rect& panel, const BoxPanel& p, const std::string& title,
                    const std::string& axis_title) {
  draw_panel_title(canvas, panel, title);
  std::vector<double> values;
  for (const SpreadData& s : p.boxes) add_range(values, s);
  if (p.reference) values.push_back(*p.reference);
  const double top = values.empty() ? 1 : *std::max_element(values.begin(), values.end());
  const Scale y = p.from_zero ? Scale::nice_linear(0, std::max(top, 1.0) * 1.05) : spread_scale(values);
  const double n = static_cast<double>(p.names.size());
  const Axes axes(plot_area(panel), {Scale::linear(-0.6, n - 0.4), "", name_ticks(p.names), false},
                  {y, axis_title, std::nullopt, true});
  axes.draw_grid(canvas);
  for (std::size_t i = 0; i < p.boxes.size(); ++i)
    draw_box(canvas, axes, static_cast<double>(i), kBoxWidth, p.boxes[i], p.colors[i]);
  if (p.reference) {
    const LineStyle dashed{theme::kAxis, 0.9, {4, 2.5}};
    draw_hline(canvas, axes, *p.reference, dashed);
    draw_legend(canvas, axes.plot(), Corner::above, {{p.reference_label, dashed}});
  }
  axes.draw_frame(canvas);
}

/// The methods' spreads of one quantity, with the nominal model's first when given.
BoxPanel method_boxes(const CompareData& c, const SpreadOf& of, const std::optional<SpreadData>& nominal) {
  BoxPanel p;
  if (nominal) {
    p.names.push_back("nominal");
    p.boxes.push_back(*nominal);
    p.colors.push_back(theme::kUnidentified);
  }
  for (const MethodData& m : c.methods)
    if (const std::optional<SpreadData> s = of(m); s && s->count > 0) {
      p.names.push_back(m.name);
      p.boxes.push_back(*s);
      p.colors.push_back(method_color(m.name));
    }
  return p;
}

SpreadData scaled_spread(SpreadData s, double f) {
  for (double* v : {&s.min, &s.q1, &s.median, &s.q3, &s.max, &s.mean}) *v *= f;
  return s;
}

std::optional<SpreadData> scaled_spread(const std::optional<SpreadData>& s, double f) {
  return s ? std::optional(scaled_spread(*s, f)) : std::nullopt;
}

}  // namespace

Figure compare_convergence_figure(const CompareData& c) {
  Figure f{"convergence", "Convergence", "", 2 * kComparePanelHeight + 10, {}, !c.methods.empty()};
  f.caption =
      fmt::format("RMS of the calibration set's errors after each update of the parameters: median over the "
                  "{} trials (line) and quartiles (band), up to the largest upper quartile of the iteration counts; "
                  "a trial that stopped earlier keeps its last value. Methods whose medians agree to 1% share "
                  "a line (\"tim = cm2\"). Iteration 0 is the nominal model (the paper's Fig. 8).",
                  c.trials);
  f.draw = [&c](Canvas& canvas) {
    const Rect top = panel_rect(0, kComparePanelHeight),
               bottom = panel_rect(kComparePanelHeight + 10, kComparePanelHeight);
    if (c.methods.empty()) return draw_note(canvas, plot_area(top), "No method was run.");
    draw_convergence_panel(canvas, top, c, false, "(a) Position", "position RMS (mm)");
    if (c.has_orientation())
      draw_convergence_panel(canvas, bottom, c, true, "(b) Orientation", "orientation RMS (mrad)");
    else draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
  };
  return f;
}

Figure compare_errors_figure(const CompareData& c) {
  Figure f{"verification", "Verification errors", "", 2 * kComparePanelHeight + 10, {}, !c.methods.empty()};
  f.caption = fmt::format(
      "RMS error over the {} noise-free verification poses of each trial, after calibration with each method and "
      "with the nominal model: box from the lower to the upper quartile over the {} trials, bar at the median, "
      "whiskers to the extremes (the paper's Figs. 9-10). Dashed: the median statistical floor.",
      c.verification_poses, c.trials);
  f.draw = [&c](Canvas& canvas) {
    const Rect top = panel_rect(0, kComparePanelHeight),
               bottom = panel_rect(kComparePanelHeight + 10, kComparePanelHeight);
    BoxPanel p = method_boxes(
        c, [](const MethodData& m) { return scaled_spread(m.position_rms, kToMilli); },
        scaled_spread(c.before_position, kToMilli));
    if (c.floor_position) p.reference = c.floor_position->median * kToMilli;
    p.reference_label = "statistical floor";
    draw_box_panel(canvas, top, p, "(a) Position", "verification position RMS (mm)");
    if (!c.has_orientation())
      return draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
    BoxPanel r = method_boxes(
        c, [](const MethodData& m) { return scaled_spread(m.orientation_rms, kToMilli); },
        scaled_spread(c.before_orientation, kToMilli));
    if (c.floor_orientation) r.reference = c.floor_orientation->median * kToMilli;
    r.reference_label = "statistical floor";
    draw_box_panel(canvas, bottom, r, "(b) Orientation", "verification orientation RMS (mrad)");
  };
  return f;
}

Figure compare_floor_figure(const CompareData& c) {
  const bool any = std::any_of(c.methods.begin(), c.methods.end(), [](const MethodData& m) { return m.floor_ratio; });
  Figure f{"floor_ratio", "Distance from the statistical floor", "", 2 * kComparePanelHeight + 10, {}, any};
  f.caption = "Each trial's verification RMS divided by that trial's statistical floor (the Cramer-Rao bound of "
              "docs/method.md carried to the verification poses, at ML's solution): 1 is the best any unbiased method "
              "can do with the data.";
  f.draw = [&c, any](Canvas& canvas) {
    const Rect top = panel_rect(0, kComparePanelHeight),
               bottom = panel_rect(kComparePanelHeight + 10, kComparePanelHeight);
    if (!any)
      return draw_note(canvas, plot_area(top),
                       "No floor: the noise is zero, or (pose frames built from SMR points) not independent per "
                       "coordinate.");
    BoxPanel p = method_boxes(
        c, [](const MethodData& m) { return m.floor_ratio; }, std::nullopt);
    p.reference = 1;
    p.reference_label = "floor";
    draw_box_panel(canvas, top, p, "(a) Position", "verification RMS / floor");
    BoxPanel r = method_boxes(
        c, [](const MethodData& m) { return m.orientation_floor_ratio; }, std::nullopt);
    if (r.boxes.empty())
      return draw_note(canvas, plot_area(bottom), "Point data: the measurements carry no orientation.");
    r.reference = 1;
    r.reference_label = "floor";
    draw_box_panel(canvas, bottom, r, "(b) Orientation", "verification RMS / floor");
  };
  return f;
}

Figure compare_cost_figure(const CompareData& c) {
  Figure f{"cost", "Iterations and run time", "", 2 * kComparePanelHeight + 10, {}, !c.methods.empty()};
  f.caption = fmt::format("Updates of the parameters until the stopping rule held, and the wall time of one "
                          "calibration (identification and evaluation; {} threads shared the trials), over the trials. "
                          "Run times come from run_log.json and differ from run to run.",
                          c.threads);
  f.draw = [&c](Canvas& canvas) {
    const Rect top = panel_rect(0, kComparePanelHeight),
               bottom = panel_rect(kComparePanelHeight + 10, kComparePanelHeight);
    BoxPanel p = method_boxes(
        c, [](const MethodData& m) { return m.iterations; }, std::nullopt);
    p.from_zero = true;
    draw_box_panel(canvas, top, p, "(a) Iterations", "iterations");
    const BoxPanel t = method_boxes(
        c, [](const MethodData& m) { return scaled_spread(m.seconds, 1e3); }, std::nullopt);
    draw_box_panel(canvas, bottom, t, "(b) Run time per calibration", "run time (ms)");
  };
  return f;
}

std::vector<Figure> compare_figures(const CompareData& c) {
  return {compare_summary_figure(c), compare_convergence_figure(c), compare_errors_figure(c), compare_floor_figure(c),
          compare_cost_figure(c)};
}

}  // namespace poecal::reports
