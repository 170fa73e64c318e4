#include "poecal/pipeline/compare_record.hpp"

#include <string_view>

namespace poecal::pipeline {

namespace {

std::string_view noise_type_name(NoiseModel::Type t) {
  switch (t) {
    case NoiseModel::Type::none: return "none";
    case NoiseModel::Type::uniform: return "uniform";
    case NoiseModel::Type::gauss: return "gauss";
    case NoiseModel::Type::smr: return "smr";
  }
  return "?";
}

record::SpreadData spread_record(const Spread& s) { return {s.min, s.q1, s.median, s.q3, s.max, s.mean, s.count}; }

std::optional<record::SpreadData> optional_spread(const std::optional<Spread>& s) {
  return s ? std::optional<record::SpreadData>(spread_record(*s)) : std::nullopt;
}

/// The spread over the trials that have a value; none when no trial has one.
std::optional<record::SpreadData> spread_of(const std::vector<double>& v) {
  return v.empty() ? std::nullopt : std::optional<record::SpreadData>(spread_record(spread(v)));
}

record::SetStatistics statistics_record(const SetStatistics& s) {
  const auto summary = [](const ErrorSummary& e) { return record::ErrorSummary{e.mean, e.max, e.rms}; };
  record::SetStatistics r{summary(s.position), std::nullopt};
  if (s.orientation) r.orientation_rad = summary(*s.orientation);
  return r;
}

void add_settings(record::CompareRecord& c, const MethodStudy& study) {
  const StudySettings& s = study.settings;
  c.kind = std::string(kind_name(s.kind));
  c.noise_type = std::string(noise_type_name(s.noise.type));
  c.noise_position = s.noise.position;
  c.noise_orientation = s.noise.orientation;
  if (study.sigma) {
    c.floor_sigma = record::FloorSigma{study.sigma->position, std::nullopt};
    if (s.kind == MeasurementKind::pose) c.floor_sigma->orientation_rad = study.sigma->orientation;
  }
  c.calibration_poses = s.calibration_poses;
  c.verification_poses = s.verification_poses;
  c.trials = s.trials;
  c.seed = s.seed;
  c.max_iterations = s.max_iterations;
}

record::MethodData method_record(const MethodSummary& m) {
  record::MethodData d;
  d.name = std::string(method_name(m.method));
  d.failed = m.failed;
  d.converged = m.converged;
  d.position_rms = spread_record(m.position_rms);
  d.position_mean = spread_record(m.position_mean);
  d.position_max = spread_record(m.position_max);
  d.orientation_rms = optional_spread(m.orientation_rms);
  d.orientation_mean = optional_spread(m.orientation_mean);
  d.orientation_max = optional_spread(m.orientation_max);
  d.floor_ratio = optional_spread(m.floor_ratio);
  d.orientation_floor_ratio = optional_spread(m.orientation_floor_ratio);
  d.iterations = spread_record(m.iterations);
  for (std::size_t k = 0; k < m.convergence_position.size(); ++k) {
    record::ConvergenceStep step{static_cast<int>(k), spread_record(m.convergence_position[k]), std::nullopt};
    if (k < m.convergence_orientation.size()) step.orientation_rms_rad = spread_record(m.convergence_orientation[k]);
    d.convergence.push_back(step);
  }
  return d;
}

record::MethodRun run_record(const MethodRun& r) {
  record::MethodRun run;
  run.method = std::string(method_name(r.method));
  run.failure = r.failure;
  if (r.failure) return run;
  run.converged = r.converged;
  run.stop_reason = std::string(stop_reason_name(r.stop_reason));
  for (const IterationRecord& it : r.iterations)
    run.iterations.push_back({it.index, it.position_rms, it.orientation_rms});
  run.verification = statistics_record(r.verification);
  return run;
}

record::TrialRecord trial_record(const TrialResult& t, int index) {
  record::TrialRecord r;
  r.index = index;
  r.seeds = {t.seeds.actual, t.seeds.calibration, t.seeds.verification};
  r.before = statistics_record(t.verification_before);
  if (t.floor) r.floor = record::RmsPair{t.floor->position_rms, t.floor->orientation_rms};
  for (const MethodRun& run : t.runs) r.runs.push_back(run_record(run));
  return r;
}

}  // namespace

record::CompareRecord compare_record(const MethodStudy& study) {
  record::CompareRecord c;
  c.robot = study.robot;
  add_settings(c, study);
  for (Method m : study.methods) c.method_names.emplace_back(method_name(m));
  for (const SkippedMethod& s : study.skipped) c.skipped.push_back({std::string(method_name(s.method)), s.reason});
  std::vector<double> before_rms, before_orientation, floor_rms, floor_orientation;
  for (std::size_t t = 0; t < study.trials.size(); ++t) {
    const TrialResult& r = study.trials[t];
    c.trial_results.push_back(trial_record(r, static_cast<int>(t)));
    before_rms.push_back(r.verification_before.position.rms);
    if (r.verification_before.orientation) before_orientation.push_back(r.verification_before.orientation->rms);
    if (r.floor) floor_rms.push_back(r.floor->position_rms);
    if (r.floor && r.floor->orientation_rms) floor_orientation.push_back(*r.floor->orientation_rms);
  }
  c.before_position = spread_of(before_rms);
  c.before_orientation = spread_of(before_orientation);
  c.floor_position = spread_of(floor_rms);
  c.floor_orientation = spread_of(floor_orientation);
  for (std::size_t i = 0; i < study.methods.size(); ++i) c.methods.push_back(method_record(summarize_method(study, i)));
  return c;
}

record::RunLog run_log(const MethodStudy& study, double wall_seconds) {
  record::RunLog log{study.threads, wall_seconds, {}};
  for (std::size_t i = 0; i < study.methods.size(); ++i) {
    std::vector<double> seconds;
    for (const TrialResult& t : study.trials) seconds.push_back(t.runs[i].seconds);
    const Spread s = spread(seconds);
    log.methods.push_back({std::string(method_name(study.methods[i])), spread_record(s), s.mean * s.count});
  }
  return log;
}

}  // namespace poecal::pipeline
