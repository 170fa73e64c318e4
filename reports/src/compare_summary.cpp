// Page 1 of the comparison: the study's settings, the measured ranking and the
// table of verification errors, floor ratios, iterations and run times.
#include "compare_figures.hpp"

#include "plots.hpp"
#include "table.hpp"
#include "theme.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <utility>

namespace poecal::reports {

namespace {

constexpr const char* kDash = "\u2013";

std::string noise_description(const CompareData& c) {
  if (c.noise_type == "none") return "none";
  if (c.noise_type == "smr")
    return fmt::format("Gaussian, {} mm per SMR point coordinate", format_mm(c.noise_position));
  const char* type = c.noise_type == "uniform" ? "uniform, half-width" : "Gaussian, sigma";
  if (c.kind != "pose") return fmt::format("{} {} mm per coordinate", type, format_mm(c.noise_position));
  return fmt::format("{} {} mm per coordinate and {} mrad per axis", type, format_mm(c.noise_position),
                     format_mrad(c.noise_orientation));
}

/// Methods by median verification position RMS, best first.
std::string ranking(const CompareData& c) {
  std::vector<const MethodData*> order;
  for (const MethodData& m : c.methods)
    if (m.position_rms.count > 0) order.push_back(&m);
  std::stable_sort(order.begin(), order.end(),
                   [](auto* a, auto* b) { return a->position_rms.median < b->position_rms.median; });
  // Methods equal to the digits shown are one entry: "tim = cm2 4.7531 mm".
  std::vector<std::pair<std::string, std::string>> entries;  // names, value
  for (const MethodData* m : order) {
    const std::string value = format_mm(m->position_rms.median);
    if (!entries.empty() && entries.back().second == value) entries.back().first += " = " + m->name;
    else entries.emplace_back(m->name, value);
  }
  std::string s;
  for (const auto& [names, value] : entries) s += fmt::format("{}{} {} mm", s.empty() ? "" : ", ", names, value);
  return s.empty() ? "no method succeeded" : s;
}

std::vector<std::pair<std::string, std::string>> info_rows(const CompareData& c) {
  std::vector<std::pair<std::string, std::string>> rows{
      {"Robot", c.robot},
      {"Trials", fmt::format("{}, each with its own actual robot (random kinematic errors) and noise; seed {}",
                             c.trials, c.seed)},
      {"Calibration data", fmt::format("{} poses of {} data per trial", c.calibration_poses, c.kind)},
      {"Noise", noise_description(c)},
      {"Verification", fmt::format("{} noise-free poses of the actual robot per trial", c.verification_poses)},
      {"Ranking", fmt::format("by median verification position RMS: {}", ranking(c))},
  };
  for (const auto& [method, reason] : c.skipped) rows.emplace_back("Skipped " + method, reason);
  return rows;
}

double draw_info(Canvas& canvas, const CompareData& c) { return draw_key_values(canvas, info_rows(c)); }

std::string median_cell(const std::optional<SpreadData>& s, double scale) {
  return s && s->count > 0 ? fmt::format("{:.4f}", s->median * scale) : kDash;
}

std::string quartiles_cell(const std::optional<SpreadData>& s, double scale) {
  return s && s->count > 0 ? fmt::format("{:.4f}\u2013{:.4f}", s->q1 * scale, s->q3 * scale) : kDash;
}

Table method_table(const CompareData& c) {
  Table t;
  t.columns = {{"", 44, Align::start}, {"median", 46}, {"quartiles", 82}, {"median", 46}, {"quartiles", 82},
               {"/ floor", 40},        {"iter.", 32},  {"ms", 40},        {"failed", 36}};
  t.spans = {{1, 2, "position RMS (mm)"}, {3, 2, "orientation RMS (mrad)"}};
  t.font_size = 8;
  const auto spread_row = [&](const std::string& name, const std::optional<SpreadData>& p,
                              const std::optional<SpreadData>& r) {
    t.rows.push_back({name, median_cell(p, 1e3), quartiles_cell(p, 1e3), median_cell(r, 1e3), quartiles_cell(r, 1e3),
                      kDash, kDash, kDash, kDash});
  };
  spread_row("nominal", c.before_position, c.before_orientation);
  for (const MethodData& m : c.methods)
    t.rows.push_back({m.name, median_cell(m.position_rms, 1e3), quartiles_cell(m.position_rms, 1e3),
                      median_cell(m.orientation_rms, 1e3), quartiles_cell(m.orientation_rms, 1e3),
                      m.floor_ratio ? fmt::format("{:.2f}", m.floor_ratio->median) : kDash,
                      fmt::format("{:.1f}", m.iterations.median),
                      m.seconds ? fmt::format("{:.2f}", m.seconds->median * 1e3) : kDash, fmt::format("{}", m.failed)});
  spread_row("floor", c.floor_position, c.floor_orientation);
  t.rules_after = {0, c.methods.size()};
  return t;
}

}  // namespace

Figure compare_summary_figure(const CompareData& c) {
  // Room for the settings (a wrapped line now and then) and the table's rows.
  const double height = 15.0 * static_cast<double>(info_rows(c).size() + 1) + 32 +
                        13.5 * static_cast<double>(c.methods.size() + 5);
  Figure f{"summary", "Summary", "", height, {}, false};
  f.caption = fmt::format(
      "Verification RMS errors over the {} trials: median and quartiles; nominal is the uncalibrated model, floor "
      "the statistical floor (docs/method.md). / floor: median over the trials of the verification position RMS "
      "divided "
      "by the trial's floor. iter.: median updates of the parameters; ms: median wall time of one calibration "
      "(run_log.json, not reproducible); failed: trials in which the method diverged.",
      c.trials);
  f.draw = [&c](Canvas& canvas) {
    double y = draw_info(canvas, c) + 14;
    canvas.text({0, y}, "Verification errors per method",
                {.size = theme::kPanelTitleFont + 0.5, .bold = true, .color = theme::kText});
    y += 18;
    draw_table(canvas, {0, y}, method_table(c));
  };
  return f;
}

}  // namespace poecal::reports
