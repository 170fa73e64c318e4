#include "poecal/reports/result_data.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace poecal::reports {

namespace {

using Json = nlohmann::json;

ErrorSummary summary_from(const Json& j) {
  return {j.at("mean").get<double>(), j.at("max").get<double>(), j.at("rms").get<double>()};
}

SetStatistics stats_from(const Json& j) {
  SetStatistics s{summary_from(j.at("position_m")), std::nullopt};
  if (j.contains("orientation_rad")) s.orientation_rad = summary_from(j.at("orientation_rad"));
  return s;
}

PoseErrors pose_errors_from(const Json& j) {
  PoseErrors e{j.at("position_m").get<std::vector<double>>(), {}};
  if (j.contains("orientation_rad")) e.orientation_rad = j.at("orientation_rad").get<std::vector<double>>();
  return e;
}

SetResult set_from(const Json& j) {
  SetResult s;
  s.file = j.value("file", "");
  s.kind = j.value("kind", "");
  s.poses = j.at("poses").get<int>();
  s.before = stats_from(j.at("before"));
  s.after = stats_from(j.at("after"));
  s.per_pose_before = pose_errors_from(j.at("per_pose").at("before"));
  s.per_pose_after = pose_errors_from(j.at("per_pose").at("after"));
  if (j.contains("before_unregistered")) s.before_unregistered = stats_from(j.at("before_unregistered"));
  if (j.contains("rigidity")) {
    const Json& g = j.at("rigidity");
    s.rigidity_m = g.at("per_pose_m").get<std::vector<double>>();
    s.rigidity_threshold_m = g.at("rule").at("threshold_m").get<double>();
    for (const Json& b : g.at("bad_poses"))
      s.bad_poses.push_back({b.at("index").get<int>(), b.at("line").get<int>(), b.at("rigidity_m").get<double>()});
  }
  return s;
}

Identifiability identifiability_from(const Json& j) {
  Identifiability id;
  id.rank = j.at("rank").get<int>();
  if (!j.at("condition_number").is_null()) id.condition_number = j.at("condition_number").get<double>();
  id.singular_values = j.at("singular_values").get<std::vector<double>>();
  for (const Json& u : j.value("unidentifiable", Json::array())) {
    UnidentifiableCombination c{u.at("singular_value").get<double>(), {}, {}};
    for (const Json& t : u.at("terms")) c.terms.emplace_back(t.at("parameter").get<std::string>(), t.at("weight").get<double>());
    c.hint = u.value("hint", "");
    id.unidentifiable.push_back(std::move(c));
  }
  if (j.contains("column_scaled")) {
    const Json& s = j.at("column_scaled");
    ColumnScaled c{std::nullopt, s.at("o1").get<double>(), s.at("o5").get<double>()};
    if (!s.at("condition_number").is_null()) c.condition_number = s.at("condition_number").get<double>();
    id.column_scaled = c;
  }
  for (const Json& c : j.value("correlations", Json::array()))
    id.correlations.push_back({c.at("first").get<std::string>(), c.at("second").get<std::string>(), c.at("rho").get<double>()});
  id.correlation_threshold = j.value("correlation_threshold", 0.95);
  return id;
}

/// Names and flags are newer than eta in the schema: derive them if absent.
Parameters parameters_from(const Json& j) {
  Parameters p;
  p.eta = j.at("eta").get<std::vector<double>>();
  if (j.contains("names")) p.names = j.at("names").get<std::vector<std::string>>();
  for (std::size_t k = p.names.size(); k < p.eta.size(); ++k) p.names.push_back(fmt::format("eta {}", k + 1));
  if (j.contains("identified")) p.identified = j.at("identified").get<std::vector<bool>>();
  p.identified.resize(p.eta.size(), true);
  return p;
}

std::array<double, 3> vec3_from(const Json& j) { return j.get<std::array<double, 3>>(); }

JointAxisPair axis_from(const Json& j) {
  JointAxisPair a;
  a.joint = j.at("joint").get<int>();
  a.type = j.at("type").get<std::string>();
  a.nominal_direction = vec3_from(j.at("nominal").at("direction"));
  a.calibrated_direction = vec3_from(j.at("calibrated").at("direction"));
  if (j.at("nominal").contains("point")) a.nominal_point = vec3_from(j.at("nominal").at("point"));
  if (j.at("calibrated").contains("point")) a.calibrated_point = vec3_from(j.at("calibrated").at("point"));
  a.angle_rad = j.at("angle_rad").get<double>();
  if (j.contains("distance_m")) a.distance_m = j.at("distance_m").get<double>();
  return a;
}

Noise noise_from(const Json& j) {
  Noise n;
  n.estimated = j.value("estimated", false);
  if (j.contains("position_m")) n.position_m = j.at("position_m").get<double>();
  if (j.contains("orientation_rad")) n.orientation_rad = j.at("orientation_rad").get<double>();
  return n;
}

RegistrationInfo registration_from(const Json& j) {
  RegistrationInfo g;
  g.requested = j.value("requested", false);
  g.base_position = j.at("base").at("position_m").get<std::array<double, 3>>();
  g.base_quaternion = j.at("base").at("quaternion_wxyz").get<std::array<double, 4>>();
  g.tool_position = j.at("tool").at("position_m").get<std::array<double, 3>>();
  if (j.at("tool").contains("quaternion_wxyz"))
    g.tool_quaternion = j.at("tool").at("quaternion_wxyz").get<std::array<double, 4>>();
  return g;
}

FloorInfo floor_from(const Json& j) {
  FloorInfo f;
  f.configurations = j.at("configurations").get<std::string>();
  f.poses = j.value("poses", 0);
  f.position_rms_m = j.at("position_rms_m").get<double>();
  if (j.contains("orientation_rms_rad")) f.orientation_rms_rad = j.at("orientation_rms_rad").get<double>();
  if (j.contains("measurement_noise")) {
    const Json& n = j.at("measurement_noise");
    f.noise_position_rms_m = n.at("position_rms_m").get<double>();
    if (n.contains("orientation_rms_rad")) f.noise_orientation_rms_rad = n.at("orientation_rms_rad").get<double>();
  }
  return f;
}

RobustInfo robust_from(const Json& j) {
  RobustInfo r{j.at("threshold").get<double>(), {}};
  for (const Json& p : j.at("downweighted"))
    r.downweighted.push_back({p.at("pose").get<int>(), p.value("line", 0), p.at("weight").get<double>()});
  return r;
}

ResultData result_from(const Json& j) {
  ResultData r;
  const Json& robot = j.at("robot");
  r.robot = {robot.at("name").get<std::string>(), robot.at("dof").get<int>(), robot.value("revolute", 0),
             robot.value("prismatic", 0)};
  r.method = j.at("method").get<std::string>();
  r.parameter_count = j.at("parameter_count").get<int>();
  r.converged = j.at("converged").get<bool>();
  r.stop_reason = j.value("stop_reason", "");
  for (const Json& it : j.at("iterations")) {
    IterationRecord rec{it.at("index").get<int>(), it.at("position_rms_m").get<double>(), std::nullopt};
    if (it.contains("orientation_rms_rad")) rec.orientation_rms_rad = it.at("orientation_rms_rad").get<double>();
    r.iterations.push_back(rec);
  }
  r.calibration = set_from(j.at("calibration"));
  if (j.contains("verification")) r.verification = set_from(j.at("verification"));
  r.identifiability = identifiability_from(j.at("identifiability"));
  if (j.contains("noise")) r.noise = noise_from(j.at("noise"));
  r.parameters = parameters_from(j.at("parameters"));
  for (const Json& a : j.value("axes", Json::array())) r.axes.push_back(axis_from(a));
  for (const Json& f : j.value("renders", Json::array())) {
    RenderRecord render{f.at("file").get<std::string>(), f.at("title").get<std::string>(),
                        f.at("caption").get<std::string>(), f.value("magnification", 1.0), {}};
    for (const Json& e : f.value("legend", Json::array()))
      render.legend.push_back({e.at("label").get<std::string>(), e.at("color").get<std::string>()});
    r.renders.push_back(std::move(render));
  }
  if (j.contains("registration")) r.registration = registration_from(j.at("registration"));
  if (j.contains("floor")) r.floor = floor_from(j.at("floor"));
  if (j.contains("robust")) r.robust = robust_from(j.at("robust"));
  for (const Json& f : j.value("references", Json::array()))
    r.references.push_back({f.at("label").get<std::string>(), f.at("position_rms_m").get<double>()});
  return r;
}

}  // namespace

ResultData parse_result(std::string_view json_text, std::string_view source) {
  Json j;
  try {
    j = Json::parse(json_text);
  } catch (const Json::parse_error& e) {
    throw ResultFormatError(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
  const std::string schema = j.is_object() ? j.value("schema", "") : "";
  if (schema != "poecal.result/1")
    throw ResultFormatError(fmt::format("{}: expected schema \"poecal.result/1\", found \"{}\"", source, schema));
  try {
    return result_from(j);
  } catch (const Json::exception& e) {
    // nlohmann names the missing key or the wrong type in e.what().
    throw ResultFormatError(fmt::format("{}: {}", source, e.what()));
  }
}

}  // namespace poecal::reports
