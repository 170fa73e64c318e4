// Internal: the keys of compare.json and run_log.json, in file order, once
// for the writer and the reader (describe_result.hpp lists the kinds of key).
#pragma once

#include "describe_statistics.hpp"

#include "poecal/record/compare_json.hpp"
#include "poecal/record/compare_record.hpp"

namespace poecal::record {

template <class Io>
void describe(Io& io, SpreadData& s) {
  io.defaulted("count", s.count);
  io.field("min", s.min);
  io.field("q1", s.q1);
  io.field("median", s.median);
  io.field("q3", s.q3);
  io.field("max", s.max);
  io.field("mean", s.mean);
}

template <class Io>
void describe(Io& io, ConvergenceStep& c) {
  io.defaulted("index", c.index);
  io.field("position_rms_m", c.position_rms_m);
  io.optional("orientation_rms_rad", c.orientation_rms_rad);
}

template <class Io>
void describe(Io& io, MethodData& m) {
  io.field("method", m.name);
  io.field("failed", m.failed);
  io.field("converged", m.converged);
  io.object("verification", [&m](auto& v) {
    v.field("position_rms_m", m.position_rms);
    v.defaulted("position_mean_m", m.position_mean);
    v.defaulted("position_max_m", m.position_max);
    v.nullable("orientation_rms_rad", m.orientation_rms);
    v.nullable("orientation_mean_rad", m.orientation_mean);
    v.nullable("orientation_max_rad", m.orientation_max);
  });
  io.object("floor_ratio", [&m](auto& f) {
    f.nullable("position", m.floor_ratio);
    f.nullable("orientation", m.orientation_floor_ratio);
  });
  io.field("iterations", m.iterations);
  io.field("convergence", m.convergence);
}

template <class Io>
void describe(Io& io, SkippedMethod& s) {
  io.field("method", s.method);
  io.field("reason", s.reason);
}

template <class Io>
void describe(Io& io, FloorSigma& s) {
  io.field("position_m", s.position_m);
  io.optional("orientation_rad", s.orientation_rad);
}

template <class Io>
void describe(Io& io, TrialSeeds& s) {
  io.field("actual", s.actual);
  io.field("calibration", s.calibration);
  io.field("verification", s.verification);
}

template <class Io>
void describe(Io& io, MethodRun& r) {
  io.field("method", r.method);
  io.optional("failure", r.failure);
  if (r.failure) return;  // a failed run has no results
  io.field("converged", r.converged);
  io.field("stop_reason", r.stop_reason);
  io.field("iterations", r.iterations);
  io.field("verification", r.verification);
}

template <class Io>
void describe(Io& io, TrialRecord& t) {
  io.field("index", t.index);
  io.field("seeds", t.seeds);
  io.field("before", t.before);
  io.nullable("floor", t.floor);
  io.field("runs", t.runs);
}

template <class Io>
void describe_settings(Io& io, CompareRecord& c) {
  io.field("kind", c.kind);
  io.object("noise", [&c](auto& n) {
    n.field("type", c.noise_type);
    n.field("position", c.noise_position);
    n.field("orientation", c.noise_orientation);
  });
  io.nullable("floor_sigma", c.floor_sigma);
  io.field("calibration_poses", c.calibration_poses);
  io.field("verification_poses", c.verification_poses);
  io.field("trials", c.trials);
  io.field("seed", c.seed);
  io.defaulted("max_iterations", c.max_iterations);
}

template <class Io>
void describe(Io& io, CompareRecord& c) {
  io.schema(kCompareSchema);
  io.field("robot", c.robot);
  io.object("settings", [&c](auto& s) { describe_settings(s, c); });
  io.defaulted("methods", c.method_names);
  io.field("skipped", c.skipped);
  io.object("before", [&c](auto& b) {
    b.nullable("position_rms_m", c.before_position);
    b.nullable("orientation_rms_rad", c.before_orientation);
  });
  io.object("floor", [&c](auto& f) {
    f.nullable("position_rms_m", c.floor_position);
    f.nullable("orientation_rms_rad", c.floor_orientation);
  });
  io.field("summary", c.methods);
  io.defaulted("trials", c.trial_results);
}

template <class Io>
void describe(Io& io, MethodSeconds& m) {
  io.field("method", m.method);
  io.object("seconds", [&m](auto& s) {
    describe(s, m.seconds);
    s.defaulted("total", m.total);  // appended to the spread's keys
  });
}

template <class Io>
void describe(Io& io, RunLog& r) {
  io.schema(kRunLogSchema);
  io.field("threads", r.threads);
  io.field("wall_seconds", r.wall_seconds);
  io.field("methods", r.methods);
}

}  // namespace poecal::record
