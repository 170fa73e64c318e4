#include "compare_data.hpp"

#include "poecal/reports/result_data.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace poecal::reports {

namespace {

using Json = nlohmann::json;

SpreadData spread_from(const Json& j) {
  return {j.at("min").get<double>(),  j.at("q1").get<double>(),   j.at("median").get<double>(),
          j.at("q3").get<double>(),   j.at("max").get<double>(),  j.at("mean").get<double>(),
          j.value("count", 0)};
}

std::optional<SpreadData> optional_spread(const Json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return spread_from(j.at(key));
}

MethodData method_from(const Json& j) {
  MethodData m;
  m.name = j.at("method").get<std::string>();
  m.failed = j.at("failed").get<int>();
  m.converged = j.at("converged").get<int>();
  const Json& v = j.at("verification");
  m.position_rms = spread_from(v.at("position_rms_m"));
  m.orientation_rms = optional_spread(v, "orientation_rms_rad");
  m.floor_ratio = optional_spread(j.at("floor_ratio"), "position");
  m.orientation_floor_ratio = optional_spread(j.at("floor_ratio"), "orientation");
  m.iterations = spread_from(j.at("iterations"));
  for (const Json& it : j.at("convergence")) {
    m.convergence_position.push_back(spread_from(it.at("position_rms_m")));
    if (it.contains("orientation_rms_rad")) m.convergence_orientation.push_back(spread_from(it.at("orientation_rms_rad")));
  }
  return m;
}

Json parse(std::string_view text, std::string_view source, std::string_view schema) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw ResultFormatError(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
  const std::string found = j.is_object() ? j.value("schema", "") : "";
  if (found != schema)
    throw ResultFormatError(fmt::format("{}: expected schema \"{}\", found \"{}\"", source, schema, found));
  return j;
}

CompareData compare_from(const Json& j, const Json& log) {
  CompareData c;
  c.robot = j.at("robot").get<std::string>();
  const Json& s = j.at("settings");
  c.kind = s.at("kind").get<std::string>();
  c.noise_type = s.at("noise").at("type").get<std::string>();
  c.noise_position = s.at("noise").at("position").get<double>();
  c.noise_orientation = s.at("noise").at("orientation").get<double>();
  c.calibration_poses = s.at("calibration_poses").get<int>();
  c.verification_poses = s.at("verification_poses").get<int>();
  c.trials = s.at("trials").get<int>();
  c.seed = s.at("seed").get<std::uint64_t>();
  for (const Json& m : j.at("summary")) c.methods.push_back(method_from(m));
  for (const Json& k : j.at("skipped")) c.skipped.emplace_back(k.at("method").get<std::string>(), k.at("reason").get<std::string>());
  c.before_position = optional_spread(j.at("before"), "position_rms_m");
  c.before_orientation = optional_spread(j.at("before"), "orientation_rms_rad");
  c.floor_position = optional_spread(j.at("floor"), "position_rms_m");
  c.floor_orientation = optional_spread(j.at("floor"), "orientation_rms_rad");
  c.threads = log.at("threads").get<int>();
  c.wall_seconds = log.at("wall_seconds").get<double>();
  for (const Json& m : log.at("methods"))
    for (MethodData& d : c.methods)
      if (d.name == m.at("method").get<std::string>()) d.seconds = spread_from(m.at("seconds"));
  return c;
}

}  // namespace

CompareData parse_compare(std::string_view compare_json, std::string_view run_log_json) {
  const Json j = parse(compare_json, "compare.json", "poecal.compare/1");
  const Json log = parse(run_log_json, "run_log.json", "poecal.compare-run/1");
  try {
    return compare_from(j, log);
  } catch (const Json::exception& e) {
    throw ResultFormatError(fmt::format("compare.json: {}", e.what()));
  }
}

}  // namespace poecal::reports
