// Small hand-made result.json documents for the report tests: the values
// follow simple formulas so that a test can predict what the report prints.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace poecal::reports::test {

struct FixtureOptions {
  int calibration_poses = 12;
  int verification_poses = 6;  // 0: no verification set
  bool orientation = true;     // false: point data
};

inline nlohmann::json stats(double scale, bool orientation) {
  nlohmann::json s{{"position_m", {{"mean", 1.1 * scale}, {"max", 2.3 * scale}, {"rms", 1.25 * scale}}}};
  if (orientation) s["orientation_rad"] = {{"mean", 1.7 * scale}, {"max", 3.1 * scale}, {"rms", 1.9 * scale}};
  return s;
}

inline nlohmann::json per_pose(int n, double scale, bool orientation) {
  nlohmann::json p{{"position_m", nlohmann::json::array()}};
  if (orientation) p["orientation_rad"] = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    p["position_m"].push_back(scale * (1.5 + std::sin(0.7 * i)));
    if (orientation) p["orientation_rad"].push_back(scale * (1.8 + std::cos(0.3 * i)));
  }
  return p;
}

inline nlohmann::json set(const std::string& file, int n, double before, double after, bool orientation) {
  return {{"file", file},
          {"kind", orientation ? "pose" : "point"},
          {"poses", n},
          {"before", stats(before, orientation)},
          {"after", stats(after, orientation)},
          {"per_pose", {{"before", per_pose(n, before, orientation)}, {"after", per_pose(n, after, orientation)}}}};
}

/// A 2-joint robot (one revolute, one prismatic): 4 + 2 + 6 = 12 parameters.
inline nlohmann::json fixture(const FixtureOptions& o = {}) {
  nlohmann::json j;
  j["schema"] = "poecal.result/1";
  j["robot"] = {{"name", "test-rp"}, {"dof", 2}, {"revolute", 1}, {"prismatic", 1}};
  j["method"] = "ml";
  j["parameter_count"] = 12;
  j["converged"] = true;
  j["stop_reason"] = "step below tolerance";
  j["iterations"] = nlohmann::json::array();
  for (int k = 0; k < 4; ++k) {
    nlohmann::json it{{"index", k}, {"position_rms_m", 4e-3 * std::pow(0.05, k)}};
    if (o.orientation) it["orientation_rms_rad"] = 5e-3 * std::pow(0.1, k);
    j["iterations"].push_back(it);
  }
  j["calibration"] = set("cal.csv", o.calibration_poses, 4.0e-3, 4.0e-5, o.orientation);
  if (o.verification_poses > 0) j["verification"] = set("ver.csv", o.verification_poses, 3.0e-3, 5.0e-5, o.orientation);
  nlohmann::json sv = nlohmann::json::array();
  for (int k = 0; k < 12; ++k) sv.push_back(1e5 * std::pow(0.6, k));
  j["identifiability"] = {{"rank", 12}, {"condition_number", 1.0 / std::pow(0.6, 11)}, {"singular_values", sv},
                          {"unidentifiable", nlohmann::json::array()}};
  j["noise"] = {{"estimated", true}, {"position_m", 2.5e-5}};
  j["parameters"] = {
      {"eta", {1e-3, -2e-3, 5e-4, -1e-3, 3e-4, -4e-4, 1e-4, 2e-4, -3e-4, 1e-3, 2e-3, -5e-4}},
      {"names", {"joint 1 a", "joint 1 b", "joint 1 c", "joint 1 d", "joint 2 a", "joint 2 b", "tool phi_x",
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

}  // namespace poecal::reports::test
