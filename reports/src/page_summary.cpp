// Page 1: what was calibrated, how, and the before/after error table; the
// overlay render when the render step supplied one.
#include "figures.hpp"
#include "plots.hpp"
#include "summary_comparison.hpp"
#include "table.hpp"
#include "theme.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace poecal::reports {

namespace {

constexpr double kHeight = 640;

std::string method_description(const std::string& method) {
  if (method == "ml") return "ml (maximum likelihood)";
  if (method == "mim") return "mim (modified identification method)";
  if (method == "tim") return "tim (traditional identification method)";
  if (method == "robust") return "robust (maximum likelihood with Huber weights)";
  return method;
}

std::string data_description(const SetResult& s) {
  return fmt::format("{} ({}, {} poses)", s.file.empty() ? "(unnamed)" : s.file, s.kind, s.poses);
}

std::string noise_description(const Noise& n) {
  if (!n.position_m) return "not recorded";
  std::string s = fmt::format("position {} mm", format_mm(*n.position_m));
  if (n.orientation_rad) s += fmt::format(", orientation {} mrad", format_mrad(*n.orientation_rad));
  return s + (n.estimated ? " (estimated from the residuals)" : " (given with --sigma)");
}

std::string position_mm(const std::array<double, 3>& p) {
  return fmt::format("({}, {}, {}) mm", format_mm(p[0]), format_mm(p[1]), format_mm(p[2]));
}

std::string registration_description(const ResultRecord& r) {
  if (!r.registration) return "none (the data are in the robot's base frame)";
  const RegistrationInfo& g = *r.registration;
  const auto angle = [](const std::array<double, 4>& q) { return 2 * std::atan2(std::hypot(q[1], q[2], q[3]), q[0]); };
  std::string s = fmt::format("{}: {{S}} at {} in the measurement frame, turned {} mrad; ",
                              g.requested ? "requested (--register)" : "automatic (nominal model far from the data)",
                              position_mm(g.base_position), format_mrad(angle(g.base_quaternion)));
  s += g.tool_quaternion ? fmt::format("measured frame at {} in {{T}}, turned {} mrad", position_mm(g.tool_position),
                                       format_mrad(angle(*g.tool_quaternion)))
                         : fmt::format("measured point at {} in {{T}}", position_mm(g.tool_position));
  return s + ". 'before' is the registered nominal model";
}

/// The poses the robust method down-weighted, lowest weight first.
std::string robust_description(const RobustInfo& w) {
  constexpr std::size_t kListed = 8;
  std::string s =
      fmt::format("Huber threshold {}; {} poses down-weighted", format_general(w.threshold), w.downweighted.size());
  for (std::size_t i = 0; i < w.downweighted.size() && i < kListed; ++i) {
    const RobustInfo::Pose& p = w.downweighted[i];
    s += fmt::format("{} pose {} (line {}) weight {:.3f}", i == 0 ? ": " : ", ", p.pose, p.line, p.weight);
  }
  if (w.downweighted.size() > kListed) s += fmt::format(", and {} more", w.downweighted.size() - kListed);
  return s;
}

std::vector<std::pair<std::string, std::string>> info_rows(const ResultRecord& r) {
  const auto identified = std::count(r.parameters.identified.begin(), r.parameters.identified.end(), true);
  const std::size_t updates = r.iterations.empty() ? 0 : r.iterations.size() - 1;
  const Identifiability& id = r.identifiability;
  std::vector<std::pair<std::string, std::string>> rows{
      {"Robot", fmt::format("{}: {} joints ({} revolute, {} prismatic)", r.robot.name, r.robot.dof, r.robot.revolute,
                            r.robot.prismatic)},
      {"Calibration data", data_description(r.calibration)},
      {"Verification data", r.verification ? data_description(*r.verification) : "none"},
      {"Method", method_description(r.method)},
      {"Parameters", fmt::format("{} in the minimal model, {} identified", r.parameter_count, identified)},
      {"Solver", fmt::format("{} after {} iterations{}", r.converged ? "converged" : "NOT converged", updates,
                             r.stop_reason.empty() ? "" : fmt::format(" ({})", r.stop_reason))},
      {"Noise sigma", noise_description(r.noise)},
      {"Registration", registration_description(r)},
      {"Identifiability", fmt::format("rank {}, condition number {}", id.rank,
                                      id.condition_number ? format_general(*id.condition_number) : "infinite")},
  };
  if (r.robust) rows.emplace_back("Robust weights", robust_description(*r.robust));
  if (const auto bad = bad_pose_summary(r)) rows.emplace_back("Bad poses", *bad);
  return rows;
}

double draw_info(Canvas& canvas, const ResultRecord& r) { return draw_key_values(canvas, info_rows(r)); }

void add_set_rows(Table& t, const std::string& name, const SetResult& s) {
  const auto row = [&](const std::string& label, const std::string& poses, const char* when, const SetStatistics& st) {
    std::vector<std::string> cells{
        label, poses, when, format_mm(st.position_m.mean), format_mm(st.position_m.max), format_mm(st.position_m.rms)};
    for (const double ErrorSummary::*m : {&ErrorSummary::mean, &ErrorSummary::max, &ErrorSummary::rms})
      cells.push_back(st.orientation_rad ? format_mrad((*st.orientation_rad).*m) : "\u2013");
    t.rows.push_back(std::move(cells));
  };
  if (s.before_unregistered) {
    row(name, fmt::format("{}", s.poses), "nominal", *s.before_unregistered);
    row("", "", "before", s.before);
  } else {
    row(name, fmt::format("{}", s.poses), "before", s.before);
  }
  row("", "", "after", s.after);
}

/// The statistical floor under the set it was computed for, the floor with
/// the measurement noise that measured errors include, and the achieved RMS
/// over each.
void add_floor_rows(Table& t, const FloorInfo& f, const SetResult& s) {
  const std::string dash = "\u2013";
  const auto ratio = [&](double achieved, std::optional<double> floor) {
    return floor && *floor > 0 ? fmt::format("{:.2f}", achieved / *floor) : dash;
  };
  const auto with_noise = [](std::optional<double> floor, std::optional<double> noise) -> std::optional<double> {
    if (!floor || !noise) return std::nullopt;
    return std::hypot(*floor, *noise);
  };
  const std::optional<double> orientation_floor = s.after.orientation_rad ? f.orientation_rms_rad : std::nullopt;
  const std::optional<double> position_noisy = with_noise(f.position_rms_m, f.noise_position_rms_m());
  const std::optional<double> orientation_noisy = with_noise(orientation_floor, f.noise_orientation_rms_rad());
  const double orientation_after = s.after.orientation_rad ? s.after.orientation_rad->rms : 0;
  t.rows.push_back({"", "", "floor", dash, dash, format_mm(f.position_rms_m), dash, dash,
                    f.orientation_rms_rad ? format_mrad(*f.orientation_rms_rad) : dash});
  t.rows.push_back({"", "", "after/floor", dash, dash, ratio(s.after.position_m.rms, f.position_rms_m), dash, dash,
                    ratio(orientation_after, orientation_floor)});
  if (!position_noisy) return;
  t.rows.push_back({"", "", "+ noise", dash, dash, format_mm(*position_noisy), dash, dash,
                    orientation_noisy ? format_mrad(*orientation_noisy) : dash});
  t.rows.push_back({"", "", "after/(+ noise)", dash, dash, ratio(s.after.position_m.rms, position_noisy), dash, dash,
                    ratio(orientation_after, orientation_noisy)});
}

Table error_table(const ResultRecord& r) {
  Table t;
  t.columns = {{"Set", 78, Align::start},
               {"Poses", 40},
               {"", 50, Align::start},
               {"mean", 52},
               {"max", 52},
               {"rms", 52},
               {"mean", 52},
               {"max", 52},
               {"rms", 52}};
  t.spans = {{3, 3, "position (mm)"}, {6, 3, "orientation (mrad)"}};
  const auto floor_of = [&](const char* configurations) {
    return r.floor && r.floor->configurations == configurations ? &*r.floor : nullptr;
  };
  add_set_rows(t, "calibration", r.calibration);
  if (const FloorInfo* f = floor_of("calibration")) add_floor_rows(t, *f, r.calibration);
  t.rules_after = {t.rows.size() - 1};
  if (r.verification) add_set_rows(t, "verification", *r.verification);
  if (const FloorInfo* f = floor_of("verification"); f && r.verification) add_floor_rows(t, *f, *r.verification);
  return t;
}

void draw_section(Canvas& canvas, double y, const std::string& text) {
  canvas.text({0, y}, text, {.size = theme::kPanelTitleFont + 0.5, .bold = true, .color = theme::kText});
}

void draw_overlay(Canvas& canvas, const std::vector<ReportPicture>& renders, double top) {
  constexpr double kLegendRoom = 14;
  // below this a robot is too small to read; the Renders page has it large
  constexpr double kSmallestRender = 150;
  const TextStyle caption{
      .size = theme::kCaptionFont, .color = theme::kMuted, .h = Align::center, .wrap_width = theme::kFigureWidth};
  // the caption's own height: a longer one (the outline's sentence) takes it from the image, not from what follows
  const std::string text = renders.empty() ? "" : renders.front().image->title + ". " + renders.front().image->caption;
  const double caption_room = renders.empty() ? 24 : std::max(24.0, canvas.measure(text, caption).h + 3);
  const Rect box{0, top, theme::kFigureWidth, kHeight - top - caption_room - kLegendRoom};
  if (renders.empty()) {
    draw_note(canvas, box,
              "No render: the renders of the nominal, actual and calibrated robot appear here "
              "when the render step supplies them.");
    return;
  }
  if (box.h < kSmallestRender) {
    draw_note(canvas, {0, top, theme::kFigureWidth, 30},
              "The tables above leave no room for the render here: it is on the Renders page.");
    return;
  }
  const ReportImage& image = *renders.front().image;
  const Rect used = canvas.image(box, renders.front().pixels);
  draw_color_keys(canvas, {used.x, used.bottom() + 3}, image.legend);
  canvas.text({theme::kFigureWidth / 2, used.bottom() + 3 + kLegendRoom}, text, caption);
}

/// The comparison with registration only and the references, if any; returns
/// the y below it.
double draw_comparison(Canvas& canvas, const ResultRecord& r, double y) {
  const std::optional<Table> table = comparison_table(r);
  if (!table) return y;
  draw_section(canvas, y, "Compared with registration only and published figures");
  y += 18;
  y += draw_table(canvas, {0, y}, *table) + 6;
  const double ours = (r.verification ? *r.verification : r.calibration).after.position_m.rms;
  const TextStyle text{.size = theme::kBodyFont, .color = theme::kText, .wrap_width = theme::kFigureWidth};
  for (const Reference& ref : r.references)
    y += canvas.text({0, y}, comparison_sentence(ours, ref.label, ref.position_rms_m) + ".", text).h + 2;
  return y + 14;
}

/// calibrate --cross-validate: a line per variant, "Cross-validation (5 folds,
/// seed 1): held-out 2.9000 mm / 3.1000 mrad RMS (ml)"; returns the y below them.
double draw_cross_validation(Canvas& canvas, const ResultRecord& r, double y) {
  if (!r.cross_validation) return y;
  const record::CrossValidationInfo& cv = *r.cross_validation;
  const TextStyle text{.size = theme::kBodyFont, .color = theme::kText, .wrap_width = theme::kFigureWidth};
  for (const record::CrossValidationInfo::Variant& v : cv.variants) {
    std::string line = fmt::format("Cross-validation ({} folds, seed {}): held-out {} mm", cv.folds, cv.seed,
                                   format_mm(v.position_rms_m));
    if (v.orientation_rms_rad) line += fmt::format(" / {} mrad", format_mrad(*v.orientation_rms_rad));
    line += fmt::format(" RMS ({})", v.label);
    if (v.failed_folds) line += fmt::format("; {} of {} folds did not identify", v.failed_folds, cv.folds);
    y += canvas.text({0, y}, line + ".", text).h + 2;
  }
  // Here, not in the figure's caption: that has no room left above the footer.
  const TextStyle note{.size = theme::kCaptionFont, .color = theme::kMuted, .wrap_width = theme::kFigureWidth};
  y += canvas
           .text({0, y},
                 "Each fold of the calibration poses predicted by a calibration on the others: held-out errors "
                 "include the noise, so compare them with '+ noise', not with 'after'.",
                 note)
           .h;
  return y + 14;
}

/// "poses 5, 1 (lines 6, 2)" of a set's outliers or bad poses, the first few.
std::string pose_list(const std::vector<record::Outlier>& poses) {
  constexpr std::size_t kShown = 8;
  std::string numbers, lines;
  for (std::size_t k = 0; k < std::min(kShown, poses.size()); ++k) {
    numbers += fmt::format("{}{}", k ? ", " : "", poses[k].pose);
    lines += fmt::format("{}{}", k ? ", " : "", poses[k].line);
  }
  const std::string more = poses.size() > kShown ? fmt::format(" and {} more", poses.size() - kShown) : "";
  return fmt::format("pose{} {}{} (line{} {})", poses.size() > 1 ? "s" : "", numbers, more, poses.size() > 1 ? "s" : "",
                     lines);
}

/// The outliers of each set and residuals far above the noise, a line each
/// (result.json's warnings hold them all); returns the y below them.
double draw_warnings(Canvas& canvas, const ResultRecord& r, double y) {
  std::vector<std::string> lines;
  for (const auto& [name, set] : {std::pair{"calibration", &r.calibration},
                                  std::pair{"verification", r.verification ? &*r.verification : nullptr}})
    if (set && set->outliers)
      lines.push_back(fmt::format("Outliers of the {} set (an error beyond {:.2f} robust sigmas, Huber weight below "
                                  "{:.2f}): {}.",
                                  name, set->outliers->scales, set->outliers->weight, pose_list(set->outliers->poses)));
  if (r.floor && r.floor->excess && r.floor->excess->ratio > r.floor->excess->threshold)
    lines.push_back(fmt::format("After calibration the {} residuals are {:.1f} times what the floor and the noise "
                                "explain: the model misses something the data hold, or the data have errors.",
                                r.floor->configurations, r.floor->excess->ratio));
  if (lines.empty()) return y;
  draw_section(canvas, y, "Warnings");
  y += 18;
  const TextStyle text{.size = theme::kCaptionFont, .color = theme::kText, .wrap_width = theme::kFigureWidth};
  for (const std::string& line : lines) y += canvas.text({0, y}, line, text).h + 2;
  return y + 12;
}

}  // namespace

Figure summary_figure(const ResultRecord& r, const std::vector<ReportPicture>& renders) {
  Figure f{"summary", "Summary", "", kHeight, {}, true};
  f.caption = "Errors are the distances between measured and modelled tool positions (mm) and the angles between "
              "measured and modelled tool orientations (mrad), before calibration (nominal model) and after it.";
  if (r.floor) {
    f.caption += fmt::format(" 'floor' is the statistical floor (Cramer-Rao): the RMS model error that the calibration "
                             "data allow at the {} configurations with the noise sigmas above; 'after/floor' is the "
                             "achieved RMS over it.",
                             r.floor->configurations);
    if (r.floor->noise_position_rms_m())
      f.caption += " Measured errors also hold the measurement noise: '+ noise' is the floor with the noise that "
                   "these sigmas put into a measured pose, what measured data show at the floor. Compare measured "
                   "data with '+ noise', noise-free simulated data with 'floor'.";
  }
  f.draw = [&r, &renders](Canvas& canvas) {
    double y = draw_info(canvas, r) + 14;
    draw_section(canvas, y, "Pose errors before and after calibration");
    y += 18;
    const Table table = error_table(r);
    y += draw_table(canvas, {0, y}, table) + 18;
    y = draw_cross_validation(canvas, r, y);
    y = draw_comparison(canvas, r, y);
    y = draw_warnings(canvas, r, y);
    draw_section(canvas, y, "Nominal, actual and calibrated robot");
    draw_overlay(canvas, renders, y + 18);
  };
  return f;
}

}  // namespace poecal::reports
