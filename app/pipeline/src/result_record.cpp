#include "poecal/pipeline/result_record.hpp"

#include "poecal/core/rigid_body.hpp"
#include "poecal/record/result_json.hpp"

#include <cmath>

namespace poecal::pipeline {

namespace {

record::ErrorSummary summary_record(const ErrorSummary& s) { return {s.mean, s.max, s.rms}; }

record::SetStatistics statistics_record(const SetStatistics& s) {
  record::SetStatistics r{summary_record(s.position), std::nullopt};
  if (s.orientation) r.orientation_rad = summary_record(*s.orientation);
  return r;
}

record::PoseErrors pose_errors_record(const PoseErrors& e) {
  record::PoseErrors r{e.position, e.orientation};
  for (const Vec3& v : e.position_vector) r.position_vector_m.push_back({v.x(), v.y(), v.z()});
  return r;
}

/// The per-pose rigidity residuals and the bad poses of rigid_body.hpp's rule.
record::Rigidity rigidity_record(const SetReport& r) {
  record::Rigidity g{r.rigidity,
                     {kBadPoseMedianFactor, kBadPoseSigmas, kBadPoseFloor, bad_pose_threshold(r.rigidity)},
                     {}};
  for (const BadPose& b : r.bad_poses)
    g.bad_poses.push_back({static_cast<int>(b.index), static_cast<int>(b.line), b.rigidity});
  return g;
}

record::SetResult set_record(const SetReport& r) {
  record::SetResult s;
  s.file = r.file;
  s.kind = std::string(kind_name(r.kind));
  s.poses = static_cast<int>(r.poses);
  s.before = statistics_record(r.before_stats);
  s.after = statistics_record(r.after_stats);
  s.per_pose_before = pose_errors_record(r.before);
  s.per_pose_after = pose_errors_record(r.after);
  if (!r.rigidity.empty()) s.rigidity = rigidity_record(r);
  if (!r.outliers.empty()) s.outliers = record::Outliers{kOutlierScales, outlier_weight(), {}};
  for (const Outlier& o : r.outliers)
    s.outliers->poses.push_back({static_cast<int>(o.index) + 1, static_cast<int>(o.line), o.position,
                                 r.kind == MeasurementKind::point ? std::nullopt : std::optional<double>(o.orientation),
                                 o.scales, o.weight});
  return s;
}

/// JSON has no infinity: a singular Jacobian's condition number is null, and
/// so it is in the record the report draws from.
std::optional<double> finite(double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; }

std::vector<double> values(const Eigen::VectorXd& v) { return {v.begin(), v.end()}; }

record::ColumnScaled column_scaled_record(const Observability& o) {
  return {values(o.singular_values), o.rank, finite(o.condition_number), o.o1, o.o5, finite(o.log_det)};
}

record::Identifiability identifiability_record(const IdentificationResult& result,
                                               const std::vector<std::string>& names) {
  const Identifiability& id = result.identifiability;
  const auto name = [&names](int k) { return names[static_cast<std::size_t>(k)]; };
  record::Identifiability r;
  r.rank = id.rank;
  r.condition_number = finite(id.condition_number);
  r.singular_values = values(id.singular_values);
  for (const UnidentifiableCombination& u : id.unidentifiable) {
    record::UnidentifiableCombination c{u.singular_value, {}, u.hint};
    for (const auto& [k, w] : u.terms) c.terms.push_back({name(k), w});
    r.unidentifiable.push_back(std::move(c));
  }
  r.column_scaled = column_scaled_record(id.scaled);
  const std::vector<int>& identified = result.identified;
  for (std::size_t j = 0; j < identified.size() && j < static_cast<std::size_t>(id.standard_deviations.size()); ++j)
    r.standard_deviations.emplace_back(name(identified[j]), id.standard_deviations[static_cast<Eigen::Index>(j)]);
  r.correlation_threshold = kStrongCorrelation;
  for (const Correlation& c : id.correlations) r.correlations.push_back({name(c.i), name(c.j), c.rho});
  return r;
}

std::array<double, 3> array3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::array<double, 4> quaternion(const Mat3& R) {
  const Vec4 q = quaternion_from_rotation(R);
  return {q[0], q[1], q[2], q[3]};
}

Vec3 axis_direction(const Joint& j) {
  return j.type == JointType::revolute ? Vec3(j.twist.head<3>()) : Vec3(j.twist.tail<3>());
}

/// Each joint axis of both models in {S}, with the angle between their
/// directions and, for revolute joints, the distance from the nominal axis
/// point to the calibrated axis.
record::JointAxisPair axis_record(std::size_t i, const Joint& n, const Joint& c) {
  const Vec3 wn = axis_direction(n), wc = axis_direction(c);
  record::JointAxisPair a;
  a.joint = static_cast<int>(i + 1);
  a.type = n.type == JointType::revolute ? "revolute" : "prismatic";
  a.nominal_direction = array3(wn);
  a.calibrated_direction = array3(wc);
  a.angle_rad = std::atan2(wn.cross(wc).norm(), wn.dot(wc));
  if (n.type == JointType::revolute) {
    a.nominal_point = array3(joint_axis_point(n));
    a.calibrated_point = array3(joint_axis_point(c));
    const Vec3 d = joint_axis_point(n) - joint_axis_point(c);
    a.distance_m = (d - d.dot(wc) * wc).norm();
  }
  return a;
}

/// base: {S} in the measurement frame; tool: the measured frame in the model's {T}.
record::RegistrationInfo registration_record(const RegistrationReport& r, MeasurementKind kind) {
  record::RegistrationInfo g;
  g.requested = r.requested;
  g.iterations = r.transforms.iterations;
  g.base_position = array3(r.transforms.base.p);
  g.base_quaternion = quaternion(r.transforms.base.R);
  g.tool_position = array3(r.transforms.tool.p);
  if (kind != MeasurementKind::point) g.tool_quaternion = quaternion(r.transforms.tool.R);
  return g;
}

record::RobustInfo robust_record(const RobustWeights& r) {
  record::RobustInfo g{r.threshold, {}};
  for (const RobustWeights::Pose& p : r.downweighted)
    g.downweighted.push_back({static_cast<int>(p.pose), static_cast<int>(p.line), p.weight});
  return g;
}

/// The predicted verification error, and what measurement noise adds to it.
record::ComplianceInfo compliance_record(const ComplianceReport& c, const Model& model) {
  record::ComplianceInfo out;
  out.gravity_m_s2 = array3(c.loading.gravity);
  if (c.loading.payload) out.payload = {{c.loading.payload->mass, array3(c.loading.payload->centre), {}}};
  if (c.payload_mass && out.payload)
    out.payload->estimate = {
        {c.payload_mass->standard_deviation, c.payload_mass->jackknife_deviation, c.payload_mass->significant()}};
  out.jackknife_blocks = c.jackknife_blocks;
  for (const JointCompliance& j : c.joints) {
    const auto i = static_cast<std::size_t>(j.joint);
    out.joints.push_back({j.joint + 1,
                          model.urdf ? model.urdf->joints[i].joint : std::string(),
                          model.joints[i].type == JointType::revolute ? "rad/Nm" : "m/N",
                          j.k,
                          j.standard_deviation,
                          j.jackknife_deviation,
                          j.significant(),
                          {j.load_min, j.load_max},
                          {j.deflection_min, j.deflection_max},
                          j.correlation_before,
                          j.correlation_after});
  }
  for (int j : c.left_out) out.left_out.push_back(j + 1);
  return out;
}

record::FloorInfo floor_record(const FloorReport& f) {
  return {f.configurations,
          static_cast<int>(f.poses),
          f.floor.position_rms,
          f.floor.orientation_rms,
          record::RmsPair{f.noise.position_rms, f.noise.orientation_rms},
          std::nullopt};
}

record::IterationRecord iteration_record(const IterationRecord& r) {
  return {r.index, r.position_rms, r.orientation_rms};
}

void add_registration(record::ResultRecord& record, const CalibrationResult& r) {
  if (!r.registration) return;
  record.registration = registration_record(*r.registration, r.calibration.kind);
  record.calibration.before_unregistered = statistics_record(r.registration->calibration_unregistered);
  if (r.verification && r.registration->verification_unregistered)
    record.verification->before_unregistered = statistics_record(*r.registration->verification_unregistered);
}

}  // namespace

record::ResultRecord result_record(const CalibrationResult& r, const std::vector<record::RenderRecord>& renders,
                                   const std::vector<record::Reference>& references) {
  const IdentificationResult& id = r.identification;
  record::ResultRecord out;
  out.robot = {r.nominal.name, r.nominal.dof(), r.nominal.revolute_count(), r.nominal.prismatic_count()};
  out.method = std::string(method_name(id.method));
  out.parameter_count = static_cast<int>(id.identified.size());
  out.converged = id.converged;
  out.stop_reason = std::string(stop_reason_name(id.stop_reason));
  for (const IterationRecord& it : id.iterations) out.iterations.push_back(iteration_record(it));
  out.calibration = set_record(r.calibration);
  if (r.verification) out.verification = set_record(*r.verification);
  out.identifiability = identifiability_record(id, r.parameter_names);
  out.noise = {id.sigma_estimated, id.sigma_position, id.sigma_orientation};
  if (id.robust) out.robust = robust_record(*id.robust);
  if (r.floor) out.floor = floor_record(*r.floor);
  if (r.compliance) out.compliance = compliance_record(*r.compliance, r.calibrated);
  if (const std::optional<double> e = r.excess(); e && out.floor) out.floor->excess = {{*e, kExcessRatio}};
  out.parameters.eta = values(id.eta);
  out.parameters.names = r.parameter_names;
  out.parameters.identified.assign(static_cast<std::size_t>(id.eta.size()), false);
  for (int k : id.identified) out.parameters.identified[static_cast<std::size_t>(k)] = true;
  for (std::size_t i = 0; i < r.nominal.joints.size(); ++i)
    out.axes.push_back(axis_record(i, r.nominal.joints[i], r.calibrated.joints[i]));
  add_registration(out, r);
  out.references = references;
  out.renders = renders;
  out.warnings = r.warnings();
  return out;
}

std::string result_json(const CalibrationResult& result, const std::vector<record::RenderRecord>& renders,
                        const std::vector<record::Reference>& references) {
  return record::to_json(result_record(result, renders, references));
}

}  // namespace poecal::pipeline
