// Hand-made documents that the readers accept though the writers would
// write more: the report tests' result.json fixture (before
// column_scaled, floor and the rest) and their compare.json and run log
// (without floor_sigma, max_iterations, the mean and max spreads, totals).
// Copied from poecal's tests/reports so that the record reads what they read.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace poecal::record::test {

inline nlohmann::json older_stats(double scale) {
  return {{"position_m", {{"mean", 1.1 * scale}, {"max", 2.3 * scale}, {"rms", 1.25 * scale}}},
          {"orientation_rad", {{"mean", 1.7 * scale}, {"max", 3.1 * scale}, {"rms", 1.9 * scale}}}};
}

inline nlohmann::json older_per_pose(int n, double scale) {
  nlohmann::json p{{"position_m", nlohmann::json::array()}, {"orientation_rad", nlohmann::json::array()}};
  for (int i = 0; i < n; ++i) {
    p["position_m"].push_back(scale * (1.5 + std::sin(0.7 * i)));
    p["orientation_rad"].push_back(scale * (1.8 + std::cos(0.3 * i)));
  }
  return p;
}

inline nlohmann::json older_set(const std::string& file, int n, double before, double after) {
  return {{"file", file},
          {"kind", "pose"},
          {"poses", n},
          {"before", older_stats(before)},
          {"after", older_stats(after)},
          {"per_pose", {{"before", older_per_pose(n, before)}, {"after", older_per_pose(n, after)}}}};
}

/// A 2-joint robot (one revolute, one prismatic): 4 + 2 + 6 = 12 parameters.
inline nlohmann::json older_result() {
  nlohmann::json j;
  j["schema"] = "poecal.result/1";
  j["robot"] = {{"name", "test-rp"}, {"dof", 2}, {"revolute", 1}, {"prismatic", 1}};
  j["method"] = "ml";
  j["parameter_count"] = 12;
  j["converged"] = true;
  j["stop_reason"] = "step below tolerance";
  j["iterations"] = nlohmann::json::array();
  for (int k = 0; k < 4; ++k)
    j["iterations"].push_back({{"index", k},
                               {"position_rms_m", 4e-3 * std::pow(0.05, k)},
                               {"orientation_rms_rad", 5e-3 * std::pow(0.1, k)}});
  j["calibration"] = older_set("cal.csv", 12, 4.0e-3, 4.0e-5);
  j["verification"] = older_set("ver.csv", 6, 3.0e-3, 5.0e-5);
  nlohmann::json sv = nlohmann::json::array();
  for (int k = 0; k < 12; ++k) sv.push_back(1e5 * std::pow(0.6, k));
  j["identifiability"] = {{"rank", 12},
                          {"condition_number", 1.0 / std::pow(0.6, 11)},
                          {"singular_values", sv},
                          {"unidentifiable", nlohmann::json::array()}};
  j["noise"] = {{"estimated", true}, {"position_m", 2.5e-5}};
  j["parameters"] = {{"eta", {1e-3, -2e-3, 5e-4, -1e-3, 3e-4, -4e-4, 1e-4, 2e-4, -3e-4, 1e-3, 2e-3, -5e-4}},
                     {"names",
                      {"joint 1 a", "joint 1 b", "joint 1 c", "joint 1 d", "joint 2 a", "joint 2 b", "tool phi_x",
                       "tool phi_y", "tool phi_z", "tool t_x", "tool t_y", "tool t_z"}},
                     {"identified", {true, true, true, true, true, true, true, true, true, true, true, false}}};
  j["axes"] = {{{"joint", 1},
                {"type", "revolute"},
                {"nominal", {{"direction", {0, 0, 1}}, {"point", {0, 0, 0.1}}}},
                {"calibrated", {{"direction", {1e-3, -2e-3, 1}}, {"point", {5e-4, -1e-3, 0.1}}}},
                {"angle_rad", 2.236e-3},
                {"distance_m", 1.118e-3}},
               {{"joint", 2},
                {"type", "prismatic"},
                {"nominal", {{"direction", {1, 0, 0}}}},
                {"calibrated", {{"direction", {1, 3e-4, -4e-4}}}},
                {"angle_rad", 5e-4}}};
  return j;
}

/// A spread around `median` (quartiles at +-10%, extremes at +-30%).
inline nlohmann::ordered_json older_spread(double median, int count = 4) {
  return {{"count", count},     {"min", 0.7 * median}, {"q1", 0.9 * median}, {"median", median},
          {"q3", 1.1 * median}, {"max", 1.3 * median}, {"mean", median}};
}

inline nlohmann::ordered_json older_method(const std::string& name, double position) {
  nlohmann::ordered_json convergence = nlohmann::ordered_json::array();
  for (int k = 0; k < 3; ++k)
    convergence.push_back({{"index", k},
                           {"position_rms_m", older_spread(k == 0 ? 6e-3 : position)},
                           {"orientation_rms_rad", older_spread(8e-3)}});
  return {{"method", name},
          {"failed", 0},
          {"converged", 4},
          {"verification", {{"position_rms_m", older_spread(position)}, {"orientation_rms_rad", older_spread(3e-3)}}},
          {"floor_ratio", {{"position", older_spread(position / 4e-4)}, {"orientation", older_spread(1.5)}}},
          {"iterations", older_spread(4)},
          {"convergence", convergence}};
}

inline nlohmann::ordered_json older_compare() {
  return {{"schema", "poecal.compare/1"},
          {"robot", "kr500"},
          {"settings",
           {{"kind", "pose"},
            {"noise", {{"type", "gauss"}, {"position", 5e-4}, {"orientation", 5e-3}}},
            {"calibration_poses", 50},
            {"verification_poses", 20},
            {"trials", 4},
            {"seed", 1}}},
          {"methods", {"tim", "ml"}},
          {"skipped", nlohmann::ordered_json::array({{{"method", "mim"}, {"reason", "point data has none"}}})},
          {"before", {{"position_rms_m", older_spread(5.5e-3)}, {"orientation_rms_rad", older_spread(4e-3)}}},
          {"floor", {{"position_rms_m", older_spread(3.8e-4)}, {"orientation_rms_rad", older_spread(1.7e-3)}}},
          {"summary", {older_method("tim", 4.5e-3), older_method("ml", 3.6e-4)}},
          {"trials", nlohmann::ordered_json::array()}};
}

inline nlohmann::ordered_json older_run_log() {
  nlohmann::ordered_json methods = nlohmann::ordered_json::array();
  for (const char* m : {"tim", "ml"}) methods.push_back({{"method", m}, {"seconds", older_spread(0.012)}});
  return {{"schema", "poecal.compare-run/1"}, {"threads", 2}, {"wall_seconds", 1.5}, {"methods", methods}};
}

}  // namespace poecal::record::test
