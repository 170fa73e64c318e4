#include "sample_records.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace poecal::record::test {

namespace {

/// Distinct values, none a whole number (a double written as one would still
/// read back, but distinctness is the point).
class Values {
 public:
  double next() { return 0.001 * static_cast<double>(++n_) + 1e-7; }
  int count() { return 3 + static_cast<int>(++n_); }
  std::string text(std::string_view stem) { return std::string(stem) + " " + std::to_string(++n_); }
  std::vector<double> list(int size) {
    std::vector<double> v;
    for (int i = 0; i < size; ++i) v.push_back(next());
    return v;
  }
  ErrorSummary summary() { return {next(), next(), next()}; }
  SetStatistics stats() { return {summary(), summary()}; }
  SpreadData spread() { return {next(), next(), next(), next(), next(), next(), count()}; }

 private:
  int n_ = 0;
};

Values values;

SetResult full_set(const std::string& file) {
  SetResult s{file, "points", values.count(), values.stats(), values.stats(), {}, {}, {}, {}, {}, {}};
  s.per_pose_before = {values.list(3), values.list(3)};
  s.per_pose_after = {values.list(3), values.list(3)};
  for (PoseErrors* e : {&s.per_pose_before, &s.per_pose_after})
    for (int k = 0; k < 3; ++k) e->position_vector_m.push_back({values.next(), -values.next(), values.next()});
  s.rigidity =
      Rigidity{values.list(3),
               {values.next(), values.next(), values.next(), values.next()},
               {{values.count(), values.count(), values.next()}, {values.count(), values.count(), values.next()}}};
  s.before_unregistered = values.stats();
  s.units = SetUnits{"mm", "deg", {{"q3", "m"}, {"z", "in"}}};
  s.outliers = Outliers{values.next(),
                        values.next(),
                        {{values.count(), values.count(), values.next(), values.next(), values.next(), values.next()},
                         {values.count(), values.count(), values.next(), std::nullopt, values.next(), values.next()}}};
  return s;
}

Identifiability full_identifiability() {
  Identifiability id;
  id.rank = values.count();
  id.condition_number = values.next();
  id.singular_values = values.list(4);
  id.unidentifiable = {{values.next(), {{"joint 1 a", values.next()}, {"tool t_x", -values.next()}}, "move joint 1"},
                       {values.next(), {{"joint 2 c", values.next()}}, ""}};
  id.column_scaled =
      ColumnScaled{values.list(4), values.count(), values.next(), values.next(), values.next(), -values.next()};
  id.standard_deviations = {{"tool t_x", values.next()}, {"joint 1 a", values.next()}, {"joint 1 b", values.next()}};
  id.correlation_threshold = values.next();
  id.correlations = {{"joint 1 a", "tool t_x", -values.next()}, {"joint 1 b", "joint 1 a", values.next()}};
  return id;
}

RegistrationInfo full_registration() {
  return {true,
          values.count(),
          {values.next(), values.next(), values.next()},
          {values.next(), values.next(), values.next()},
          {values.next(), values.next(), values.next(), values.next()},
          std::array<double, 4>{values.next(), values.next(), values.next(), values.next()}};
}

std::vector<JointAxisPair> full_axes() {
  const auto vec3 = [] { return std::array<double, 3>{values.next(), values.next(), values.next()}; };
  return {{1, "revolute", vec3(), vec3(), vec3(), vec3(), values.next(), values.next()},
          {2, "prismatic", vec3(), vec3(), std::nullopt, std::nullopt, values.next(), std::nullopt}};
}

}  // namespace

ResultRecord full_result() {
  ResultRecord r;
  r.robot = {"test-rp", values.count(), values.count(), values.count()};
  r.method = "robust";
  r.parameter_count = values.count();
  r.converged = true;
  r.stop_reason = "rms settled";
  r.iterations = {{0, values.next(), values.next()}, {1, values.next(), values.next()}};
  r.calibration = full_set("cal.csv");
  r.verification = full_set("ver.csv");
  r.identifiability = full_identifiability();
  r.noise = {true, values.next(), values.next()};
  r.robust =
      RobustInfo{values.next(),
                 {{values.count(), values.count(), values.next()}, {values.count(), values.count(), values.next()}}};
  r.floor = FloorInfo{"verification",
                      values.count(),
                      values.next(),
                      values.next(),
                      RmsPair{values.next(), values.next()},
                      FloorInfo::Excess{values.next(), values.next()}};
  r.parameters = {values.list(3), {"joint 1 a", "joint 1 b", "tool t_x"}, {true, false, true}};
  r.axes = full_axes();
  r.registration = full_registration();
  r.references = {{"FIGAROH", values.next()}, {"label = with sign", values.next()}};
  r.renders = {{"figures/a.png",
                "A",
                "caption \"quoted\", ünïcode",
                values.next(),
                {{"nominal", "#999999"}, {"actual", "#d55e00"}}},
               {"figures/b.png", "B", "", values.next(), {}}};
  r.warnings = {"cal.csv:3: pose 2: outlier", "w\u00e4rning \"quoted\""};
  return r;
}

ResultRecord minimal_result() {
  ResultRecord r;
  r.robot = {"ur5", 6, 6, 0};
  r.method = "ml";
  r.parameter_count = 2;
  r.stop_reason = "max iterations";
  r.iterations = {{0, values.next(), std::nullopt}};
  r.calibration = {"p.csv",
                   "point",
                   2,
                   {values.summary(), std::nullopt},
                   {values.summary(), std::nullopt},
                   {values.list(2), {}},
                   {values.list(2), {}},
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   {}};
  r.identifiability.rank = 2;
  r.identifiability.singular_values = values.list(2);
  r.noise = {false, std::nullopt, std::nullopt};
  r.parameters = {values.list(2), {"eta 1", "eta 2"}, {true, true}};
  return r;
}

CompareRecord full_compare() {
  CompareRecord c;
  c.robot = "kr500";
  c.kind = "pose";
  c.noise_type = "gauss";
  c.noise_position = values.next();
  c.noise_orientation = values.next();
  c.floor_sigma = FloorSigma{values.next(), values.next()};
  c.calibration_poses = values.count();
  c.verification_poses = values.count();
  c.trials = 2;
  c.seed = UINT64_MAX;  // seeds are unsigned 64-bit
  c.max_iterations = values.count();
  c.method_names = {"ml", "cm3"};
  c.skipped = {{"mim", "point data has none"}};
  c.before_position = values.spread();
  c.before_orientation = values.spread();
  c.floor_position = values.spread();
  c.floor_orientation = values.spread();
  for (const char* name : {"ml", "cm3"}) {
    MethodData m;
    m.name = name;
    m.failed = values.count();
    m.converged = values.count();
    for (SpreadData* s : {&m.position_rms, &m.position_mean, &m.position_max, &m.iterations}) *s = values.spread();
    for (std::optional<SpreadData>* s :
         {&m.orientation_rms, &m.orientation_mean, &m.orientation_max, &m.floor_ratio, &m.orientation_floor_ratio})
      *s = values.spread();
    m.convergence = {{0, values.spread(), values.spread()}, {1, values.spread(), values.spread()}};
    c.methods.push_back(m);
  }
  for (int t = 0; t < 2; ++t) {
    TrialRecord trial{
        t, {UINT64_MAX - 1, 12345678901234567890u, 7}, values.stats(), RmsPair{values.next(), values.next()}, {}};
    trial.runs.push_back(
        {"ml", std::nullopt, true, "rms settled", {{0, values.next(), values.next()}}, values.stats()});
    trial.runs.push_back({"cm3", "calibration: diverged", false, "", {}, {}});
    c.trial_results.push_back(trial);
  }
  return c;
}

CompareRecord minimal_compare() {
  CompareRecord c;
  c.robot = "ur5";
  c.kind = "point";
  c.noise_type = "none";
  c.calibration_poses = 10;
  c.verification_poses = 5;
  c.trials = 1;
  c.seed = 1;
  c.max_iterations = 20;
  MethodData m;
  m.name = "ml";
  m.position_rms = values.spread();
  m.convergence = {{0, values.spread(), std::nullopt}};
  c.methods.push_back(m);
  return c;
}

RunLog full_run_log() {
  return {2, values.next(), {{"ml", values.spread(), values.next()}, {"cm3", values.spread(), values.next()}}};
}

std::string data_file(std::string_view relative) {
  const std::string path = std::string(RECORD_TEST_DATA) + "/" + std::string(relative);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace poecal::record::test
