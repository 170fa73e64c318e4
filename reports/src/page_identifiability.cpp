// Page 7: the singular values of the identification Jacobian, its rank and
// condition number, and the combinations the data does not determine.
#include "figures.hpp"
#include "plots.hpp"
#include "table.hpp"
#include "theme.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

namespace poecal::reports {

namespace {

constexpr double kSpectrumPanelHeight = 300;

void draw_singular_values(Canvas& canvas, const Rect& panel, const Identifiability& id) {
  draw_panel_title(canvas, panel, "(a) Singular values");
  const int n = static_cast<int>(id.singular_values.size());
  const Rect plot = plot_area(panel);
  const double label_width = canvas.measure(fmt::format("{}", n), {.size = theme::kTickFont}).w + 6;
  const Axes axes(plot, {Scale::linear(-0.5, n - 0.5), "index", category_ticks(n, plot.w, label_width), false},
                  {Scale::for_values(id.singular_values, 1), "singular value", std::nullopt, true});
  axes.draw_grid(canvas);
  BarSeries within{"within rank", theme::kAfter, {}}, beyond{"beyond rank", theme::kUnidentified, {}};
  for (int i = 0; i < n; ++i) {
    const double s = id.singular_values[static_cast<std::size_t>(i)];
    within.values.push_back(i < id.rank ? s : 0);
    beyond.values.push_back(i < id.rank ? 0 : s);
  }
  for (const BarSeries& s : {within, beyond}) draw_grouped_bars(canvas, axes, {s});
  axes.draw_frame(canvas);
  std::vector<LegendEntry> legend{{"within the rank", {theme::kAfter, 1, {}}, Marker::none, true}};
  if (id.rank < n)
    legend.push_back({"beyond the rank (not identified)", {theme::kUnidentified, 1, {}}, Marker::none, true});
  draw_legend(canvas, plot, Corner::above, legend);
}

Table unidentifiable_table(const Identifiability& id) {
  Table t;
  t.columns = {{"Singular value", 90}, {"Combination of parameters (weights)", theme::kFigureWidth - 90, Align::start}};
  for (const UnidentifiableCombination& u : id.unidentifiable) {
    std::string terms;
    for (const auto& [name, weight] : u.terms)
      terms += fmt::format("{}{:+.3f} {}", terms.empty() ? "" : "  ", weight, name);
    if (!u.hint.empty()) terms += fmt::format(" ({})", u.hint);
    t.rows.push_back({format_general(u.singular_value), terms});
  }
  return t;
}

/// The strongest correlations; the rest are in result.json.
constexpr std::size_t kCorrelationRows = 6;

Table correlation_table(const Identifiability& id) {
  Table t;
  t.columns = {{"rho", 90}, {"Parameters whose estimates correlate", theme::kFigureWidth - 90, Align::start}};
  for (std::size_t i = 0; i < id.correlations.size() && i < kCorrelationRows; ++i)
    t.rows.push_back({fmt::format("{:+.4f}", id.correlations[i].rho),
                      fmt::format("{} / {}", id.correlations[i].first, id.correlations[i].second)});
  return t;
}

std::string observability_text(const ColumnScaled& c) {
  return fmt::format("Column-scaled: condition number {}, O1 {}, O5 {}.",
                     c.condition_number ? format_general(*c.condition_number) : "infinite", format_general(c.o1),
                     format_general(c.o5));
}

}  // namespace

Figure identifiability_figure(const ResultRecord& r) {
  const Identifiability& id = r.identifiability;
  Figure f{"identifiability", "Identifiability", "", kSpectrumPanelHeight + 320, {}, !id.singular_values.empty()};
  f.caption = "Singular values of the identification Jacobian at the solution, largest first. A large ratio of the "
              "largest to the smallest (the condition number) means some parameters are poorly determined by the "
              "poses; values beyond the rank correspond to combinations the data does not determine.";
  f.draw = [&id](Canvas& canvas) {
    const Rect panel = panel_rect(0, kSpectrumPanelHeight);
    if (id.singular_values.empty()) {
      draw_note(canvas, plot_area(panel), "result.json holds no singular values.");
      return;
    }
    draw_singular_values(canvas, panel, id);
    double y = kSpectrumPanelHeight + 14;
    const std::string summary =
        fmt::format("Rank {} of {} parameters; condition number {}.", id.rank, id.singular_values.size(),
                    id.condition_number ? format_general(*id.condition_number) : "infinite (the Jacobian is singular)");
    canvas.text({0, y}, summary, {.size = theme::kBodyFont});
    y += 20;
    if (id.column_scaled) {
      canvas.text({0, y}, observability_text(*id.column_scaled), {.size = theme::kBodyFont});
      y += 20;
    }
    if (id.unidentifiable.empty()) {
      canvas.text({0, y}, "Every parameter of the minimal model is determined by the data.",
                  {.size = theme::kBodyFont, .color = theme::kMuted});
      y += 20;
    } else {
      y += draw_table(canvas, {0, y}, unidentifiable_table(id)) + 10;
    }
    if (!id.correlations.empty()) draw_table(canvas, {0, y}, correlation_table(id));
  };
  return f;
}

}  // namespace poecal::reports
