// Page 6: the identified minimal parameters eta (docs/method.md) per joint, and
// the calibrated joint axes in {S} beside the nominal ones.
#include "figures.hpp"
#include "plots.hpp"
#include "table.hpp"
#include "theme.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace poecal::reports {

namespace {

constexpr double kParameterPanelHeight = 165;

/// One parameter as the chart shows it. a, b (axis direction) and phi (tool
/// rotation) are angles; c, d (axis point) and t (tool offset) are lengths.
struct ParameterBar {
  std::string label;  // markup: a<sub>1</sub>, φ<sub>x</sub>
  double value;       // mrad or mm
  bool identified;
};

struct SplitParameters {
  std::vector<ParameterBar> angles, lengths;
};

SplitParameters split_parameters(const Parameters& p) {
  SplitParameters out;
  for (std::size_t k = 0; k < p.eta.size(); ++k) {
    const std::string& name = p.names[k];
    int joint = 0;
    char letter = 0;
    std::string label;
    bool length = false;
    if ((std::sscanf(name.c_str(), "joint %d %c", &joint, &letter) == 2 && letter == 'k') || name == "tool m_payload") {
      continue;  // a compliance or the payload's mass: on the compliance page, in its own unit
    } else if (std::sscanf(name.c_str(), "joint %d %c", &joint, &letter) == 2) {
      label = fmt::format("{}<sub>{}</sub>", letter, joint);
      length = letter == 'c' || letter == 'd';
    } else if (name.rfind("tool phi_", 0) == 0) {
      label = fmt::format("\u03c6<sub>{}</sub>", markup_escape(name.substr(9)));
    } else if (name.rfind("tool t_", 0) == 0) {
      label = fmt::format("t<sub>{}</sub>", markup_escape(name.substr(7)));
      length = true;
    } else {
      label = markup_escape(name);
    }
    (length ? out.lengths : out.angles).push_back({label, p.eta[k] * kToMilli, p.identified[k]});
  }
  return out;
}

void draw_parameter_panel(Canvas& canvas, const Rect& panel, const std::string& title, const std::string& axis_title,
                          const std::vector<ParameterBar>& bars) {
  draw_panel_title(canvas, panel, title);
  const int n = static_cast<int>(bars.size());
  std::vector<Tick> ticks;
  double lo = 0, hi = 0;
  for (int i = 0; i < n; ++i) {
    ticks.push_back({double(i), bars[static_cast<std::size_t>(i)].label});
    lo = std::min(lo, bars[static_cast<std::size_t>(i)].value),
    hi = std::max(hi, bars[static_cast<std::size_t>(i)].value);
  }
  const Axes axes(plot_area(panel), {Scale::linear(-0.5, n - 0.5), "", ticks, false},
                  {Scale::nice_linear(lo, hi), axis_title, std::nullopt, true});
  axes.draw_grid(canvas);
  // Two series so the not-identified parameters (kept nominal) show grey.
  BarSeries identified{"identified", theme::kAfter, {}}, fixed{"not identified", theme::kUnidentified, {}};
  for (const ParameterBar& b : bars) {
    identified.values.push_back(b.identified ? b.value : 0);
    fixed.values.push_back(b.identified ? 0 : b.value);
  }
  for (const BarSeries& s : {identified, fixed}) draw_grouped_bars(canvas, axes, {s});
  canvas.line(axes.at(-0.5, 0), axes.at(n - 0.5, 0), {theme::kAxis, 0.5, {}});
  axes.draw_frame(canvas);
}

std::string vec_cell(const std::array<double, 3>& v, std::size_t i, double factor, int decimals) {
  std::string s = fmt::format("{:.{}f}", v[i] * factor, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);
  return s;
}

Table axes_table(const ResultRecord& r) {
  Table t;
  t.font_size = 7.5;
  t.columns = {{"Joint", 34, Align::start},
               {"", 50, Align::start},
               {"x", 44},
               {"y", 44},
               {"z", 44},
               {"x", 52},
               {"y", 52},
               {"z", 52},
               {"(mrad)", 54},
               {"(mm)", 56}};
  t.spans = {{2, 3, "direction"}, {5, 3, "point (mm)"}, {8, 1, "angle"}, {9, 1, "distance"}};
  for (const JointAxisPair& a : r.axes) {
    const auto row = [&](const char* model, const std::array<double, 3>& d, const auto& point, bool deviation) {
      std::vector<std::string> cells{
          deviation ? "" : fmt::format("{} ({})", a.joint, a.type == "prismatic" ? "P" : "R"), model};
      for (std::size_t i = 0; i < 3; ++i) cells.push_back(vec_cell(d, i, 1, 5));
      for (std::size_t i = 0; i < 3; ++i) cells.push_back(point ? vec_cell(*point, i, kToMilli, 3) : "\u2013");
      cells.push_back(deviation ? format_mrad(a.angle_rad) : "");
      cells.push_back(deviation ? (a.distance_m ? format_mm(*a.distance_m) : "\u2013") : "");
      t.rows.push_back(std::move(cells));
    };
    row("nominal", a.nominal_direction, a.nominal_point, false);
    row("calibrated", a.calibrated_direction, a.calibrated_point, true);
    t.rules_after.push_back(t.rows.size() - 1);
  }
  return t;
}

}  // namespace

Figure parameters_figure(const ResultRecord& r) {
  Figure f{"parameters", "Identified parameters", "", 2 * kParameterPanelHeight + 10 + 250, {}, true};
  f.caption =
      "Top: the minimal parameters eta (docs/method.md): per joint the axis direction (a, b) and the point where "
      "the axis crosses the auxiliary x-y plane (c, d); for the tool a rotation (\u03c6) and an offset (t). "
      "Grey: not identified (kept nominal). Bottom: each joint axis in {S}, nominal and calibrated, with the "
      "angle between them and the distance from the nominal axis point to the calibrated axis.";
  f.draw = [&r](Canvas& canvas) {
    const SplitParameters split = split_parameters(r.parameters);
    draw_parameter_panel(canvas, panel_rect(0, kParameterPanelHeight), "(a) Direction and rotation parameters",
                         "value (mrad)", split.angles);
    draw_parameter_panel(canvas, panel_rect(kParameterPanelHeight + 10, kParameterPanelHeight),
                         "(b) Position parameters", "value (mm)", split.lengths);
    const double y = 2 * kParameterPanelHeight + 24;
    canvas.text({0, y}, "(c) Joint axes in {S}", {.size = theme::kPanelTitleFont, .bold = true});
    if (r.axes.empty()) draw_note(canvas, {0, y + 18, theme::kFigureWidth, 80}, "result.json holds no joint axes.");
    else draw_table(canvas, {0, y + 18}, axes_table(r));
  };
  return f;
}

}  // namespace poecal::reports
