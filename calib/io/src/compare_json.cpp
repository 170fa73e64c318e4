// compare.json (schema poecal.compare/1). No run times: two runs of the same
// study give the same bytes.
#include "poecal/io/compare_json.hpp"

#include <nlohmann/json.hpp>

#include <string_view>

namespace poecal {

namespace {

using Json = nlohmann::ordered_json;

std::string_view noise_type_name(NoiseModel::Type t) {
  switch (t) {
    case NoiseModel::Type::none: return "none";
    case NoiseModel::Type::uniform: return "uniform";
    case NoiseModel::Type::gauss: return "gauss";
    case NoiseModel::Type::smr: return "smr";
  }
  return "?";
}

Json spread_json(const Spread& s) {
  return {{"count", s.count}, {"min", s.min}, {"q1", s.q1}, {"median", s.median},
          {"q3", s.q3},       {"max", s.max}, {"mean", s.mean}};
}

Json optional_spread(const std::optional<Spread>& s) { return s ? spread_json(*s) : Json(nullptr); }

Json stats_json(const SetStatistics& s) {
  const auto summary = [](const ErrorSummary& e) { return Json{{"mean", e.mean}, {"max", e.max}, {"rms", e.rms}}; };
  Json j{{"position_m", summary(s.position)}};
  if (s.orientation) j["orientation_rad"] = summary(*s.orientation);
  return j;
}

Json settings_json(const MethodStudy& study) {
  const StudySettings& s = study.settings;
  Json sigma = nullptr;
  if (study.sigma) {
    sigma = {{"position_m", study.sigma->position}};
    if (s.kind == MeasurementKind::pose) sigma["orientation_rad"] = study.sigma->orientation;
  }
  return {{"kind", kind_name(s.kind)},
          {"noise", {{"type", noise_type_name(s.noise.type)}, {"position", s.noise.position},
                     {"orientation", s.noise.orientation}}},
          {"floor_sigma", sigma},
          {"calibration_poses", s.calibration_poses},
          {"verification_poses", s.verification_poses},
          {"trials", s.trials},
          {"seed", s.seed},
          {"max_iterations", s.max_iterations}};
}

Json convergence_json(const MethodSummary& m) {
  Json out = Json::array();
  for (std::size_t k = 0; k < m.convergence_position.size(); ++k) {
    Json it{{"index", k}, {"position_rms_m", spread_json(m.convergence_position[k])}};
    if (k < m.convergence_orientation.size()) it["orientation_rms_rad"] = spread_json(m.convergence_orientation[k]);
    out.push_back(it);
  }
  return out;
}

Json summary_json(const MethodSummary& m) {
  return {{"method", method_name(m.method)},
          {"failed", m.failed},
          {"converged", m.converged},
          {"verification",
           {{"position_rms_m", spread_json(m.position_rms)},
            {"position_mean_m", spread_json(m.position_mean)},
            {"position_max_m", spread_json(m.position_max)},
            {"orientation_rms_rad", optional_spread(m.orientation_rms)},
            {"orientation_mean_rad", optional_spread(m.orientation_mean)},
            {"orientation_max_rad", optional_spread(m.orientation_max)}}},
          {"floor_ratio", {{"position", optional_spread(m.floor_ratio)},
                           {"orientation", optional_spread(m.orientation_floor_ratio)}}},
          {"iterations", spread_json(m.iterations)},
          {"convergence", convergence_json(m)}};
}

Json run_json(const MethodRun& r) {
  Json j{{"method", method_name(r.method)}};
  if (r.failure) {
    j["failure"] = *r.failure;
    return j;
  }
  Json iterations = Json::array();
  for (const IterationRecord& it : r.iterations) {
    Json i{{"index", it.index}, {"position_rms_m", it.position_rms}};
    if (it.orientation_rms) i["orientation_rms_rad"] = *it.orientation_rms;
    iterations.push_back(i);
  }
  j["converged"] = r.converged;
  j["stop_reason"] = stop_reason_name(r.stop_reason);
  j["iterations"] = iterations;
  j["verification"] = stats_json(r.verification);
  return j;
}

Json trial_json(const TrialResult& t, int index) {
  Json floor = nullptr;
  if (t.floor) {
    floor = {{"position_rms_m", t.floor->position_rms}};
    if (t.floor->orientation_rms) floor["orientation_rms_rad"] = *t.floor->orientation_rms;
  }
  Json runs = Json::array();
  for (const MethodRun& r : t.runs) runs.push_back(run_json(r));
  return {{"index", index},
          {"seeds", {{"actual", t.seeds.actual}, {"calibration", t.seeds.calibration},
                     {"verification", t.seeds.verification}}},
          {"before", stats_json(t.verification_before)},
          {"floor", floor},
          {"runs", runs}};
}

}  // namespace

std::string study_to_json(const MethodStudy& study) {
  Json methods = Json::array(), skipped = Json::array(), summaries = Json::array(), trials = Json::array();
  for (Method m : study.methods) methods.push_back(method_name(m));
  for (const SkippedMethod& s : study.skipped) skipped.push_back({{"method", method_name(s.method)}, {"reason", s.reason}});
  for (std::size_t i = 0; i < study.methods.size(); ++i) summaries.push_back(summary_json(summarize_method(study, i)));
  std::vector<double> before_rms, before_orientation, floor_rms, floor_orientation;
  for (std::size_t t = 0; t < study.trials.size(); ++t) {
    const TrialResult& r = study.trials[t];
    trials.push_back(trial_json(r, static_cast<int>(t)));
    before_rms.push_back(r.verification_before.position.rms);
    if (r.verification_before.orientation) before_orientation.push_back(r.verification_before.orientation->rms);
    if (r.floor) floor_rms.push_back(r.floor->position_rms);
    if (r.floor && r.floor->orientation_rms) floor_orientation.push_back(*r.floor->orientation_rms);
  }
  const auto or_null = [](const std::vector<double>& v) { return v.empty() ? Json(nullptr) : spread_json(spread(v)); };
  const Json j{{"schema", "poecal.compare/1"},
               {"robot", study.robot},
               {"settings", settings_json(study)},
               {"methods", methods},
               {"skipped", skipped},
               {"before", {{"position_rms_m", or_null(before_rms)}, {"orientation_rms_rad", or_null(before_orientation)}}},
               {"floor", {{"position_rms_m", or_null(floor_rms)}, {"orientation_rms_rad", or_null(floor_orientation)}}},
               {"summary", summaries},
               {"trials", trials}};
  return j.dump(2) + "\n";
}

std::string study_run_log_json(const MethodStudy& study, double wall_seconds) {
  Json methods = Json::array();
  for (std::size_t i = 0; i < study.methods.size(); ++i) {
    std::vector<double> seconds;
    for (const TrialResult& t : study.trials) seconds.push_back(t.runs[i].seconds);
    const Spread s = spread(seconds);
    Json j = spread_json(s);
    j["total"] = s.mean * s.count;
    methods.push_back({{"method", method_name(study.methods[i])}, {"seconds", j}});
  }
  const Json j{{"schema", "poecal.compare-run/1"},
               {"threads", study.threads},
               {"wall_seconds", wall_seconds},
               {"methods", methods}};
  return j.dump(2) + "\n";
}

}  // namespace poecal
