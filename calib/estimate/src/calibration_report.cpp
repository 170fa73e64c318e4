// The text a calibration result reports of itself: the tables `poecal
// calibrate` prints, and its warnings.
#include "poecal/estimate/calibration.hpp"

#include "poecal/core/rigid_body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace poecal {

namespace {

using Text = fmt::memory_buffer;

std::string pose_text(const SE3& x) {
  const Vec4 q = quaternion_from_rotation(x.R);
  return fmt::format("p = ({:.6f}, {:.6f}, {:.6f}) m, q = ({:.6f}, {:.6f}, {:.6f}, {:.6f})", x.p.x(), x.p.y(), x.p.z(),
                     q[0], q[1], q[2], q[3]);
}

void add_registration(Text& out, const RegistrationReport& g, MeasurementKind kind) {
  const auto to = std::back_inserter(out);
  fmt::format_to(to, "registration ({}, {} Gauss-Newton iterations):\n", g.requested ? "--register" : "automatic",
                 g.transforms.iterations);
  fmt::format_to(to, "  {{S}} in the measurement frame: {}\n", pose_text(g.transforms.base));
  if (kind == MeasurementKind::point)
    fmt::format_to(to, "  measured point in {{T}}: ({:.6f}, {:.6f}, {:.6f}) m\n", g.transforms.tool.p.x(),
                   g.transforms.tool.p.y(), g.transforms.tool.p.z());
  else fmt::format_to(to, "  measured frame in {{T}}: {}\n", pose_text(g.transforms.tool));
  fmt::format_to(to, "  position RMS without registration: calibration {:.3f} mm",
                 1e3 * g.calibration_unregistered.position.rms);
  if (g.verification_unregistered)
    fmt::format_to(to, ", verification {:.3f} mm", 1e3 * g.verification_unregistered->position.rms);
  fmt::format_to(to, "; 'before' below is with registration only\n");
}

void add_rows(Text& out, std::string_view set, const SetReport& r) {
  const auto row = [&](std::string_view label, std::string_view when, const SetStatistics& s) {
    std::string orientation = "       -        -        -";
    if (s.orientation)
      orientation = fmt::format("{:8.4f} {:8.4f} {:8.4f}", s.orientation->mean * 1e3, s.orientation->max * 1e3,
                                s.orientation->rms * 1e3);
    fmt::format_to(std::back_inserter(out), "{:<13}{:>6} {:<7}{:9.4f} {:8.4f} {:8.4f}   {}\n", label,
                   when == "before" ? fmt::format("{}", r.poses) : "", when, s.position.mean * 1e3,
                   s.position.max * 1e3, s.position.rms * 1e3, orientation);
  };
  row(set, "before", r.before_stats);
  row("", "after", r.after_stats);
}

void add_bad_poses(std::vector<std::string>& warnings, const SetReport& set) {
  for (const BadPose& b : set.bad_poses)
    warnings.push_back(fmt::format(
        "{}:{}: pose {}: bad pose: its points are {:.4f} mm RMS from the body's shape, more than {}x the median and {} "
        "sigma above it (a marker lost, swapped or moved?)",
        set.file, b.line, b.index + 1, 1e3 * b.rigidity, kBadPoseMedianFactor, kBadPoseSigmas));
}

void add_outliers(std::vector<std::string>& warnings, const SetReport& set) {
  for (const Outlier& o : set.outliers) {
    std::string errors = fmt::format("{:.4f} mm", 1e3 * o.position);
    if (set.kind != MeasurementKind::point) errors += fmt::format(" and {:.4f} mrad", 1e3 * o.orientation);
    warnings.push_back(fmt::format("{}:{}: pose {}: outlier: {} after calibration, {:.1f} robust sigmas (Huber weight "
                                   "{:.2f}); a bad measurement, or a pose the model cannot reach",
                                   set.file, o.line, o.index + 1, errors, o.scales, o.weight));
  }
}

/// An error over its expected value, when both are there.
std::optional<double> ratio(double value, std::optional<double> floor, std::optional<double> noise) {
  if (!floor || !noise || !(std::hypot(*floor, *noise) > 0)) return std::nullopt;
  return value / std::hypot(*floor, *noise);
}

}  // namespace

std::optional<double> CalibrationResult::excess() const {
  if (!floor) return std::nullopt;
  const bool held_out = floor->configurations == "verification" && verification;
  if (!held_out && identification.sigma_estimated) return std::nullopt;  // judged by what it was estimated from
  const SetStatistics& after = held_out ? verification->after_stats : calibration.after_stats;
  std::optional<double> r = ratio(after.position.rms, floor->floor.position_rms, floor->noise.position_rms);
  if (after.orientation)
    if (const auto o = ratio(after.orientation->rms, floor->floor.orientation_rms, floor->noise.orientation_rms))
      r = std::max(r.value_or(0.0), *o);
  return r;
}

std::string CalibrationResult::brief_report() const {
  const IdentificationResult& id = identification;
  const std::size_t updates = id.iterations.empty() ? 0 : id.iterations.size() - 1;
  return fmt::format("{}: {} parameters, method {}, {} after {} iterations ({})", nominal.name, id.identified.size(),
                     method_name(id.method), id.converged ? "converged" : "NOT converged", updates,
                     stop_reason_name(id.stop_reason));
}

std::string CalibrationResult::full_report() const {
  Text out;
  const auto to = std::back_inserter(out);
  if (registration) add_registration(out, *registration, calibration.kind);
  fmt::format_to(to, "{}\n", brief_report());
  fmt::format_to(to, "{:<13}{:>6} {:<7}{:>27}   {:>26}\n", "", "", "", "position (mm)", "orientation (mrad)");
  fmt::format_to(to, "{:<13}{:>6} {:<7}{:>9} {:>8} {:>8}   {:>8} {:>8} {:>8}\n", "set", "poses", "", "mean", "max",
                 "rms", "mean", "max", "rms");
  add_rows(out, "calibration", calibration);
  if (verification) add_rows(out, "verification", *verification);
  return fmt::to_string(out);
}

std::vector<std::string> CalibrationResult::warnings() const {
  std::vector<std::string> w;
  if (!identification.converged)
    w.push_back(fmt::format("not converged after {} iterations; the result is the last iterate",
                            identification.iterations.size() - 1));
  for (const UnidentifiableCombination& u : identification.identifiability.unidentifiable) {
    std::string terms;
    for (const auto& [k, weight] : u.terms)
      terms +=
          fmt::format("{}{:.3f} {}", terms.empty() ? "" : " ", weight, parameter_names[static_cast<std::size_t>(k)]);
    w.push_back(fmt::format("the data does not determine the combination [{}]; it stays nominal{}", terms,
                            u.hint.empty() ? "" : fmt::format(" ({})", u.hint)));
  }
  add_bad_poses(w, calibration);
  if (verification) add_bad_poses(w, *verification);
  add_outliers(w, calibration);
  if (verification) add_outliers(w, *verification);
  if (const std::optional<double> e = excess(); e && *e > kExcessRatio)
    w.push_back(fmt::format(
        "the {} residuals after calibration are {:.1f} times what the statistical floor and the measurement noise "
        "explain: the model misses something the data hold (joint compliance, a payload, a wrong joint type, "
        "thermal drift), or the data hold errors that the data check does not name",
        floor->configurations, *e));
  if (compliance)
    for (std::string& c : compliance_warnings(*compliance, calibrated)) w.push_back(std::move(c));
  return w;
}

}  // namespace poecal
