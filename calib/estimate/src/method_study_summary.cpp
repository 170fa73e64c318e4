// Per-method figures over the trials of a study: quartiles of the
// verification errors, of their ratio to the floor, of the iterations, and of
// the convergence history (the paper's Fig. 8 as median and quartiles).
#include "poecal/estimate/method_study.hpp"

#include <algorithm>
#include <numeric>

namespace poecal {

Spread spread(std::vector<double> v) {
  Spread s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double p) {
    const double at = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(at);
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.min = v.front();
  s.q1 = quantile(0.25);
  s.median = quantile(0.5);
  s.q3 = quantile(0.75);
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return s;
}

namespace {

/// Per-iteration RMS over the runs, each run held at its last iterate.
std::vector<Spread> convergence(const std::vector<const MethodRun*>& runs, bool orientation) {
  std::size_t longest = 0;
  for (const MethodRun* r : runs) longest = std::max(longest, r->iterations.size());
  std::vector<Spread> out;
  for (std::size_t k = 0; k < longest; ++k) {
    std::vector<double> at;
    for (const MethodRun* r : runs) {
      const IterationRecord& it = r->iterations[std::min(k, r->iterations.size() - 1)];
      if (!orientation) at.push_back(it.position_rms);
      else if (it.orientation_rms) at.push_back(*it.orientation_rms);
    }
    if (at.empty()) return {};
    out.push_back(spread(std::move(at)));
  }
  return out;
}

}  // namespace

MethodSummary summarize_method(const MethodStudy& study, std::size_t method_index) {
  MethodSummary s;
  s.method = study.methods.at(method_index);
  std::vector<const MethodRun*> runs;
  std::vector<double> p_rms, p_mean, p_max, r_rms, r_mean, r_max, ratio, r_ratio, iterations;
  for (const TrialResult& t : study.trials) {
    const MethodRun& r = t.runs.at(method_index);
    if (r.failure) {
      ++s.failed;
      continue;
    }
    runs.push_back(&r);
    s.converged += r.converged ? 1 : 0;
    p_rms.push_back(r.verification.position.rms);
    p_mean.push_back(r.verification.position.mean);
    p_max.push_back(r.verification.position.max);
    if (r.verification.orientation) {
      r_rms.push_back(r.verification.orientation->rms);
      r_mean.push_back(r.verification.orientation->mean);
      r_max.push_back(r.verification.orientation->max);
    }
    if (t.floor && t.floor->position_rms > 0) ratio.push_back(r.verification.position.rms / t.floor->position_rms);
    if (t.floor && t.floor->orientation_rms && *t.floor->orientation_rms > 0 && r.verification.orientation)
      r_ratio.push_back(r.verification.orientation->rms / *t.floor->orientation_rms);
    iterations.push_back(static_cast<double>(r.iterations.size()) - 1);
  }
  s.position_rms = spread(p_rms);
  s.position_mean = spread(p_mean);
  s.position_max = spread(p_max);
  if (!r_rms.empty()) {
    s.orientation_rms = spread(r_rms);
    s.orientation_mean = spread(r_mean);
    s.orientation_max = spread(r_max);
  }
  if (!ratio.empty()) s.floor_ratio = spread(ratio);
  if (!r_ratio.empty()) s.orientation_floor_ratio = spread(r_ratio);
  s.iterations = spread(iterations);
  s.convergence_position = convergence(runs, false);
  if (study.settings.kind != MeasurementKind::point) s.convergence_orientation = convergence(runs, true);
  return s;
}

}  // namespace poecal
