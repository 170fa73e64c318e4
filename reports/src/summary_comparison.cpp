#include "summary_comparison.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

#include <cmath>

namespace poecal::reports {

namespace {

const SetResult& compared_set(const ResultRecord& r) { return r.verification ? *r.verification : r.calibration; }

std::string relative_text(double poecal_rms_m, double other_rms_m) {
  if (!(other_rms_m > 0)) return "\u2013";
  const double change = 100 * (poecal_rms_m - other_rms_m) / other_rms_m;
  if (std::abs(change) < 0.5) return "equal";
  return fmt::format("{:.0f}% {}", std::abs(change), change < 0 ? "lower" : "higher");
}

}  // namespace

std::string comparison_sentence(double poecal_rms_m, const std::string& label, double other_rms_m) {
  return fmt::format("poecal {:.2f} mm, {} {:.2f} mm: {}", poecal_rms_m * 1e3, label, other_rms_m * 1e3,
                     relative_text(poecal_rms_m, other_rms_m));
}

std::string compared_set_name(const ResultRecord& r) { return r.verification ? "verification" : "calibration"; }

std::optional<Table> comparison_table(const ResultRecord& r) {
  if (r.references.empty() && !r.registration) return std::nullopt;
  const SetResult& set = compared_set(r);
  const double ours = set.after.position_m.rms;
  Table t;
  t.columns = {{"Compared with", 146, Align::start},
               {"theirs", 62},
               {"poecal", 62},
               {"difference", 62},
               {"ratio", 44},
               {"", 86, Align::start}};
  t.spans = {{1, 3, "position, " + compared_set_name(r) + " set (mm)"}};
  const auto add = [&](const std::string& label, double other) {
    t.rows.push_back({label, format_mm(other), format_mm(ours), format_mm(ours - other),
                      other > 0 ? fmt::format("{:.3f}", ours / other) : "\u2013", "  " + relative_text(ours, other)});
  };
  add(r.registration ? "registration only (poecal)" : "nominal model", set.before.position_m.rms);
  for (const Reference& ref : r.references) add(ref.label, ref.position_rms_m);
  return t;
}

std::optional<std::string> bad_pose_summary(const ResultRecord& r) {
  std::string s;
  for (const SetResult* set : {&r.calibration, r.verification ? &*r.verification : nullptr}) {
    if (set == nullptr || set->rigidity_m().empty()) continue;
    if (!s.empty()) s += "; ";
    s += set == &r.calibration ? "calibration: " : "verification: ";
    if (set->bad_poses().empty()) s += "none";
    for (std::size_t i = 0; i < set->bad_poses().size(); ++i)
      s += fmt::format("{}line {} ({:.4f} mm)", i ? ", " : "", set->bad_poses()[i].line,
                       set->bad_poses()[i].rigidity_m * 1e3);
  }
  if (s.empty()) return std::nullopt;
  return s + " (rigidity residual above the bad-pose threshold; pages 3 and 4)";
}

}  // namespace poecal::reports
