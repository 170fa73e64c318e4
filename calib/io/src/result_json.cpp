#include "poecal/io/result_json.hpp"
#include "poecal/core/rigid_body.hpp"

#include "reference_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace poecal {

namespace {

using Json = nlohmann::ordered_json;

Json summary_json(const ErrorSummary& s) { return {{"mean", s.mean}, {"max", s.max}, {"rms", s.rms}}; }

Json stats_json(const SetStatistics& s) {
  Json j{{"position_m", summary_json(s.position)}};
  if (s.orientation) j["orientation_rad"] = summary_json(*s.orientation);
  return j;
}

Json per_pose_json(const PoseErrors& e) {
  Json j{{"position_m", e.position}};
  if (!e.orientation.empty()) j["orientation_rad"] = e.orientation;
  return j;
}

/// The per-pose rigidity residuals and the bad poses of rigid_body.hpp's rule.
Json rigidity_json(const SetReport& r) {
  Json bad = Json::array();
  for (const BadPose& b : r.bad_poses) bad.push_back({{"index", b.index}, {"line", b.line}, {"rigidity_m", b.rigidity}});
  return {{"per_pose_m", r.rigidity},
          {"rule",
           {{"median_factor", kBadPoseMedianFactor},
            {"sigmas", kBadPoseSigmas},
            {"floor_m", kBadPoseFloor},
            {"threshold_m", bad_pose_threshold(r.rigidity)}}},
          {"bad_poses", bad}};
}

Json set_json(const SetReport& r) {
  Json j{{"file", r.file},
         {"kind", kind_name(r.kind)},
         {"poses", r.poses},
         {"before", stats_json(r.before_stats)},
         {"after", stats_json(r.after_stats)},
         {"per_pose", {{"before", per_pose_json(r.before)}, {"after", per_pose_json(r.after)}}}};
  if (!r.rigidity.empty()) j["rigidity"] = rigidity_json(r);
  return j;
}

/// JSON has no infinity: a singular Jacobian's condition number is null.
Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json observability_json(const Observability& o) {
  return {{"singular_values", std::vector<double>(o.singular_values.begin(), o.singular_values.end())},
          {"rank", o.rank},
          {"condition_number", finite_or_null(o.condition_number)},
          {"o1", o.o1},
          {"o5", o.o5},
          {"log_det", finite_or_null(o.log_det)}};
}

/// Standard deviations by parameter name, and the strongly correlated pairs.
Json covariance_json(const Identifiability& id, const std::vector<int>& identified, const std::vector<std::string>& names) {
  Json sd = Json::object();
  for (std::size_t j = 0; j < identified.size() && j < static_cast<std::size_t>(id.standard_deviations.size()); ++j)
    sd[names[static_cast<std::size_t>(identified[j])]] = id.standard_deviations[static_cast<Eigen::Index>(j)];
  Json correlations = Json::array();
  for (const Correlation& c : id.correlations)
    correlations.push_back({{"first", names[static_cast<std::size_t>(c.i)]},
                            {"second", names[static_cast<std::size_t>(c.j)]},
                            {"rho", c.rho}});
  return {{"standard_deviations", sd}, {"correlations", correlations}};
}

Json identifiability_json(const Identifiability& id, const std::vector<int>& identified,
                          const std::vector<std::string>& names) {
  Json unidentifiable = Json::array();
  for (const UnidentifiableCombination& u : id.unidentifiable) {
    Json terms = Json::array();
    for (const auto& [k, w] : u.terms) terms.push_back({{"parameter", names[static_cast<std::size_t>(k)]}, {"weight", w}});
    unidentifiable.push_back({{"singular_value", u.singular_value}, {"terms", terms}, {"hint", u.hint}});
  }
  const Json covariance = covariance_json(id, identified, names);
  return {{"rank", id.rank},
          {"condition_number", finite_or_null(id.condition_number)},
          {"singular_values", std::vector<double>(id.singular_values.begin(), id.singular_values.end())},
          {"unidentifiable", unidentifiable},
          {"column_scaled", observability_json(id.scaled)},
          {"standard_deviations", covariance["standard_deviations"]},
          {"correlation_threshold", kStrongCorrelation},
          {"correlations", covariance["correlations"]}};
}

Json iterations_json(const std::vector<IterationRecord>& iterations) {
  Json a = Json::array();
  for (const IterationRecord& r : iterations) {
    Json j{{"index", r.index}, {"position_rms_m", r.position_rms}};
    if (r.orientation_rms) j["orientation_rms_rad"] = *r.orientation_rms;
    a.push_back(j);
  }
  return a;
}

Json vec3_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

Vec3 axis_direction(const Joint& j) {
  return j.type == JointType::revolute ? Vec3(j.twist.head<3>()) : Vec3(j.twist.tail<3>());
}

Json axis_json(const Joint& j) {
  Json a{{"direction", vec3_json(axis_direction(j))}};
  if (j.type == JointType::revolute) a["point"] = vec3_json(joint_axis_point(j));
  return a;
}

/// Each joint axis of both models in {S}, with the angle between their
/// directions and, for revolute joints, the distance from the nominal axis
/// point to the calibrated axis.
Json axes_json(const Model& nominal, const Model& calibrated) {
  Json axes = Json::array();
  for (std::size_t i = 0; i < nominal.joints.size(); ++i) {
    const Joint& n = nominal.joints[i];
    const Joint& c = calibrated.joints[i];
    const Vec3 wn = axis_direction(n), wc = axis_direction(c);
    Json a{{"joint", i + 1},
           {"type", n.type == JointType::revolute ? "revolute" : "prismatic"},
           {"nominal", axis_json(n)},
           {"calibrated", axis_json(c)},
           {"angle_rad", std::atan2(wn.cross(wc).norm(), wn.dot(wc))}};
    if (n.type == JointType::revolute) {
      const Vec3 d = joint_axis_point(n) - joint_axis_point(c);
      a["distance_m"] = (d - d.dot(wc) * wc).norm();
    }
    axes.push_back(a);
  }
  return axes;
}

Json pose_json(const SE3& g) {
  const Vec4 q = quaternion_from_rotation(g.R);
  return {{"position_m", vec3_json(g.p)}, {"quaternion_wxyz", {q[0], q[1], q[2], q[3]}}};
}

/// base: {S} in the measurement frame; tool: the measured frame in the model's {T}.
Json registration_json(const RegistrationReport& r, MeasurementKind kind) {
  Json tool = pose_json(r.transforms.tool);
  if (kind == MeasurementKind::point) tool = {{"position_m", vec3_json(r.transforms.tool.p)}};
  return {{"requested", r.requested},
          {"iterations", r.transforms.iterations},
          {"base", pose_json(r.transforms.base)},
          {"tool", tool}};
}

/// The robust method's Huber threshold and the poses it down-weighted, lowest weight first.
Json robust_json(const RobustWeights& r) {
  Json down = Json::array();
  for (const RobustWeights::Pose& p : r.downweighted)
    down.push_back({{"pose", p.pose}, {"line", p.line}, {"weight", p.weight}});
  return {{"threshold", r.threshold}, {"downweighted", down}};
}

/// The predicted verification error (METHOD.md, The statistical floor).
Json floor_json(const FloorReport& f) {
  Json j{{"configurations", f.configurations}, {"poses", f.poses}, {"position_rms_m", f.floor.position_rms}};
  if (f.floor.orientation_rms) j["orientation_rms_rad"] = *f.floor.orientation_rms;
  Json noise{{"position_rms_m", f.noise.position_rms}};
  if (f.noise.orientation_rms) noise["orientation_rms_rad"] = *f.noise.orientation_rms;
  j["measurement_noise"] = noise;
  return j;
}

}  // namespace

std::string result_to_json(const CalibrationResult& r, const std::vector<RenderRecord>& render_records,
                           const std::vector<Reference>& references) {
  const IdentificationResult& id = r.identification;
  std::vector<bool> identified(static_cast<std::size_t>(id.eta.size()), false);
  for (int k : id.identified) identified[static_cast<std::size_t>(k)] = true;
  Json noise{{"estimated", id.sigma_estimated}, {"position_m", id.sigma_position}};
  if (id.sigma_orientation) noise["orientation_rad"] = *id.sigma_orientation;

  Json j;
  j["schema"] = "poecal.result/1";
  j["robot"] = {{"name", r.nominal.name},
                {"dof", r.nominal.dof()},
                {"revolute", r.nominal.revolute_count()},
                {"prismatic", r.nominal.prismatic_count()}};
  j["method"] = method_name(id.method);
  j["parameter_count"] = id.identified.size();
  j["converged"] = id.converged;
  j["stop_reason"] = stop_reason_name(id.stop_reason);
  j["iterations"] = iterations_json(id.iterations);
  j["calibration"] = set_json(r.calibration);
  if (r.verification) j["verification"] = set_json(*r.verification);
  j["identifiability"] = identifiability_json(id.identifiability, id.identified, r.parameter_names);
  j["noise"] = noise;
  if (id.robust) j["robust"] = robust_json(*id.robust);
  if (r.floor) j["floor"] = floor_json(*r.floor);
  j["parameters"] = {{"eta", std::vector<double>(id.eta.begin(), id.eta.end())},
                     {"names", r.parameter_names},
                     {"identified", identified}};
  j["axes"] = axes_json(r.nominal, r.calibrated);
  if (r.registration) {
    j["registration"] = registration_json(*r.registration, r.calibration.kind);
    j["calibration"]["before_unregistered"] = stats_json(r.registration->calibration_unregistered);
    if (r.verification && r.registration->verification_unregistered)
      j["verification"]["before_unregistered"] = stats_json(*r.registration->verification_unregistered);
  }
  if (!references.empty()) j["references"] = detail::references_json(references);
  if (!render_records.empty()) {
    Json renders = Json::array();
    for (const RenderRecord& f : render_records) {
      Json legend = Json::array();
      for (const ColorKey& e : f.legend) legend.push_back({{"label", e.label}, {"color", e.color}});
      renders.push_back({{"file", f.file},
                         {"title", f.title},
                         {"caption", f.caption},
                         {"magnification", f.magnification},
                         {"legend", legend}});
    }
    j["renders"] = renders;
  }
  return j.dump(2) + "\n";
}

}  // namespace poecal
