// Internal: the keys of result.json, in file order, once for the writer and
// the reader. Kinds of key: field (required), optional (absent <-> nullopt),
// nullable (null <-> nullopt, absent read as nullopt), defaulted (written
// always, older files may lack it), unless_empty (a list written only when
// not empty), object (a nested object of the same struct's members).
#pragma once

#include "describe_statistics.hpp"

#include "poecal/record/result_json.hpp"
#include "poecal/record/result_record.hpp"

namespace poecal::record {

/// The names ("eta K") and flags (identified) of files older than them; also
/// pads lists shorter than eta, as the report has always read them.
void derive_missing_parameters(Parameters& p);

template <class Io>
void describe(Io& io, PoseErrors& e) {
  io.field("position_m", e.position_m);
  io.unless_empty("orientation_rad", e.orientation_rad);
  io.unless_empty(kPositionVectorKey, e.position_vector_m);
}

template <class Io>
void describe(Io& io, BadPose& b) {
  io.field("index", b.index);
  io.field("line", b.line);
  io.field("rigidity_m", b.rigidity_m);
}

template <class Io>
void describe(Io& io, BadPoseRule& r) {
  io.defaulted("median_factor", r.median_factor);
  io.defaulted("sigmas", r.sigmas);
  io.defaulted("floor_m", r.floor_m);
  io.field("threshold_m", r.threshold_m);
}

template <class Io>
void describe(Io& io, Rigidity& r) {
  io.field("per_pose_m", r.per_pose_m);
  io.field("rule", r.rule);
  io.field("bad_poses", r.bad_poses);
}

template <class Io>
void describe(Io& io, SetUnits& u) {
  io.field("length", u.length);
  io.field("angle", u.angle);
  io.unless_empty("columns", u.columns);
}

template <class Io>
void describe(Io& io, Outlier& o) {
  io.field("pose", o.pose);
  io.field("line", o.line);
  io.field("position_m", o.position_m);
  io.optional("orientation_rad", o.orientation_rad);
  io.field("scales", o.scales);
  io.field("weight", o.weight);
}

template <class Io>
void describe(Io& io, Outliers& o) {
  io.field("scales", o.scales);
  io.field("weight", o.weight);
  io.field("poses", o.poses);
}

template <class Io>
void describe(Io& io, FloorInfo::Excess& e) {
  io.field("ratio", e.ratio);
  io.field("threshold", e.threshold);
}

template <class Io>
void describe(Io& io, RepresentativePose& r) {
  io.field("pose", r.pose);
  io.field("joints", r.joints);
}

template <class Io>
void describe(Io& io, SetResult& s) {
  io.defaulted("file", s.file);
  io.defaulted("kind", s.kind);
  io.optional("units", s.units);
  io.field("poses", s.poses);
  io.field("before", s.before);
  io.field("after", s.after);
  io.object("per_pose", [&s](auto& p) {
    p.field("before", s.per_pose_before);
    p.field("after", s.per_pose_after);
    p.unless_empty(kMeasuredPositionKey, s.measured_position_m);
  });
  io.optional(kRepresentativePoseKey, s.representative_pose);
  io.optional("rigidity", s.rigidity);
  io.optional("outliers", s.outliers);
  // Last: the writer appends it once the registration is known.
  io.optional("before_unregistered", s.before_unregistered);
}

template <class Io>
void describe(Io& io, Term& t) {
  io.field("parameter", t.parameter);
  io.field("weight", t.weight);
}

template <class Io>
void describe(Io& io, UnidentifiableCombination& u) {
  io.field("singular_value", u.singular_value);
  io.field("terms", u.terms);
  io.defaulted("hint", u.hint);
}

template <class Io>
void describe(Io& io, ColumnScaled& c) {
  io.defaulted("singular_values", c.singular_values);
  io.defaulted("rank", c.rank);
  io.nullable("condition_number", c.condition_number);
  io.field("o1", c.o1);
  io.field("o5", c.o5);
  io.nullable("log_det", c.log_det);
}

template <class Io>
void describe(Io& io, ParameterCorrelation& c) {
  io.field("first", c.first);
  io.field("second", c.second);
  io.field("rho", c.rho);
}

template <class Io>
void describe(Io& io, Identifiability& id) {
  io.field("rank", id.rank);
  io.nullable("condition_number", id.condition_number);
  io.field("singular_values", id.singular_values);
  io.defaulted("unidentifiable", id.unidentifiable);
  io.optional("column_scaled", id.column_scaled);
  io.defaulted("standard_deviations", id.standard_deviations);
  io.defaulted("correlation_threshold", id.correlation_threshold, 0.95);
  io.defaulted("correlations", id.correlations);
}

template <class Io>
void describe(Io& io, Noise& n) {
  io.defaulted("estimated", n.estimated);
  io.optional("position_m", n.position_m);
  io.optional("orientation_rad", n.orientation_rad);
}

template <class Io>
void describe(Io& io, RobustInfo::Pose& p) {
  io.field("pose", p.pose);
  io.defaulted("line", p.line);
  io.field("weight", p.weight);
}

template <class Io>
void describe(Io& io, RobustInfo& r) {
  io.field("threshold", r.threshold);
  io.field("downweighted", r.downweighted);
}

template <class Io>
void describe(Io& io, ComplianceInfo::Joint& j) {
  io.field("joint", j.joint);
  io.field("name", j.name);
  io.field("unit", j.unit);
  io.field("k", j.k);
  io.field("standard_deviation", j.standard_deviation);
  io.field("jackknife_deviation", j.jackknife_deviation);
  io.field("significant", j.significant);
  io.field("load_range", j.load_range);
  io.field("deflection_range", j.deflection_range);
  io.field("correlation_before", j.correlation_before);
  io.field("correlation_after", j.correlation_after);
}

template <class Io>
void describe(Io& io, ComplianceInfo::MassEstimate& e) {
  io.field("standard_deviation_kg", e.standard_deviation_kg);
  io.field("jackknife_deviation_kg", e.jackknife_deviation_kg);
  io.field("significant", e.significant);
}

template <class Io>
void describe(Io& io, ComplianceInfo::Payload& p) {
  io.field("mass_kg", p.mass_kg);
  io.field("centre_m", p.centre_m);
  io.optional("estimate", p.estimate);
}

template <class Io>
void describe(Io& io, ComplianceInfo& c) {
  io.field("gravity_m_s2", c.gravity_m_s2);
  io.optional("payload", c.payload);
  io.field("jackknife_blocks", c.jackknife_blocks);
  io.field("joints", c.joints);
  io.defaulted("left_out", c.left_out);
}

template <class Io>
void describe(Io& io, FloorInfo& f) {
  io.field("configurations", f.configurations);
  io.defaulted("poses", f.poses);
  io.field("position_rms_m", f.position_rms_m);
  io.optional("orientation_rms_rad", f.orientation_rms_rad);
  io.optional("measurement_noise", f.measurement_noise);
  io.optional("excess", f.excess);
}

template <class Io>
void describe(Io& io, Parameters& p) {
  io.field("eta", p.eta);
  io.defaulted("names", p.names);
  io.defaulted("identified", p.identified);
  io.on_read([&p] { derive_missing_parameters(p); });
}

template <class Io>
void describe(Io& io, JointAxisPair& a) {
  io.field("joint", a.joint);
  io.field("type", a.type);
  io.object("nominal", [&a](auto& n) {
    n.field("direction", a.nominal_direction);
    n.optional("point", a.nominal_point);
  });
  io.object("calibrated", [&a](auto& c) {
    c.field("direction", a.calibrated_direction);
    c.optional("point", a.calibrated_point);
  });
  io.field("angle_rad", a.angle_rad);
  io.optional("distance_m", a.distance_m);
}

template <class Io>
void describe(Io& io, RegistrationInfo& g) {
  io.defaulted("requested", g.requested);
  io.defaulted("iterations", g.iterations);
  io.object("base", [&g](auto& b) {
    b.field("position_m", g.base_position);
    b.field("quaternion_wxyz", g.base_quaternion);
  });
  io.object("tool", [&g](auto& t) {
    t.field("position_m", g.tool_position);
    t.optional("quaternion_wxyz", g.tool_quaternion);
  });
}

template <class Io>
void describe(Io& io, RobotInfo& r) {
  io.field("name", r.name);
  io.field("dof", r.dof);
  io.defaulted("revolute", r.revolute);
  io.defaulted("prismatic", r.prismatic);
}

template <class Io>
void describe(Io& io, ColorKey& k) {
  io.field("label", k.label);
  io.field("color", k.color);
}

template <class Io>
void describe(Io& io, RenderRecord& r) {
  io.field("file", r.file);
  io.field("title", r.title);
  io.field("caption", r.caption);
  io.defaulted("magnification", r.magnification, 1.0);
  io.defaulted("legend", r.legend);
}

template <class Io>
void describe(Io& io, Reference& r) {
  io.field("label", r.label);
  io.field("position_rms_m", r.position_rms_m);
}

template <class Io>
void describe(Io& io, CrossValidationInfo::Variant& v) {
  io.field("label", v.label);
  io.field("position_rms_m", v.position_rms_m);
  io.optional("orientation_rms_rad", v.orientation_rms_rad);
  io.field("fold_position_rms_m", v.fold_position_rms_m);
  io.field("failed_folds", v.failed_folds);
}

template <class Io>
void describe(Io& io, CrossValidationInfo& c) {
  io.field("folds", c.folds);
  io.field("seed", c.seed);
  io.field("poses", c.poses);
  io.field("variants", c.variants);
}

template <class Io>
void describe(Io& io, ResultRecord& r) {
  io.schema(kResultSchema);
  io.field("robot", r.robot);
  io.field("method", r.method);
  io.field("parameter_count", r.parameter_count);
  io.field("converged", r.converged);
  io.defaulted("stop_reason", r.stop_reason);
  io.field("iterations", r.iterations);
  io.field("calibration", r.calibration);
  io.optional("verification", r.verification);
  io.field("identifiability", r.identifiability);
  io.defaulted("noise", r.noise);
  io.optional("robust", r.robust);
  io.optional("floor", r.floor);
  io.optional("compliance", r.compliance);
  io.field("parameters", r.parameters);
  io.defaulted("axes", r.axes);
  io.optional("registration", r.registration);
  io.unless_empty("references", r.references);
  io.unless_empty("renders", r.renders);
  io.unless_empty("warnings", r.warnings);
  io.optional("cross_validation", r.cross_validation);
}

}  // namespace poecal::record
