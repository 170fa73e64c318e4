// The page of an elastic calibration (docs/compliance.md): each joint's
// compliance with its two deviations, what loads it, how far it deflects, and
// whether the load still explains the residuals.
#include "figures.hpp"
#include "table.hpp"
#include "theme.hpp"

#include "poecal/reports/format.hpp"

#include <fmt/format.h>

namespace poecal::reports {

namespace {

/// k and its deviations in mrad/Nm (revolute) or um/N (prismatic).
double unit_factor(const ComplianceInfo::Joint& j) { return j.unit == "rad/Nm" ? 1e3 : 1e6; }

Table compliance_table(const ComplianceInfo& c) {
  Table t;
  t.font_size = 7.5;
  t.columns = {{"Joint", 96, Align::start},
               {"k", 50},
               {"formal", 44},
               {"jackknife", 46},
               {"signif.", 38, Align::center},
               {"min", 40},
               {"max", 40},
               {"min", 40},
               {"max", 40},
               {"before", 38},
               {"after", 38}};
  t.spans = {{1, 3, "k and its deviations"},
             {5, 2, "load (Nm, N)"},
             {7, 2, "deflection (mrad, mm)"},
             {9, 2, "r(load, error)"}};
  for (const ComplianceInfo::Joint& j : c.joints) {
    const double f = unit_factor(j);
    t.rows.push_back({j.name.empty() ? fmt::format("{}", j.joint) : fmt::format("{} {}", j.joint, j.name),
                      fmt::format("{:.4g}", j.k * f), fmt::format("{:.2g}", j.standard_deviation * f),
                      fmt::format("{:.2g}", j.jackknife_deviation * f), j.significant ? "yes" : "no",
                      fmt::format("{:.2f}", j.load_range[0]), fmt::format("{:.2f}", j.load_range[1]),
                      fmt::format("{:.3f}", j.deflection_range[0] * kToMilli),
                      fmt::format("{:.3f}", j.deflection_range[1] * kToMilli),
                      fmt::format("{:+.2f}", j.correlation_before), fmt::format("{:+.2f}", j.correlation_after)});
  }
  return t;
}

std::string loading_text(const ComplianceInfo& c) {
  std::string s = fmt::format("Gravity ({:.3f}, {:.3f}, {:.3f}) m/s\u00b2 in {{S}}", c.gravity_m_s2[0],
                              c.gravity_m_s2[1], c.gravity_m_s2[2]);
  if (c.payload && c.payload->estimate)
    s += fmt::format("; payload identified: {:.4g} kg (sd {:.2g}, jackknife {:.2g}{}) at ({:.3f}, {:.3f}, {:.3f}) m "
                     "in {{T}}",
                     c.payload->mass_kg, c.payload->estimate->standard_deviation_kg,
                     c.payload->estimate->jackknife_deviation_kg,
                     c.payload->estimate->significant ? "" : "; not significant", c.payload->centre_m[0],
                     c.payload->centre_m[1], c.payload->centre_m[2]);
  else if (c.payload)
    s += fmt::format("; payload {:.3g} kg at ({:.3f}, {:.3f}, {:.3f}) m in {{T}}", c.payload->mass_kg,
                     c.payload->centre_m[0], c.payload->centre_m[1], c.payload->centre_m[2]);
  if (!c.left_out.empty()) {
    std::string joints;
    for (int j : c.left_out) joints += fmt::format("{}{}", joints.empty() ? "" : ", ", j);
    s += fmt::format(". Left out (their load hardly varies): joint{} {}", c.left_out.size() > 1 ? "s" : "", joints);
  }
  return s + ".";
}

}  // namespace

Figure compliance_figure(const ResultRecord& r) {
  Figure f{"compliance", "Joint compliance", "", 260, {}, true};
  f.caption =
      "Each compliant joint stands at q + k \u03c4(q) under gravity (docs/compliance.md). k in mrad/Nm (prismatic "
      "\u00b5m/N) with its formal standard deviation and a jackknife one over 10 blocks of consecutive poses, "
      "which holds for systematic residuals too; significant: |k| above twice the larger. The load \u03c4 and the "
      "deflection k \u03c4 over the calibration data; r: the correlation of the load with the tool position error "
      "along the joint's motion after a geometric calibration (before) and after this one (after).";
  f.draw = [&r](Canvas& canvas) {
    const ComplianceInfo& c = *r.compliance;
    canvas.text({0, 0}, loading_text(c), {.size = 8, .wrap_width = theme::kFigureWidth});
    draw_table(canvas, {0, 34}, compliance_table(c));
  };
  return f;
}

}  // namespace poecal::reports
